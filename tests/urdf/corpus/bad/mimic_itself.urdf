<!-- expect: 9: joint 'j' <mimic>: mimics itself -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <limit effort="1" velocity="1"/>
    <mimic joint="j" multiplier="1"/>
  </joint>
</robot>
