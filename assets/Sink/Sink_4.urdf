<?xml version="1.0"?>
<!-- acrg-bench asset Sink_4; written by acrg-bench build-assets -->
<robot name="Sink_4">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0294 0.0748" rpy="0 0 0"/>
      <mass value="10.0000"/>
      <inertia ixx="0.1853" ixy="0" ixz="0" iyy="0.1932" iyz="0" izz="0.2588"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_4_basin.obj" scale="1 1 1"/></geometry>
      <material name="Sink_4_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_4_basin.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_4_rim.obj" scale="1 1 1"/></geometry>
      <material name="Sink_4_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0300 0.0135" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_4_v2.obj" scale="1 1 1"/></geometry>
      <material name="Sink_4_m2"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1640 0.0030" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0900 0.0600 0.0060"/></geometry>
      <material name="Sink_4_m3"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1640 0.0030" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0900 0.0600 0.0060"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1640 0.0160" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_4_v4.obj" scale="1 1 1"/></geometry>
      <material name="Sink_4_m4"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1640 0.1410" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_4_v5.obj" scale="1 1 1"/></geometry>
      <material name="Sink_4_m5"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1040 0.2510" rpy="0.0000 1.6539 1.5708"/>
      <geometry><mesh filename="meshes/Sink_4_v6.obj" scale="1 1 1"/></geometry>
      <material name="Sink_4_m6"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1640 0.2560" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_4_v7.obj" scale="1 1 1"/></geometry>
      <material name="Sink_4_m7"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 -0.1690 0.0660" rpy="0.0000 1.1970 -0.1974"/>
      <geometry><mesh filename="meshes/Sink_4_v8.obj" scale="1 1 1"/></geometry>
      <material name="Sink_4_m8"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
  </link>
</robot>
