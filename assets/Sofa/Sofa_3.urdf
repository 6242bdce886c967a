<?xml version="1.0"?>
<!-- acrg-bench asset Sofa_3; written by acrg-bench build-assets -->
<robot name="Sofa_3">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0930 0.3530" rpy="0 0 0"/>
      <mass value="60.0000"/>
      <inertia ixx="7.4120" ixy="0" ixz="0" iyy="25.4120" iyz="0" izz="26.1000"/>
    </inertial>
    <visual>
      <origin xyz="-0.9800 -0.3800 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0800"/></geometry>
      <material name="Sofa_3_m0"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.9800 -0.3800 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0800"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.9800 0.3800 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0800"/></geometry>
      <material name="Sofa_3_m1"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.9800 0.3800 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.9800 -0.3800 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0800"/></geometry>
      <material name="Sofa_3_m2"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.9800 -0.3800 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.9800 0.3800 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0800"/></geometry>
      <material name="Sofa_3_m3"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.9800 0.3800 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0100 0.1950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_3_t4.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_3_m4"><color rgba="0.7565 0.7140 0.6120 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 0.1950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.7000 0.8800 0.2300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.3700 0.4500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_3_t5.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_3_m5"><color rgba="0.7565 0.7140 0.6120 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.3700 0.4500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="2.1000 0.1600 0.7400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.9500 0.0000 0.3050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_3_t6.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_3_m6"><color rgba="0.7565 0.7140 0.6120 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.9500 0.0000 0.3050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2000 0.9000 0.4500"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.9500 0.0000 0.5300" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_3_t7.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_3_m7"><color rgba="0.7565 0.7140 0.6120 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.9500 0.0000 0.5300" rpy="1.5708 0.0000 0.0000"/>
      <geometry><cylinder radius="0.1000" length="0.9000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.9500 0.0000 0.3050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_3_t8.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_3_m8"><color rgba="0.7565 0.7140 0.6120 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.9500 0.0000 0.3050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2000 0.9000 0.4500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.9500 0.0000 0.5300" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_3_t9.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_3_m9"><color rgba="0.7565 0.7140 0.6120 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.9500 0.0000 0.5300" rpy="1.5708 0.0000 0.0000"/>
      <geometry><cylinder radius="0.1000" length="0.9000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4250 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_3_t10.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_3_m10"><color rgba="0.9612 0.9072 0.7776 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4250 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8420 0.7400 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4250 -0.2050 0.6100" rpy="0.0800 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_3_t11.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_3_m11"><color rgba="0.9612 0.9072 0.7776 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4250 -0.2050 0.6100" rpy="0.0800 0.0000 0.0000"/>
      <geometry><box size="0.8420 0.1700 0.3200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4250 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_3_t12.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_3_m12"><color rgba="0.9612 0.9072 0.7776 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4250 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8420 0.7400 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4250 -0.2050 0.6100" rpy="0.0800 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_3_t13.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_3_m13"><color rgba="0.9612 0.9072 0.7776 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4250 -0.2050 0.6100" rpy="0.0800 0.0000 0.0000"/>
      <geometry><box size="0.8420 0.1700 0.3200"/></geometry>
    </collision>
  </link>
</robot>
