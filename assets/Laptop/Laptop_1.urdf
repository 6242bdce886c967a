<?xml version="1.0"?>
<!-- acrg-bench asset Laptop_1; written by acrg-bench build-assets -->
<robot name="Laptop_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0105 0.0421" rpy="0 0 0"/>
      <mass value="1.5000"/>
      <inertia ixx="0.0198" ixy="0" ixz="0" iyy="0.0239" iyz="0" izz="0.0284"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0310 0.0090" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3600 0.2500 0.0180"/></geometry>
      <material name="Laptop_1_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0310 0.0090" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3600 0.2500 0.0180"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0060 0.0185" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3200 0.1050 0.0010"/></geometry>
      <material name="Laptop_1_m1"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0340 0.0188" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3100 0.0138 0.0012"/></geometry>
      <material name="Laptop_1_m2"><color rgba="0.1320 0.1320 0.1440 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0140 0.0188" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3100 0.0138 0.0012"/></geometry>
      <material name="Laptop_1_m3"><color rgba="0.1320 0.1320 0.1440 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0060 0.0188" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3100 0.0138 0.0012"/></geometry>
      <material name="Laptop_1_m4"><color rgba="0.1320 0.1320 0.1440 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0260 0.0188" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3100 0.0138 0.0012"/></geometry>
      <material name="Laptop_1_m5"><color rgba="0.1320 0.1320 0.1440 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0460 0.0188" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3100 0.0138 0.0012"/></geometry>
      <material name="Laptop_1_m6"><color rgba="0.1320 0.1320 0.1440 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1060 0.0184" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1080 0.0600 0.0008"/></geometry>
      <material name="Laptop_1_m7"><color rgba="0.0720 0.0720 0.0810 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1216 0.1309" rpy="0.2618 0.0000 0.0000"/>
      <geometry><box size="0.3600 0.0070 0.2400"/></geometry>
      <material name="Laptop_1_m8"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1216 0.1309" rpy="0.2618 0.0000 0.0000"/>
      <geometry><box size="0.3600 0.0070 0.2400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1187 0.1358" rpy="0.2618 0.0000 0.0000"/>
      <geometry><box size="0.3400 0.0010 0.2100"/></geometry>
      <material name="Laptop_1_m9"><color rgba="0.0500 0.0700 0.1100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1254 0.1299" rpy="1.8326 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Laptop_1_v10.obj" scale="1 1 1"/></geometry>
      <material name="Laptop_1_m10"><color rgba="0.3100 0.3100 0.3175 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0900 0.0180" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Laptop_1_v11.obj" scale="1 1 1"/></geometry>
      <material name="Laptop_1_m11"><color rgba="0.0640 0.0640 0.0720 1.0000"/></material>
    </visual>
  </link>
</robot>
