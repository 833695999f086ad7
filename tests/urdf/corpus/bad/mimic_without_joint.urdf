<!-- expect: 8: joint 'j' <mimic>: missing attribute 'joint' -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="continuous">
    <parent link="a"/>
    <child link="b"/>
    <mimic multiplier="2"/>
  </joint>
</robot>
