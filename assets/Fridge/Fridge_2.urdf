<?xml version="1.0"?>
<!-- acrg-bench asset Fridge_2; written by acrg-bench build-assets -->
<robot name="Fridge_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0245 0.8929" rpy="0 0 0"/>
      <mass value="60.0000"/>
      <inertia ixx="19.1453" ixy="0" ixz="0" iyy="20.1063" iyz="0" izz="7.1390"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0480 0.8900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fridge_2_t0.obj" scale="1 1 1"/></geometry>
      <material name="Fridge_2_m0"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0480 0.8900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9000 0.6900 1.7800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2930 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8400 0.0100 0.0700"/></geometry>
      <material name="Fridge_2_m1"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3700 0.3000 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_2_m2"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2220 0.3000 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_2_m3"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0740 0.3000 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_2_m4"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0740 0.3000 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_2_m5"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2220 0.3000 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_2_m6"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3700 0.3000 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_2_m7"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2610 0.3220 0.9350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fridge_2_t8.obj" scale="1 1 1"/></geometry>
      <material name="Fridge_2_m8"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2610 0.3220 0.9350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3720 0.0500 1.6900"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1890 0.3220 0.9350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Fridge_2_t9.obj" scale="1 1 1"/></geometry>
      <material name="Fridge_2_m9"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1890 0.3220 0.9350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5160 0.0500 1.6900"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0720 0.3220 0.9350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0060 0.0520 1.6900"/></geometry>
      <material name="Fridge_2_m10"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1120 0.3820 1.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.0220 0.8400"/></geometry>
      <material name="Fridge_2_m11"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1120 0.3620 0.6100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 0.0300 0.0200"/></geometry>
      <material name="Fridge_2_m12"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1120 0.3620 1.4100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 0.0300 0.0200"/></geometry>
      <material name="Fridge_2_m13"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0320 0.3820 1.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.0220 0.8400"/></geometry>
      <material name="Fridge_2_m14"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0320 0.3620 0.6100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 0.0300 0.0200"/></geometry>
      <material name="Fridge_2_m15"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0320 0.3620 1.4100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 0.0300 0.0200"/></geometry>
      <material name="Fridge_2_m16"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2120 0.3510 1.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1800 0.0080 0.2800"/></geometry>
      <material name="Fridge_2_m17"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2120 0.3560 1.2400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1000 0.0030 0.0300"/></geometry>
      <material name="Fridge_2_m18"><color rgba="0.0500 0.0700 0.1100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.3830 1.7860" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8600 0.0040 0.0120"/></geometry>
      <material name="Fridge_2_m19"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
  </link>
</robot>
