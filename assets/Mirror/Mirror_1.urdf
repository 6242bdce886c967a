<?xml version="1.0"?>
<!-- acrg-bench asset Mirror_1; written by acrg-bench build-assets -->
<robot name="Mirror_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0019 0.3500" rpy="0 0 0"/>
      <mass value="5.0000"/>
      <inertia ixx="0.2045" ixy="0" ixz="0" iyy="0.3083" iyz="0" izz="0.1045"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5000 0.0300 0.0500"/></geometry>
      <material name="Mirror_1_m0"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5000 0.0300 0.0500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.6750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5000 0.0300 0.0500"/></geometry>
      <material name="Mirror_1_m1"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.6750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5000 0.0300 0.0500"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2250 0.0000 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0300 0.6000"/></geometry>
      <material name="Mirror_1_m2"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2250 0.0000 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0300 0.6000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2250 0.0000 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0300 0.6000"/></geometry>
      <material name="Mirror_1_m3"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2250 0.0000 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0300 0.6000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0030 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4000 0.0240 0.6000"/></geometry>
      <material name="Mirror_1_m4"><color rgba="0.8000 0.8600 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0030 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4000 0.0240 0.6000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1450 0.0095 0.4925" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0010 0.2150"/></geometry>
      <material name="Mirror_1_m5"><color rgba="0.9200 0.9500 0.9700 1.0000"/></material>
    </visual>
  </link>
</robot>
