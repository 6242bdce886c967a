<?xml version="1.0"?>
<!-- acrg-bench asset Candle_0; written by acrg-bench build-assets -->
<robot name="Candle_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0461" rpy="0 0 0"/>
      <mass value="0.4500"/>
      <inertia ixx="0.0011" ixy="0" ixz="0" iyy="0.0011" iyz="0" izz="0.0012"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_0_dish_v.obj" scale="1 1 1"/></geometry>
      <material name="Candle_0_m0"><color rgba="0.8000 0.7900 0.7600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_0_dish.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_0_wax_v.obj" scale="1 1 1"/></geometry>
      <material name="Candle_0_m1"><color rgba="0.9500 0.9300 0.8500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_0_wax.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.1080" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Candle_0_v2.obj" scale="1 1 1"/></geometry>
      <material name="Candle_0_m2"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
  </link>
</robot>
