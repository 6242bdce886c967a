<?xml version="1.0"?>
<!-- acrg-bench asset Candle_2; written by acrg-bench build-assets -->
<robot name="Candle_2">
  <link name="base">
    <inertial>
      <origin xyz="-0.0387 0.0000 0.0423" rpy="0 0 0"/>
      <mass value="0.5000"/>
      <inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.0019" iyz="0" izz="0.0019"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_2_glass_v.obj" scale="1 1 1"/></geometry>
      <material name="Candle_2_m0"><color rgba="0.5200 0.3000 0.1000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_2_glass.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0513 0.0000 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_2_v1.obj" scale="1 1 1"/></geometry>
      <material name="Candle_2_m1"><color rgba="0.9500 0.9300 0.8500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_2_label_v.obj" scale="1 1 1"/></geometry>
      <material name="Candle_2_m2"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_2_lid_v.obj" scale="1 1 1"/></geometry>
      <material name="Candle_2_m3"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_2_lid.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0513 0.0000 0.0680" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="Candle_2_m4"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
  </link>
</robot>
