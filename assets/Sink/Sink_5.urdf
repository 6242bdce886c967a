<?xml version="1.0"?>
<!-- acrg-bench asset Sink_5; written by acrg-bench build-assets -->
<robot name="Sink_5">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0293 0.0648" rpy="0 0 0"/>
      <mass value="10.0000"/>
      <inertia ixx="0.1651" ixy="0" ixz="0" iyy="0.2053" iyz="0" izz="0.2679"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_5_basin.obj" scale="1 1 1"/></geometry>
      <material name="Sink_5_m0"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_5_basin.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_5_rim.obj" scale="1 1 1"/></geometry>
      <material name="Sink_5_m1"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0300 0.0135" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_5_v2.obj" scale="1 1 1"/></geometry>
      <material name="Sink_5_m2"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1548 0.0030" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0900 0.0600 0.0060"/></geometry>
      <material name="Sink_5_m3"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1548 0.0030" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0900 0.0600 0.0060"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1548 0.0160" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_5_v4.obj" scale="1 1 1"/></geometry>
      <material name="Sink_5_m4"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1548 0.1310" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_5_v5.obj" scale="1 1 1"/></geometry>
      <material name="Sink_5_m5"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0948 0.2310" rpy="0.0000 1.6539 1.5708"/>
      <geometry><mesh filename="meshes/Sink_5_v6.obj" scale="1 1 1"/></geometry>
      <material name="Sink_5_m6"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1548 0.2360" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_5_v7.obj" scale="1 1 1"/></geometry>
      <material name="Sink_5_m7"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 -0.1598 0.0660" rpy="0.0000 1.1970 -0.1974"/>
      <geometry><mesh filename="meshes/Sink_5_v8.obj" scale="1 1 1"/></geometry>
      <material name="Sink_5_m8"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
  </link>
</robot>
