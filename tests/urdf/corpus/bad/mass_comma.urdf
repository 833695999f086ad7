<!-- expect: 5: link 'a' <inertial> <mass>: attribute 'value': '1,5' is not a number -->
<robot name="r">
  <link name="a">
    <inertial>
      <mass value="1,5"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
  </link>
</robot>
