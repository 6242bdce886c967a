<?xml version="1.0"?>
<!-- acrg-bench asset Pillow_0; written by acrg-bench build-assets -->
<robot name="Pillow_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0700" rpy="0 0 0"/>
      <mass value="0.8000"/>
      <inertia ixx="0.0148" ixy="0" ixz="0" iyy="0.0321" iyz="0" izz="0.0443"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pillow_0_pillow.obj" scale="1 1 1"/></geometry>
      <material name="Pillow_0_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pillow_0_pillow.obj" scale="1 1 1"/></geometry>
    </collision>
  </link>
</robot>
