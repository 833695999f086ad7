<!-- expect: 8: joint 'j' <axis>: attribute 'xyz': expected 3 numbers, got 2 ('0 1') -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="continuous">
    <parent link="a"/>
    <child link="b"/>
    <axis xyz="0 1"/>
  </joint>
</robot>
