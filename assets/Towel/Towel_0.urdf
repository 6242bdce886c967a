<?xml version="1.0"?>
<!-- acrg-bench asset Towel_0; written by acrg-bench build-assets -->
<robot name="Towel_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0325" rpy="0 0 0"/>
      <mass value="0.6000"/>
      <inertia ixx="0.0026" ixy="0" ixz="0" iyy="0.0053" iyz="0" izz="0.0075"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Towel_0_towel.obj" scale="1 1 1"/></geometry>
      <material name="Towel_0_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Towel_0_towel.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1100 0.0000 0.0645" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.2000 0.0020"/></geometry>
      <material name="Towel_0_m1"><color rgba="0.2200 0.4700 0.4900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1100 0.0000 0.0645" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.2000 0.0020"/></geometry>
      <material name="Towel_0_m2"><color rgba="0.2200 0.4700 0.4900 1.0000"/></material>
    </visual>
  </link>
</robot>
