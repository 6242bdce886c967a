<?xml version="1.0"?>
<!-- acrg-bench asset Candle_1; written by acrg-bench build-assets -->
<robot name="Candle_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0450" rpy="0 0 0"/>
      <mass value="0.9000"/>
      <inertia ixx="0.0098" ixy="0" ixz="0" iyy="0.0121" iyz="0" izz="0.0034"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_1_holder0_v.obj" scale="1 1 1"/></geometry>
      <material name="Candle_1_m0"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_1_holder0.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_1_taper0_v.obj" scale="1 1 1"/></geometry>
      <material name="Candle_1_m1"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0550 0.0000 0.3450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_1_v2.obj" scale="1 1 1"/></geometry>
      <material name="Candle_1_m2"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_1_holder1_v.obj" scale="1 1 1"/></geometry>
      <material name="Candle_1_m3"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_1_holder1.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_1_taper1_v.obj" scale="1 1 1"/></geometry>
      <material name="Candle_1_m4"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0550 0.0000 0.3050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_1_v5.obj" scale="1 1 1"/></geometry>
      <material name="Candle_1_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
  </link>
</robot>
