<!-- expect: 3: malformed XML: cannot parse attribute (XML_ERROR_PARSING_ATTRIBUTE) -->
<robot name="r">
  <link name=a/>
</robot>
