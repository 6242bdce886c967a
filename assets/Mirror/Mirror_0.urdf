<?xml version="1.0"?>
<!-- acrg-bench asset Mirror_0; written by acrg-bench build-assets -->
<robot name="Mirror_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0024 0.4000" rpy="0 0 0"/>
      <mass value="5.0000"/>
      <inertia ixx="0.2670" ixy="0" ixz="0" iyy="0.4167" iyz="0" izz="0.1504"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.0300 0.0300"/></geometry>
      <material name="Mirror_0_m0"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.0300 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.7850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.0300 0.0300"/></geometry>
      <material name="Mirror_0_m1"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.7850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.0300 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2850 0.0000 0.4000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.7400"/></geometry>
      <material name="Mirror_0_m2"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2850 0.0000 0.4000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.7400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2850 0.0000 0.4000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.7400"/></geometry>
      <material name="Mirror_0_m3"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2850 0.0000 0.4000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.7400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0030 0.4000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5400 0.0240 0.7400"/></geometry>
      <material name="Mirror_0_m4"><color rgba="0.8000 0.8600 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0030 0.4000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5400 0.0240 0.7400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2150 0.0095 0.5800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0010 0.2800"/></geometry>
      <material name="Mirror_0_m5"><color rgba="0.9200 0.9500 0.9700 1.0000"/></material>
    </visual>
  </link>
</robot>
