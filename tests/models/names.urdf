<?xml version="1.0"?>
<!-- Links whose function names read more than one way (docs/catalogue.md "Names"):
     foo and local_foo (jacobian_local_foo), tool and tool_derivatives (pose_tool_derivatives),
     a-b and a_b (one C identifier, a_b and a_b_2), foo and dot_foo (jacobian_dot_foo). -->
<robot name="names">
  <link name="base"/>
  <link name="foo">
    <inertial><mass value="1"/><origin xyz="0.05 0 0"/>
      <inertia ixx="0.01" iyy="0.02" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="local_foo">
    <inertial><mass value="0.5"/><origin xyz="0 0.05 0"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="tool"/>
  <link name="tool_derivatives"/>
  <link name="a-b"/>
  <link name="a_b"/>
  <link name="dot_foo"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="foo"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="foo"/><child link="local_foo"/><origin xyz="0.1 0 0" rpy="0.3 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <joint name="f1" type="fixed"><parent link="local_foo"/><child link="tool"/><origin xyz="0 0.2 0"/></joint>
  <joint name="f2" type="fixed"><parent link="tool"/><child link="tool_derivatives"/><origin xyz="0.1 0 0"/></joint>
  <joint name="f3" type="fixed"><parent link="local_foo"/><child link="a-b"/><origin xyz="0 0 0.2"/></joint>
  <joint name="f4" type="fixed"><parent link="local_foo"/><child link="a_b"/><origin xyz="0 0 0.3"/></joint>
  <joint name="f5" type="fixed"><parent link="foo"/><child link="dot_foo"/><origin xyz="0 0.1 0"/></joint>
</robot>
