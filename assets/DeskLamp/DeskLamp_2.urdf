<?xml version="1.0"?>
<!-- acrg-bench asset DeskLamp_2; written by acrg-bench build-assets -->
<robot name="DeskLamp_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0471 0.0136" rpy="0 0 0"/>
      <mass value="1.5000"/>
      <inertia ixx="0.0243" ixy="0" ixz="0" iyy="0.0198" iyz="0" izz="0.0101"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0456 0.0110" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DeskLamp_2_v0.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_2_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0456 0.0110" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0750" length="0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0656 0.0470" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DeskLamp_2_v1.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_2_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0656 0.0470" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0140" length="0.0500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0456 0.0235" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DeskLamp_2_v2.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_2_m2"><color rgba="0.9440 0.9440 0.9300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0400 -0.0056 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 0.0080 0.0060"/></geometry>
      <material name="DeskLamp_2_m3"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0806 0.1610" rpy="0.0000 0.1504 -1.5708"/>
      <geometry><mesh filename="meshes/DeskLamp_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_2_m4"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0456 0.3100" rpy="0.0000 0.7854 1.5708"/>
      <geometry><mesh filename="meshes/DeskLamp_2_v5.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_2_m5"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0956 0.2600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DeskLamp_2_v6.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_2_m6"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DeskLamp_2_shade_v.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_2_m7"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0457 0.2952" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DeskLamp_2_v8.obj" scale="1 1 1"/></geometry>
      <material name="DeskLamp_2_m8"><color rgba="1.0000 0.9300 0.7000 1.0000"/></material>
    </visual>
  </link>
</robot>
