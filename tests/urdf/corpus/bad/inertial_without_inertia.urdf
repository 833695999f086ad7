<!-- expect: 4: link 'a' <inertial>: missing <inertia> -->
<robot name="r">
  <link name="a">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1"/>
    </inertial>
  </link>
</robot>
