<!-- expect: 8: joint 'j' <limit>: attribute 'upper': '0..1' is not a number -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <limit lower="0" upper="0..1" effort="1" velocity="1"/>
  </joint>
</robot>
