<?xml version="1.0"?>
<!-- acrg-bench asset Mirror_2; written by acrg-bench build-assets -->
<robot name="Mirror_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0020 0.3500" rpy="0 0 0"/>
      <mass value="6.0000"/>
      <inertia ixx="0.2454" ixy="0" ixz="0" iyy="0.4900" iyz="0" izz="0.2454"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0020 0.3500" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Mirror_2_v0.obj" scale="1 1 1"/></geometry>
      <material name="Mirror_2_m0"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0020 0.3500" rpy="1.5708 0.0000 0.0000"/>
      <geometry><cylinder radius="0.3500" length="0.0260"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0130 0.3500" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Mirror_2_v1.obj" scale="1 1 1"/></geometry>
      <material name="Mirror_2_m1"><color rgba="0.8000 0.8600 0.9000 1.0000"/></material>
    </visual>
  </link>
</robot>
