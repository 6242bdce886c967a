<?xml version="1.0"?>
<!-- acrg-bench asset StoveBurner_1; written by acrg-bench build-assets -->
<robot name="StoveBurner_1">
  <link name="base">
    <inertial>
      <origin xyz="-0.0055 0.0000 0.0115" rpy="0 0 0"/>
      <mass value="0.5000"/>
      <inertia ixx="0.0018" ixy="0" ixz="0" iyy="0.0020" iyz="0" izz="0.0038"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_1_pan_v.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_1_m0"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_1_pan.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_1_coil0_v.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_1_m1"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_1_coil0.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_1_coil1_v.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_1_m2"><color rgba="0.2800 0.0700 0.0500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_1_coil1.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_1_coil2_v.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_1_m3"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_1_coil2.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_1_coil3_v.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_1_m4"><color rgba="0.2800 0.0700 0.0500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_1_coil3.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_1_coil4_v.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_1_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_1_coil4.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0395 0.0000 0.0160" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0900 0.0100 0.0080"/></geometry>
      <material name="StoveBurner_1_m6"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0945 0.0000 0.0120" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0200 0.0120"/></geometry>
      <material name="StoveBurner_1_m7"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
  </link>
</robot>
