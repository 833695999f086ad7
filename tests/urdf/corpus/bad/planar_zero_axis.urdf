<!-- expect: 6: joint 'p' <axis>: axis must not be zero -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="p" type="planar">
    <axis xyz="0.0 0 -0"/>
    <parent link="a"/>
    <child link="b"/>
  </joint>
</robot>
