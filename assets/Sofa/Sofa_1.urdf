<?xml version="1.0"?>
<!-- acrg-bench asset Sofa_1; written by acrg-bench build-assets -->
<robot name="Sofa_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0925 0.3698" rpy="0 0 0"/>
      <mass value="60.0000"/>
      <inertia ixx="6.8125" ixy="0" ixz="0" iyy="19.4000" iyz="0" izz="19.8125"/>
    </inertial>
    <visual>
      <origin xyz="-0.8300 -0.3550 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1200"/></geometry>
      <material name="Sofa_1_m0"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.8300 -0.3550 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.8300 0.3550 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1200"/></geometry>
      <material name="Sofa_1_m1"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.8300 0.3550 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.8300 -0.3550 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1200"/></geometry>
      <material name="Sofa_1_m2"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.8300 -0.3550 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.8300 0.3550 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1200"/></geometry>
      <material name="Sofa_1_m3"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.8300 0.3550 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0100 0.2150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_1_t4.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_1_m4"><color rgba="0.4675 0.4760 0.4845 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 0.2150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.5200 0.8300 0.1900"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.3450 0.4600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_1_t5.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_1_m5"><color rgba="0.4675 0.4760 0.4845 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.3450 0.4600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.8000 0.1600 0.6800"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.8300 0.0000 0.3750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_1_t6.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_1_m6"><color rgba="0.4675 0.4760 0.4845 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.8300 0.0000 0.3750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1400 0.8500 0.5100"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.8300 0.0000 0.3750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_1_t7.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_1_m7"><color rgba="0.4675 0.4760 0.4845 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.8300 0.0000 0.3750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1400 0.8500 0.5100"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3800 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_1_t8.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_1_m8"><color rgba="0.5940 0.6048 0.6156 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3800 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7520 0.6900 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3800 -0.1800 0.6000" rpy="0.0800 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_1_t9.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_1_m9"><color rgba="0.5940 0.6048 0.6156 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3800 -0.1800 0.6000" rpy="0.0800 0.0000 0.0000"/>
      <geometry><box size="0.7520 0.1700 0.3000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3800 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_1_t10.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_1_m10"><color rgba="0.5940 0.6048 0.6156 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3800 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7520 0.6900 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3800 -0.1800 0.6000" rpy="0.0800 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_1_t11.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_1_m11"><color rgba="0.5940 0.6048 0.6156 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3800 -0.1800 0.6000" rpy="0.0800 0.0000 0.0000"/>
      <geometry><box size="0.7520 0.1700 0.3000"/></geometry>
    </collision>
  </link>
</robot>
