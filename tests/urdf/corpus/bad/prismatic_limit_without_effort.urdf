<!-- expect: 8: joint 'j' <limit>: missing attribute 'effort' -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="prismatic">
    <parent link="a"/>
    <child link="b"/>
    <limit lower="0" upper="1" velocity="1"/>
  </joint>
</robot>
