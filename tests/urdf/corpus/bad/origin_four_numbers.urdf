<!-- expect: 6: joint 'j' <origin>: attribute 'xyz': expected 3 numbers, got 4 ('0 0 0 1') -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="fixed">
    <origin xyz="0 0 0 1" rpy="0 0 0"/>
    <parent link="a"/>
    <child link="b"/>
  </joint>
</robot>
