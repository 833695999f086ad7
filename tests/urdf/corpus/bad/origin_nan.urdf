<!-- expect: 6: joint 'j' <origin>: attribute 'rpy': 'nan' is not a finite number -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="fixed">
    <origin xyz="0 0 0.1" rpy="0 nan 0"/>
    <parent link="a"/>
    <child link="b"/>
  </joint>
</robot>
