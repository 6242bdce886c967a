<?xml version="1.0"?>
<!-- acrg-bench asset Bowl_3; written by acrg-bench build-assets -->
<robot name="Bowl_3">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0350" rpy="0 0 0"/>
      <mass value="0.3000"/>
      <inertia ixx="0.0009" ixy="0" ixz="0" iyy="0.0009" iyz="0" izz="0.0016"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bowl_3_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Bowl_3_m0"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bowl_3_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bowl_3_glaze_v.obj" scale="1 1 1"/></geometry>
      <material name="Bowl_3_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bowl_3_rim_v.obj" scale="1 1 1"/></geometry>
      <material name="Bowl_3_m2"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
  </link>
</robot>
