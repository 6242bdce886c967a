<?xml version="1.0"?>
<!-- acrg-bench asset Dresser_1; written by acrg-bench build-assets -->
<robot name="Dresser_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0083 0.4669" rpy="0 0 0"/>
      <mass value="50.0000"/>
      <inertia ixx="4.4549" ixy="0" ixz="0" iyy="7.6933" iyz="0" izz="5.0949"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.9050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Dresser_1_t0.obj" scale="1 1 1"/></geometry>
      <material name="Dresser_1_m0"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.9050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.4500 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0090 0.4850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Dresser_1_t1.obj" scale="1 1 1"/></geometry>
      <material name="Dresser_1_m1"><color rgba="0.3200 0.2080 0.1280 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0090 0.4850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.4320 0.8100"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0040 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9400 0.3820 0.0800"/></geometry>
      <material name="Dresser_1_m2"><color rgba="0.2400 0.1560 0.0960 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0040 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9400 0.3820 0.0800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2160 0.7525" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Dresser_1_t3.obj" scale="1 1 1"/></geometry>
      <material name="Dresser_1_m3"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2415 0.8150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3200 0.0110 0.0110"/></geometry>
      <material name="Dresser_1_m4"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1450 0.2305 0.8150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_1_m5"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1450 0.2305 0.8150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_1_m6"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2160 0.4875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Dresser_1_t7.obj" scale="1 1 1"/></geometry>
      <material name="Dresser_1_m7"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2415 0.5500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3200 0.0110 0.0110"/></geometry>
      <material name="Dresser_1_m8"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1450 0.2305 0.5500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_1_m9"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1450 0.2305 0.5500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_1_m10"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2160 0.2225" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Dresser_1_t11.obj" scale="1 1 1"/></geometry>
      <material name="Dresser_1_m11"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2415 0.2850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3200 0.0110 0.0110"/></geometry>
      <material name="Dresser_1_m12"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1450 0.2305 0.2850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_1_m13"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1450 0.2305 0.2850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_1_m14"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
  </link>
</robot>
