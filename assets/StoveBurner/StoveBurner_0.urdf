<?xml version="1.0"?>
<!-- acrg-bench asset StoveBurner_0; written by acrg-bench build-assets -->
<robot name="StoveBurner_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0049" rpy="0 0 0"/>
      <mass value="0.5000"/>
      <inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0034"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_0_v0.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_0_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.1000" length="0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0120" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_0_v1.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_0_m1"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_0_ring0_v.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_0_m2"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0185" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_0_v3.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_0_m3"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0555 0.0555 0.0260" rpy="0.0000 0.0000 0.7854"/>
      <geometry><box size="0.0430 0.0080 0.0080"/></geometry>
      <material name="StoveBurner_0_m4"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0555 0.0555 0.0260" rpy="0.0000 0.0000 0.7854"/>
      <geometry><box size="0.0430 0.0080 0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0686 0.0686 0.0170" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0080 0.0180"/></geometry>
      <material name="StoveBurner_0_m5"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0555 0.0555 0.0260" rpy="0.0000 0.0000 2.3562"/>
      <geometry><box size="0.0430 0.0080 0.0080"/></geometry>
      <material name="StoveBurner_0_m6"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0555 0.0555 0.0260" rpy="0.0000 0.0000 2.3562"/>
      <geometry><box size="0.0430 0.0080 0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0686 0.0686 0.0170" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0080 0.0180"/></geometry>
      <material name="StoveBurner_0_m7"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0555 -0.0555 0.0260" rpy="0.0000 0.0000 -2.3562"/>
      <geometry><box size="0.0430 0.0080 0.0080"/></geometry>
      <material name="StoveBurner_0_m8"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0555 -0.0555 0.0260" rpy="0.0000 0.0000 -2.3562"/>
      <geometry><box size="0.0430 0.0080 0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0686 -0.0686 0.0170" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0080 0.0180"/></geometry>
      <material name="StoveBurner_0_m9"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0555 -0.0555 0.0260" rpy="0.0000 0.0000 -0.7854"/>
      <geometry><box size="0.0430 0.0080 0.0080"/></geometry>
      <material name="StoveBurner_0_m10"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0555 -0.0555 0.0260" rpy="0.0000 0.0000 -0.7854"/>
      <geometry><box size="0.0430 0.0080 0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0686 -0.0686 0.0170" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0080 0.0180"/></geometry>
      <material name="StoveBurner_0_m11"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_0_grate_v.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_0_m12"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
  </link>
</robot>
