<!-- expect: 3: <link>: missing attribute 'name' -->
<robot name="r">
  <link name=""/>
</robot>
