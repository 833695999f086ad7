<!-- expect: 6: link 'rod' <inertial> <inertia>: inertia breaks the triangle inequality (principal moments 0.1, 0.2, 0.5: the two smaller sum to less than the largest) -->
<robot name="r">
  <link name="rod">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.5"/>
    </inertial>
  </link>
</robot>
