<!-- expect: 5: link 'a' <inertial> <mass>: mass must not be negative (-2.5) -->
<robot name="r">
  <link name="a">
    <inertial>
      <mass value="-2.5"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
  </link>
</robot>
