<!-- expect: 7: link 'b' <inertial> <inertia>: inertia is not positive semi-definite (principal moments -1, 3, 3) -->
<robot name="r">
  <link name="a"/>
  <link name="b">
    <inertial>
      <mass value="1"/>
      <inertia ixx="1" ixy="2" ixz="0" iyy="1" iyz="0" izz="3"/>
    </inertial>
  </link>
  <joint name="j" type="continuous">
    <parent link="a"/>
    <child link="b"/>
  </joint>
</robot>
