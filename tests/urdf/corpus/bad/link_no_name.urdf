<!-- expect: 4: <link>: missing attribute 'name' -->
<robot name="r">
  <link name="a"/>
  <link/>
</robot>
