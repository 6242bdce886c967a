<?xml version="1.0"?>
<!-- acrg-bench asset Pan_0; written by acrg-bench build-assets -->
<robot name="Pan_0">
  <link name="base">
    <inertial>
      <origin xyz="-0.1002 0.0000 0.0225" rpy="0 0 0"/>
      <mass value="1.0000"/>
      <inertia ixx="0.0059" ixy="0" ixz="0" iyy="0.0180" iyz="0" izz="0.0233"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_0_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Pan_0_m0"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_0_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1002 0.0000 0.0046" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_0_v1.obj" scale="1 1 1"/></geometry>
      <material name="Pan_0_m1"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0498 0.0000 0.0372" rpy="0.0000 -0.1651 0.0000"/>
      <geometry><box size="0.0608 0.0180 0.0080"/></geometry>
      <material name="Pan_0_m2"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0178 -0.0060 0.0343" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_0_v3.obj" scale="1 1 1"/></geometry>
      <material name="Pan_0_m3"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0178 0.0060 0.0343" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_0_v4.obj" scale="1 1 1"/></geometry>
      <material name="Pan_0_m4"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1523 0.0000 0.0457" rpy="0.0000 -0.0580 0.0000"/>
      <geometry><box size="0.1553 0.0260 0.0160"/></geometry>
      <material name="Pan_0_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_0_hole_v.obj" scale="1 1 1"/></geometry>
      <material name="Pan_0_m6"><color rgba="0.0400 0.0400 0.0450 1.0000"/></material>
    </visual>
  </link>
</robot>
