<?xml version="1.0"?>
<!-- acrg-bench asset Soap_1; written by acrg-bench build-assets -->
<robot name="Soap_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0065 0.0675" rpy="0 0 0"/>
      <mass value="0.4500"/>
      <inertia ixx="0.0016" ixy="0" ixz="0" iyy="0.0015" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Soap_1_bottle_v.obj" scale="1 1 1"/></geometry>
      <material name="Soap_1_m0"><color rgba="0.5200 0.3000 0.1000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Soap_1_bottle.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Soap_1_collar_v.obj" scale="1 1 1"/></geometry>
      <material name="Soap_1_m1"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0065 0.1600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Soap_1_v2.obj" scale="1 1 1"/></geometry>
      <material name="Soap_1_m2"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0085 0.1780" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0180 0.0500 0.0140"/></geometry>
      <material name="Soap_1_m3"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0375 0.1760" rpy="0.5000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Soap_1_v4.obj" scale="1 1 1"/></geometry>
      <material name="Soap_1_m4"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Soap_1_label_v.obj" scale="1 1 1"/></geometry>
      <material name="Soap_1_m5"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
  </link>
</robot>
