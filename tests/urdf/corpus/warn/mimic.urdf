<!-- expect: 15: joint 'finger2' mimics 'finger1': mimic is recorded but the joints stay independent -->
<robot name="gripper">
  <link name="hand"/>
  <link name="left"/>
  <link name="right"/>
  <joint name="finger1" type="prismatic">
    <parent link="hand"/>
    <child link="left"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
  </joint>
  <joint name="finger2" type="prismatic">
    <parent link="hand"/>
    <child link="right"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
    <mimic joint="finger1" multiplier="-1" offset="0.01"/>
  </joint>
</robot>
