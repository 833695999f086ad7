<!-- expect: 2: malformed XML: cannot parse (XML_ERROR_PARSING) -->
<robot name="r">
  <link name="a"/>
