<?xml version="1.0"?>
<!-- acrg-bench asset Bowl_0; written by acrg-bench build-assets -->
<robot name="Bowl_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0375" rpy="0 0 0"/>
      <mass value="0.3000"/>
      <inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.0008" iyz="0" izz="0.0013"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bowl_0_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Bowl_0_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bowl_0_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bowl_0_rim_v.obj" scale="1 1 1"/></geometry>
      <material name="Bowl_0_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
  </link>
</robot>
