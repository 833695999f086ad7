<!-- expect: 5: joint 'j': unknown joint type 'hinge' (expected revolute, continuous, prismatic, fixed, floating or planar) -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="hinge">
    <parent link="a"/>
    <child link="b"/>
  </joint>
</robot>
