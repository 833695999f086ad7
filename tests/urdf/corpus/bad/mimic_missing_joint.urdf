<!-- expect: 9: joint 'j' <mimic>: mimicked joint 'ghost' does not exist -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <limit effort="1" velocity="1"/>
    <mimic joint="ghost"/>
  </joint>
</robot>
