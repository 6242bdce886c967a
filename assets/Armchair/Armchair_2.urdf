<?xml version="1.0"?>
<!-- acrg-bench asset Armchair_2; written by acrg-bench build-assets -->
<robot name="Armchair_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0879 0.3652" rpy="0 0 0"/>
      <mass value="25.0000"/>
      <inertia ixx="3.1185" ixy="0" ixz="0" iyy="3.1185" iyz="0" izz="3.0104"/>
    </inertial>
    <visual>
      <origin xyz="-0.3550 -0.3550 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0600"/></geometry>
      <material name="Armchair_2_m0"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3550 -0.3550 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3550 0.3550 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0600"/></geometry>
      <material name="Armchair_2_m1"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3550 0.3550 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3550 -0.3550 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0600"/></geometry>
      <material name="Armchair_2_m2"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3550 -0.3550 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3550 0.3550 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0600"/></geometry>
      <material name="Armchair_2_m3"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3550 0.3550 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0100 0.1850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_2_t4.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_2_m4"><color rgba="0.7565 0.7140 0.6120 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 0.1850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5300 0.8300 0.2500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.3450 0.4700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_2_t5.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_2_m5"><color rgba="0.7565 0.7140 0.6120 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.3450 0.4700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8500 0.1600 0.8200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3450 0.0000 0.3050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_2_t6.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_2_m6"><color rgba="0.7565 0.7140 0.6120 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3450 0.0000 0.3050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1600 0.8500 0.4900"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3450 0.0000 0.5500" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_2_t7.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_2_m7"><color rgba="0.7565 0.7140 0.6120 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3450 0.0000 0.5500" rpy="1.5708 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0800" length="0.8500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3450 0.0000 0.3050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_2_t8.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_2_m8"><color rgba="0.7565 0.7140 0.6120 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3450 0.0000 0.3050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1600 0.8500 0.4900"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3450 0.0000 0.5500" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_2_t9.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_2_m9"><color rgba="0.7565 0.7140 0.6120 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3450 0.0000 0.5500" rpy="1.5708 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0800" length="0.8500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_2_t10.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_2_m10"><color rgba="0.9612 0.9072 0.7776 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5220 0.6900 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1800 0.6400" rpy="0.0800 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Armchair_2_t11.obj" scale="1 1 1"/></geometry>
      <material name="Armchair_2_m11"><color rgba="0.9612 0.9072 0.7776 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1800 0.6400" rpy="0.0800 0.0000 0.0000"/>
      <geometry><box size="0.5220 0.1700 0.3800"/></geometry>
    </collision>
  </link>
</robot>
