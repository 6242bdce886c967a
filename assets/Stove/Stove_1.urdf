<?xml version="1.0"?>
<!-- acrg-bench asset Stove_1; written by acrg-bench build-assets -->
<robot name="Stove_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0132 0.4574" rpy="0 0 0"/>
      <mass value="60.0000"/>
      <inertia ixx="7.1364" ixy="0" ixz="0" iyy="7.0020" iyz="0" izz="3.7344"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0100 0.4350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.5800 0.8700"/></geometry>
      <material name="Stove_1_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 0.4350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.5800 0.8700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.8850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.6000 0.0300"/></geometry>
      <material name="Stove_1_m1"><color rgba="0.0600 0.0600 0.0700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.8850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.6000 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2900 0.4200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5600 0.0200 0.5600"/></geometry>
      <material name="Stove_1_m2"><color rgba="0.8556 0.8556 0.8370 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.3015 0.4150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4200 0.0030 0.2900"/></geometry>
      <material name="Stove_1_m3"><color rgba="0.0600 0.0600 0.0700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2875 0.0750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5600 0.0150 0.1000"/></geometry>
      <material name="Stove_1_m4"><color rgba="0.8096 0.8096 0.7920 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.3165 0.6500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.0110 0.0110"/></geometry>
      <material name="Stove_1_m5"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2050 0.3055 0.6500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Stove_1_m6"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2050 0.3055 0.6500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Stove_1_m7"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.3045 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.0110 0.0110"/></geometry>
      <material name="Stove_1_m8"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1350 0.2970 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0080"/></geometry>
      <material name="Stove_1_m9"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1350 0.2970 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0080"/></geometry>
      <material name="Stove_1_m10"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2700 0.9600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.0600 0.1200"/></geometry>
      <material name="Stove_1_m11"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2700 0.9600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.0600 0.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2200 -0.2300 0.9600" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Stove_1_v12.obj" scale="1 1 1"/></geometry>
      <material name="Stove_1_m12"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0733 -0.2300 0.9600" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Stove_1_v13.obj" scale="1 1 1"/></geometry>
      <material name="Stove_1_m13"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0733 -0.2300 0.9600" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Stove_1_v14.obj" scale="1 1 1"/></geometry>
      <material name="Stove_1_m14"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2200 -0.2300 0.9600" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Stove_1_v15.obj" scale="1 1 1"/></geometry>
      <material name="Stove_1_m15"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2390 0.9600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1000 0.0020 0.0400"/></geometry>
      <material name="Stove_1_m16"><color rgba="0.0600 0.0600 0.0700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2875 0.7900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5600 0.0150 0.1200"/></geometry>
      <material name="Stove_1_m17"><color rgba="0.8280 0.8280 0.8100 1.0000"/></material>
    </visual>
  </link>
</robot>
