<?xml version="1.0"?>
<!-- acrg-bench asset Nightstand_0; written by acrg-bench build-assets -->
<robot name="Nightstand_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0060 0.4134" rpy="0 0 0"/>
      <mass value="12.0000"/>
      <inertia ixx="0.4625" ixy="0" ixz="0" iyy="0.5050" iyz="0" izz="0.3625"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.5375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Nightstand_0_t0.obj" scale="1 1 1"/></geometry>
      <material name="Nightstand_0_m0"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.5375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4500 0.3800 0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2050 -0.1700 0.2625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0350 0.5250"/></geometry>
      <material name="Nightstand_0_m1"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2050 -0.1700 0.2625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0350 0.5250"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2050 0.1700 0.2625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0350 0.5250"/></geometry>
      <material name="Nightstand_0_m2"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2050 0.1700 0.2625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0350 0.5250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2050 -0.1700 0.2625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0350 0.5250"/></geometry>
      <material name="Nightstand_0_m3"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2050 -0.1700 0.2625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0350 0.5250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2050 0.1700 0.2625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0350 0.5250"/></geometry>
      <material name="Nightstand_0_m4"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2050 0.1700 0.2625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0350 0.5250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0085 0.4375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3800 0.3270 0.1750"/></geometry>
      <material name="Nightstand_0_m5"><color rgba="0.5760 0.4320 0.2720 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0085 0.4375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3800 0.3270 0.1750"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.1810 0.4375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Nightstand_0_t6.obj" scale="1 1 1"/></geometry>
      <material name="Nightstand_0_m6"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2000 0.4375" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Nightstand_0_v7.obj" scale="1 1 1"/></geometry>
      <material name="Nightstand_0_m7"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.1300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3800 0.3100 0.0200"/></geometry>
      <material name="Nightstand_0_m8"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.1300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3800 0.3100 0.0200"/></geometry>
    </collision>
  </link>
</robot>
