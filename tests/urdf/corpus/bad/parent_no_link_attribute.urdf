<!-- expect: 6: joint 'j' <parent>: missing attribute 'link' -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="fixed">
    <parent name="a"/>
    <child link="b"/>
  </joint>
</robot>
