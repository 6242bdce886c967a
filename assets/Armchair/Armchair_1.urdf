<?xml version="1.0"?>
<!-- acrg-bench asset Armchair_1; written by acrg-bench build-assets -->
<robot name="Armchair_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0878 0.4041" rpy="0 0 0"/>
      <mass value="25.0000"/>
      <inertia ixx="2.7342" ixy="0" ixz="0" iyy="2.5727" iyz="0" izz="2.5052"/>
    </inertial>
    <visual>
      <origin xyz="-0.3050 -0.3300 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1600"/></geometry>
      <material name="Armchair_1_m0"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3050 -0.3300 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1600"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3050 0.3300 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1600"/></geometry>
      <material name="Armchair_1_m1"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3050 0.3300 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3050 -0.3300 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1600"/></geometry>
      <material name="Armchair_1_m2"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3050 -0.3300 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3050 0.3300 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1600"/></geometry>
      <material name="Armchair_1_m3"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3050 0.3300 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.1600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0100 0.2350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_1_t4.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_1_m4"><color rgba="0.4675 0.4760 0.4845 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 0.2350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5100 0.7800 0.1500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.3200 0.4900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_1_t5.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_1_m5"><color rgba="0.4675 0.4760 0.4845 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.3200 0.4900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7500 0.1600 0.6600"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3150 0.0000 0.3950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_1_t6.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_1_m6"><color rgba="0.4675 0.4760 0.4845 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3150 0.0000 0.3950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1200 0.8000 0.4700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3150 0.0000 0.3950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_1_t7.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_1_m7"><color rgba="0.4675 0.4760 0.4845 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3150 0.0000 0.3950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1200 0.8000 0.4700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_1_t8.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_1_m8"><color rgba="0.5940 0.6048 0.6156 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5020 0.6400 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1550 0.6100" rpy="0.0800 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_1_t9.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_1_m9"><color rgba="0.5940 0.6048 0.6156 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1550 0.6100" rpy="0.0800 0.0000 0.0000"/>
      <geometry><box size="0.5020 0.1700 0.3200"/></geometry>
    </collision>
  </link>
</robot>
