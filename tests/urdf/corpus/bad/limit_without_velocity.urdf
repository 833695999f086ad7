<!-- expect: 8: joint 'j' <limit>: missing attribute 'velocity' -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <limit effort="10"/>
  </joint>
</robot>
