<?xml version="1.0"?>
<!-- acrg-bench asset CounterCabinet_3; written by acrg-bench build-assets -->
<robot name="CounterCabinet_3">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0121 0.4560" rpy="0 0 0"/>
      <mass value="58.0000"/>
      <inertia ixx="5.7729" ixy="0" ixz="0" iyy="5.6550" iyz="0" izz="3.5979"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0100 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CounterCabinet_3_t0.obj" scale="1 1 1"/></geometry>
      <material name="CounterCabinet_3_m0"><color rgba="0.5760 0.4320 0.2720 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.5800 0.7600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0400 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.5200 0.1000"/></geometry>
      <material name="CounterCabinet_3_m1"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0400 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.5200 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0100 0.8800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CounterCabinet_3_t2.obj" scale="1 1 1"/></geometry>
      <material name="CounterCabinet_3_m2"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0100 0.8800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.6200 0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2890 0.7333" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CounterCabinet_3_t3.obj" scale="1 1 1"/></geometry>
      <material name="CounterCabinet_3_m3"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.3080 0.7900" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CounterCabinet_3_v4.obj" scale="1 1 1"/></geometry>
      <material name="CounterCabinet_3_m4"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2890 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CounterCabinet_3_t5.obj" scale="1 1 1"/></geometry>
      <material name="CounterCabinet_3_m5"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.3080 0.5367" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CounterCabinet_3_v6.obj" scale="1 1 1"/></geometry>
      <material name="CounterCabinet_3_m6"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2890 0.2267" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CounterCabinet_3_t7.obj" scale="1 1 1"/></geometry>
      <material name="CounterCabinet_3_m7"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.3080 0.2833" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CounterCabinet_3_v8.obj" scale="1 1 1"/></geometry>
      <material name="CounterCabinet_3_m8"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
  </link>
</robot>
