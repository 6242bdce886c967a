<?xml version="1.0"?>
<!-- acrg-bench asset Sofa_0; written by acrg-bench build-assets -->
<robot name="Sofa_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0988 0.3589" rpy="0 0 0"/>
      <mass value="60.0000"/>
      <inertia ixx="7.6625" ixy="0" ixz="0" iyy="23.6125" iyz="0" izz="24.0500"/>
    </inertial>
    <visual>
      <origin xyz="-0.9300 -0.3800 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0800"/></geometry>
      <material name="Sofa_0_m0"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.9300 -0.3800 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0800"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.9300 0.3800 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0800"/></geometry>
      <material name="Sofa_0_m1"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.9300 0.3800 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.9300 -0.3800 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0800"/></geometry>
      <material name="Sofa_0_m2"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.9300 -0.3800 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.9300 0.3800 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0800"/></geometry>
      <material name="Sofa_0_m3"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.9300 0.3800 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0100 0.1950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_0_t4.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_0_m4"><color rgba="0.2465 0.3230 0.4505 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 0.1950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6400 0.8800 0.2300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.3700 0.4650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_0_t5.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_0_m5"><color rgba="0.2465 0.3230 0.4505 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.3700 0.4650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="2.0000 0.1600 0.7700"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.9100 0.0000 0.3550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_0_t6.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_0_m6"><color rgba="0.2465 0.3230 0.4505 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.9100 0.0000 0.3550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1800 0.9000 0.5500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.9100 0.0000 0.3550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_0_t7.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_0_m7"><color rgba="0.2465 0.3230 0.4505 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.9100 0.0000 0.3550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1800 0.9000 0.5500"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.5467 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_0_t8.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_0_m8"><color rgba="0.3132 0.4104 0.5724 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.5467 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5387 0.7400 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.5467 -0.2050 0.6250" rpy="0.0800 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_0_t9.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_0_m9"><color rgba="0.3132 0.4104 0.5724 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.5467 -0.2050 0.6250" rpy="0.0800 0.0000 0.0000"/>
      <geometry><box size="0.5387 0.1700 0.3500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_0_t10.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_0_m10"><color rgba="0.3132 0.4104 0.5724 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5387 0.7400 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2050 0.6250" rpy="0.0800 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_0_t11.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_0_m11"><color rgba="0.3132 0.4104 0.5724 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2050 0.6250" rpy="0.0800 0.0000 0.0000"/>
      <geometry><box size="0.5387 0.1700 0.3500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.5467 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_0_t12.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_0_m12"><color rgba="0.3132 0.4104 0.5724 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.5467 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5387 0.7400 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.5467 -0.2050 0.6250" rpy="0.0800 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_0_t13.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_0_m13"><color rgba="0.3132 0.4104 0.5724 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.5467 -0.2050 0.6250" rpy="0.0800 0.0000 0.0000"/>
      <geometry><box size="0.5387 0.1700 0.3500"/></geometry>
    </collision>
  </link>
</robot>
