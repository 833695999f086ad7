<!-- expect: 5: link 'a' <inertial> <origin>: attribute 'xyz': expected 3 numbers, got 0 ('') -->
<robot name="r">
  <link name="a">
    <inertial>
      <origin xyz=""/>
      <mass value="1"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
  </link>
</robot>
