<?xml version="1.0"?>
<!-- acrg-bench asset StoveBurner_3; written by acrg-bench build-assets -->
<robot name="StoveBurner_3">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0047" rpy="0 0 0"/>
      <mass value="0.5000"/>
      <inertia ixx="0.0025" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.0048"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_3_v0.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_3_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.1200" length="0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0120" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_3_v1.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_3_m1"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_3_ring0_v.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_3_m2"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0120" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_3_v3.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_3_m3"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_3_ring1_v.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_3_m4"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0185" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_3_v5.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_3_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0732 0.0732 0.0260" rpy="0.0000 0.0000 0.7854"/>
      <geometry><box size="0.0330 0.0080 0.0080"/></geometry>
      <material name="StoveBurner_3_m6"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0732 0.0732 0.0260" rpy="0.0000 0.0000 0.7854"/>
      <geometry><box size="0.0330 0.0080 0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0823 0.0823 0.0170" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0080 0.0180"/></geometry>
      <material name="StoveBurner_3_m7"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0268 0.1000 0.0260" rpy="0.0000 0.0000 1.8326"/>
      <geometry><box size="0.0330 0.0080 0.0080"/></geometry>
      <material name="StoveBurner_3_m8"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0268 0.1000 0.0260" rpy="0.0000 0.0000 1.8326"/>
      <geometry><box size="0.0330 0.0080 0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0301 0.1124 0.0170" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0080 0.0180"/></geometry>
      <material name="StoveBurner_3_m9"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1000 0.0268 0.0260" rpy="0.0000 0.0000 2.8798"/>
      <geometry><box size="0.0330 0.0080 0.0080"/></geometry>
      <material name="StoveBurner_3_m10"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1000 0.0268 0.0260" rpy="0.0000 0.0000 2.8798"/>
      <geometry><box size="0.0330 0.0080 0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1124 0.0301 0.0170" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0080 0.0180"/></geometry>
      <material name="StoveBurner_3_m11"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0732 -0.0732 0.0260" rpy="0.0000 0.0000 -2.3562"/>
      <geometry><box size="0.0330 0.0080 0.0080"/></geometry>
      <material name="StoveBurner_3_m12"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0732 -0.0732 0.0260" rpy="0.0000 0.0000 -2.3562"/>
      <geometry><box size="0.0330 0.0080 0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0823 -0.0823 0.0170" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0080 0.0180"/></geometry>
      <material name="StoveBurner_3_m13"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0268 -0.1000 0.0260" rpy="0.0000 0.0000 -1.3090"/>
      <geometry><box size="0.0330 0.0080 0.0080"/></geometry>
      <material name="StoveBurner_3_m14"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0268 -0.1000 0.0260" rpy="0.0000 0.0000 -1.3090"/>
      <geometry><box size="0.0330 0.0080 0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0301 -0.1124 0.0170" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0080 0.0180"/></geometry>
      <material name="StoveBurner_3_m15"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1000 -0.0268 0.0260" rpy="0.0000 0.0000 -0.2618"/>
      <geometry><box size="0.0330 0.0080 0.0080"/></geometry>
      <material name="StoveBurner_3_m16"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1000 -0.0268 0.0260" rpy="0.0000 0.0000 -0.2618"/>
      <geometry><box size="0.0330 0.0080 0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1124 -0.0301 0.0170" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0080 0.0180"/></geometry>
      <material name="StoveBurner_3_m17"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/StoveBurner_3_grate_v.obj" scale="1 1 1"/></geometry>
      <material name="StoveBurner_3_m18"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
  </link>
</robot>
