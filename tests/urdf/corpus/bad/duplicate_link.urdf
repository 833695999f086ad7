<!-- expect: 4: link 'a': duplicate link name (first defined on line 3) -->
<robot name="r">
  <link name="a"/>
  <link name="a"/>
</robot>
