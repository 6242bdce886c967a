<?xml version="1.0"?>
<!-- acrg-bench asset Stove_2; written by acrg-bench build-assets -->
<robot name="Stove_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0097 0.4505" rpy="0 0 0"/>
      <mass value="60.0000"/>
      <inertia ixx="5.9844" ixy="0" ixz="0" iyy="6.9380" iyz="0" izz="4.8224"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0100 0.4350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7600 0.5800 0.8700"/></geometry>
      <material name="Stove_2_m0"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 0.4350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7600 0.5800 0.8700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.8850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7600 0.6000 0.0300"/></geometry>
      <material name="Stove_2_m1"><color rgba="0.0600 0.0600 0.0700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.8850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7600 0.6000 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2900 0.4200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7200 0.0200 0.5600"/></geometry>
      <material name="Stove_2_m2"><color rgba="0.1023 0.1023 0.1116 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.3015 0.4150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5800 0.0030 0.2900"/></geometry>
      <material name="Stove_2_m3"><color rgba="0.0600 0.0600 0.0700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2875 0.0750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7200 0.0150 0.1000"/></geometry>
      <material name="Stove_2_m4"><color rgba="0.0968 0.0968 0.1056 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.3165 0.6500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.0110 0.0110"/></geometry>
      <material name="Stove_2_m5"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2850 0.3055 0.6500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Stove_2_m6"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2850 0.3055 0.6500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Stove_2_m7"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.3045 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.0110 0.0110"/></geometry>
      <material name="Stove_2_m8"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1350 0.2970 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0080"/></geometry>
      <material name="Stove_2_m9"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1350 0.2970 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0080"/></geometry>
      <material name="Stove_2_m10"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2850 0.7950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7400 0.0100 0.1300"/></geometry>
      <material name="Stove_2_m11"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3000 0.3025 0.7950" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Stove_2_v12.obj" scale="1 1 1"/></geometry>
      <material name="Stove_2_m12"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1500 0.3025 0.7950" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Stove_2_v13.obj" scale="1 1 1"/></geometry>
      <material name="Stove_2_m13"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1500 0.3025 0.7950" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Stove_2_v14.obj" scale="1 1 1"/></geometry>
      <material name="Stove_2_m14"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3000 0.3025 0.7950" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Stove_2_v15.obj" scale="1 1 1"/></geometry>
      <material name="Stove_2_m15"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2910 0.7950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1200 0.0020 0.0400"/></geometry>
      <material name="Stove_2_m16"><color rgba="0.2000 0.5000 0.5500 1.0000"/></material>
    </visual>
  </link>
</robot>
