<?xml version="1.0"?>
<!-- acrg-bench asset Nightstand_2; written by acrg-bench build-assets -->
<robot name="Nightstand_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0086 0.3006" rpy="0 0 0"/>
      <mass value="12.0000"/>
      <inertia ixx="0.5364" ixy="0" ixz="0" iyy="0.6100" iyz="0" izz="0.4264"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.5875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Nightstand_2_t0.obj" scale="1 1 1"/></geometry>
      <material name="Nightstand_2_m0"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.5875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5000 0.4000 0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0090 0.2875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Nightstand_2_t1.obj" scale="1 1 1"/></geometry>
      <material name="Nightstand_2_m1"><color rgba="0.3280 0.2132 0.1312 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0090 0.2875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5000 0.3820 0.5750"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.1910 0.4790" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Nightstand_2_t2.obj" scale="1 1 1"/></geometry>
      <material name="Nightstand_2_m2"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2100 0.4790" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Nightstand_2_v3.obj" scale="1 1 1"/></geometry>
      <material name="Nightstand_2_m3"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1910 0.2190" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Nightstand_2_t4.obj" scale="1 1 1"/></geometry>
      <material name="Nightstand_2_m4"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1950 0.2100 0.2880" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Nightstand_2_v5.obj" scale="1 1 1"/></geometry>
      <material name="Nightstand_2_m5"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1870 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4800 0.0100 0.0500"/></geometry>
      <material name="Nightstand_2_m6"><color rgba="0.2400 0.1560 0.0960 1.0000"/></material>
    </visual>
  </link>
</robot>
