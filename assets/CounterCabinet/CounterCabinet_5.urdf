<?xml version="1.0"?>
<!-- acrg-bench asset CounterCabinet_5; written by acrg-bench build-assets -->
<robot name="CounterCabinet_5">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0121 0.4560" rpy="0 0 0"/>
      <mass value="70.0000"/>
      <inertia ixx="6.9673" ixy="0" ixz="0" iyy="10.5583" iyz="0" izz="8.0757"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0100 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CounterCabinet_5_t0.obj" scale="1 1 1"/></geometry>
      <material name="CounterCabinet_5_m0"><color rgba="0.5760 0.4320 0.2720 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.5800 0.7600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0400 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.5200 0.1000"/></geometry>
      <material name="CounterCabinet_5_m1"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0400 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.5200 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0100 0.8800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CounterCabinet_5_t2.obj" scale="1 1 1"/></geometry>
      <material name="CounterCabinet_5_m2"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0100 0.8800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.6200 0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2500 0.2890 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CounterCabinet_5_t3.obj" scale="1 1 1"/></geometry>
      <material name="CounterCabinet_5_m3"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.3080 0.7600" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CounterCabinet_5_v4.obj" scale="1 1 1"/></geometry>
      <material name="CounterCabinet_5_m4"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2500 0.2890 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CounterCabinet_5_t5.obj" scale="1 1 1"/></geometry>
      <material name="CounterCabinet_5_m5"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.3080 0.7600" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CounterCabinet_5_v6.obj" scale="1 1 1"/></geometry>
      <material name="CounterCabinet_5_m6"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
  </link>
</robot>
