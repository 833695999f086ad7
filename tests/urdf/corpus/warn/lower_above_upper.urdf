<!-- expect: 8: joint 'j' <limit>: lower limit 1.5 is above upper limit -1.5 -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <limit lower="1.5" upper="-1.5" effort="1" velocity="1"/>
  </joint>
</robot>
