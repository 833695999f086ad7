<!-- expect: 4: malformed XML: closing tag does not match (XML_ERROR_MISMATCHED_ELEMENT) -->
<robot name="r">
  <link name="a">
    <inertial>
  </link>
</robot>
