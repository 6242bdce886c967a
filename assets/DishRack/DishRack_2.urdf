<?xml version="1.0"?>
<!-- acrg-bench asset DishRack_2; written by acrg-bench build-assets -->
<robot name="DishRack_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0100" rpy="0 0 0"/>
      <mass value="1.4000"/>
      <inertia ixx="0.0134" ixy="0" ixz="0" iyy="0.0261" iyz="0" izz="0.0285"/>
    </inertial>
    <visual>
      <origin xyz="-0.2000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.2600 0.0200"/></geometry>
      <material name="DishRack_2_m0"><color rgba="0.7600 0.6000 0.4200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.2600 0.0200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2000 -0.1200 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0200 0.1200"/></geometry>
      <material name="DishRack_2_m1"><color rgba="0.7600 0.6000 0.4200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2000 0.1200 0.0360" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0200 0.0720"/></geometry>
      <material name="DishRack_2_m2"><color rgba="0.7600 0.6000 0.4200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.2600 0.0200"/></geometry>
      <material name="DishRack_2_m3"><color rgba="0.7600 0.6000 0.4200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.2600 0.0200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2000 -0.1200 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0200 0.1200"/></geometry>
      <material name="DishRack_2_m4"><color rgba="0.7600 0.6000 0.4200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2000 0.1200 0.0360" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0200 0.0720"/></geometry>
      <material name="DishRack_2_m5"><color rgba="0.7600 0.6000 0.4200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1200 0.1100" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_2_v6.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_2_m6"><color rgba="0.6840 0.5400 0.3780 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1200 0.0620" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_2_v7.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_2_m7"><color rgba="0.6840 0.5400 0.3780 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0400 0.0200" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_2_v8.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_2_m8"><color rgba="0.6840 0.5400 0.3780 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0400 0.0200" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_2_v9.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_2_m9"><color rgba="0.6840 0.5400 0.3780 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_2_bowl_v.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_2_m10"><color rgba="0.9000 0.8800 0.8200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1200 0.0000 0.1180" rpy="0.0000 1.4508 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_2_v11.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_2_m11"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_2_plate1_v.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_2_m12"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0600 0.0000 0.1130" rpy="0.0000 1.4508 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_2_v13.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_2_m13"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_2_plate2_v.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_2_m14"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.1180" rpy="0.0000 1.4508 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_2_v15.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_2_m15"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_2_plate3_v.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_2_m16"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
  </link>
</robot>
