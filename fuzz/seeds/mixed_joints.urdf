<?xml version="1.0"?>
<!-- A small tree with every joint type, rotated inertial frames, merged fixed links and a
     branch: for the identity tests (casadyn's own test model). -->
<robot name="mixed_joints">
  <link name="base">
    <inertial><origin xyz="0.01 0.02 0.03" rpy="0.1 0.2 0.3"/><mass value="2.0"/>
      <inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.03" iyz="0.0015" izz="0.025"/></inertial>
  </link>
  <joint name="j_rev" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0.1 0 0.2" rpy="0.3 -0.2 0.1"/><axis xyz="0.3 0.5 0.8"/>
    <limit lower="-2" upper="2" effort="10" velocity="3"/>
  </joint>
  <link name="l1">
    <inertial><origin xyz="0.05 -0.02 0.1" rpy="0.4 0.1 -0.2"/><mass value="1.5"/>
      <inertia ixx="0.012" ixy="0.0005" ixz="0.0003" iyy="0.014" iyz="-0.0004" izz="0.01"/></inertial>
  </link>
  <joint name="j_pri" type="prismatic">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0 0.1 0.3" rpy="0 0 0.5"/><axis xyz="0 0 1"/>
    <limit lower="-0.2" upper="0.4" effort="50" velocity="1"/>
  </joint>
  <link name="l2">
    <inertial><origin xyz="0.02 0.01 0.05" rpy="0 0.3 0"/><mass value="1.0"/>
      <inertia ixx="0.005" ixy="0" ixz="0.0002" iyy="0.006" iyz="0" izz="0.004"/></inertial>
  </link>
  <joint name="j_fixed" type="fixed">
    <parent link="l2"/><child link="l2_tool"/>
    <origin xyz="0.1 0.0 0.05" rpy="0.2 0.1 0"/>
  </joint>
  <link name="l2_tool">
    <inertial><origin xyz="0.01 0 0" rpy="0 0 0"/><mass value="0.3"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="j_cont" type="continuous">
    <parent link="l2_tool"/><child link="l3"/>
    <origin xyz="0.05 0.02 0.0" rpy="-0.3 0 0.2"/><axis xyz="1 0 0"/>
  </joint>
  <link name="l3">
    <inertial><origin xyz="0.0 0.08 0.01" rpy="0.2 0.2 0.2"/><mass value="0.8"/>
      <inertia ixx="0.003" ixy="0.0001" ixz="0" iyy="0.002" iyz="0.0001" izz="0.0035"/></inertial>
  </link>
  <joint name="j_planar" type="planar">
    <parent link="base"/><child link="p1"/>
    <origin xyz="-0.1 0.05 0.1" rpy="0.1 0.2 -0.1"/><axis xyz="0.2 -0.1 1"/>
  </joint>
  <link name="p1">
    <inertial><origin xyz="0.03 0.01 -0.02" rpy="0.1 0 0.3"/><mass value="1.2"/>
      <inertia ixx="0.008" ixy="0.0002" ixz="0.0001" iyy="0.009" iyz="-0.0003" izz="0.007"/></inertial>
  </link>
  <joint name="j_free" type="floating">
    <parent link="p1"/><child link="f1"/>
    <origin xyz="0.2 0.0 0.1" rpy="0 0.1 0.2"/>
  </joint>
  <link name="f1">
    <inertial><origin xyz="0.01 0.02 0.01" rpy="0.3 0.1 0.2"/><mass value="0.7"/>
      <inertia ixx="0.002" ixy="0.0001" ixz="0.00005" iyy="0.0025" iyz="0.0001" izz="0.003"/></inertial>
  </link>
  <joint name="j_rev_y" type="revolute">
    <parent link="f1"/><child link="f2"/>
    <origin xyz="0.0 0.1 0.0"/><axis xyz="0 -1 0"/>
    <limit lower="-1.5" upper="1.5" effort="5" velocity="2"/>
  </joint>
  <link name="f2">
    <inertial><origin xyz="0.04 0 0.02"/><mass value="0.4"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.0012" iyz="0" izz="0.0009"/></inertial>
  </link>
</robot>
