<?xml version="1.0"?>
<!-- A cart (1 kg) on a rail along x and a pole (0.1 kg, 1 m, COM 0.5 m up at theta = 0) on a
     continuous joint about y: theta = 0 up, theta = pi hanging down. For examples/cartpole_swingup.py. -->
<robot name="cartpole">
  <link name="rail"/>
  <joint name="slider" type="prismatic">
    <parent link="rail"/><child link="cart"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="30" velocity="10"/>
  </joint>
  <link name="cart">
    <inertial><origin xyz="0 0 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="hinge" type="continuous">
    <parent link="cart"/><child link="pole"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="pole">
    <inertial><origin xyz="0 0 0.5"/><mass value="0.1"/>
      <inertia ixx="0.0083" ixy="0" ixz="0" iyy="0.0083" iyz="0" izz="0.0001"/></inertial>
  </link>
  <link name="tip"/>
  <joint name="tip_joint" type="fixed">
    <parent link="pole"/><child link="tip"/>
    <origin xyz="0 0 1"/>
  </joint>
</robot>
