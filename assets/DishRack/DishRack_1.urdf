<?xml version="1.0"?>
<!-- acrg-bench asset DishRack_1; written by acrg-bench build-assets -->
<robot name="DishRack_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0125 0.0248" rpy="0 0 0"/>
      <mass value="1.4000"/>
      <inertia ixx="0.0194" ixy="0" ixz="0" iyy="0.0261" iyz="0" izz="0.0345"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0125 0.0070" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4200 0.3200 0.0140"/></geometry>
      <material name="DishRack_1_m0"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0125 0.0070" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4200 0.3200 0.0140"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.1575 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4200 0.0300 0.0060"/></geometry>
      <material name="DishRack_1_m1"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0125 0.0180" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4000 0.3000 0.0080"/></geometry>
      <material name="DishRack_1_m2"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0125 0.0180" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4000 0.3000 0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1960 -0.0125 0.0740" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.3000 0.1200"/></geometry>
      <material name="DishRack_1_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1960 -0.0125 0.0740" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.3000 0.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1960 -0.0125 0.0740" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.3000 0.1200"/></geometry>
      <material name="DishRack_1_m4"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1960 -0.0125 0.0740" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.3000 0.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1585 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4000 0.0080 0.0720"/></geometry>
      <material name="DishRack_1_m5"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1585 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4000 0.0080 0.0720"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1500 -0.1585 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0090 0.0250"/></geometry>
      <material name="DishRack_1_m6"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0900 -0.1585 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0090 0.0250"/></geometry>
      <material name="DishRack_1_m7"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0300 -0.1585 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0090 0.0250"/></geometry>
      <material name="DishRack_1_m8"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0300 -0.1585 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0090 0.0250"/></geometry>
      <material name="DishRack_1_m9"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0900 -0.1585 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0090 0.0250"/></geometry>
      <material name="DishRack_1_m10"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1500 -0.1585 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0090 0.0250"/></geometry>
      <material name="DishRack_1_m11"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1335 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4000 0.0080 0.0720"/></geometry>
      <material name="DishRack_1_m12"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.1335 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4000 0.0080 0.0720"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1500 0.1335 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0090 0.0250"/></geometry>
      <material name="DishRack_1_m13"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0900 0.1335 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0090 0.0250"/></geometry>
      <material name="DishRack_1_m14"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0300 0.1335 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0090 0.0250"/></geometry>
      <material name="DishRack_1_m15"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0300 0.1335 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0090 0.0250"/></geometry>
      <material name="DishRack_1_m16"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0900 0.1335 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0090 0.0250"/></geometry>
      <material name="DishRack_1_m17"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1500 0.1335 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0090 0.0250"/></geometry>
      <material name="DishRack_1_m18"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_1_cup_v.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_1_m19"><color rgba="0.2200 0.4700 0.4900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1000 -0.0125 0.1180" rpy="0.0000 1.4508 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_1_v20.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_1_m20"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_1_plate1_v.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_1_m21"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0400 -0.0125 0.1180" rpy="0.0000 1.4508 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_1_v22.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_1_m22"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_1_plate2_v.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_1_m23"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
  </link>
</robot>
