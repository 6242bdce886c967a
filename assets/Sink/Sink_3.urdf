<?xml version="1.0"?>
<!-- acrg-bench asset Sink_3; written by acrg-bench build-assets -->
<robot name="Sink_3">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0448 0.0513" rpy="0 0 0"/>
      <mass value="10.0000"/>
      <inertia ixx="0.2027" ixy="0" ixz="0" iyy="0.2481" iyz="0" izz="0.3450"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4600 0.4000 0.0200"/></geometry>
      <material name="Sink_3_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4600 0.4000 0.0200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.1900 0.0700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4600 0.0200 0.1400"/></geometry>
      <material name="Sink_3_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.1900 0.0700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4600 0.0200 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1600 0.0700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4600 0.0800 0.1400"/></geometry>
      <material name="Sink_3_m2"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1600 0.0700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4600 0.0800 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2200 0.0300 0.0700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3000 0.1400"/></geometry>
      <material name="Sink_3_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2200 0.0300 0.0700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3000 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2200 0.0300 0.0700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3000 0.1400"/></geometry>
      <material name="Sink_3_m4"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2200 0.0300 0.0700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3000 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.1960 0.1370" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4840 0.0320 0.0060"/></geometry>
      <material name="Sink_3_m5"><color rgba="0.8464 0.8464 0.8280 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1660 0.1370" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4840 0.0920 0.0060"/></geometry>
      <material name="Sink_3_m6"><color rgba="0.8464 0.8464 0.8280 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2260 0.0300 0.1370" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0320 0.3000 0.0060"/></geometry>
      <material name="Sink_3_m7"><color rgba="0.8464 0.8464 0.8280 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2260 0.0300 0.1370" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0320 0.3000 0.0060"/></geometry>
      <material name="Sink_3_m8"><color rgba="0.8464 0.8464 0.8280 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0300 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_3_v9.obj" scale="1 1 1"/></geometry>
      <material name="Sink_3_m9"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0300 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_3_v10.obj" scale="1 1 1"/></geometry>
      <material name="Sink_3_m10"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1600 0.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_3_v11.obj" scale="1 1 1"/></geometry>
      <material name="Sink_3_m11"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1600 0.2000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_3_v12.obj" scale="1 1 1"/></geometry>
      <material name="Sink_3_m12"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1100 0.2350" rpy="0.0000 1.6705 1.5708"/>
      <geometry><mesh filename="meshes/Sink_3_v13.obj" scale="1 1 1"/></geometry>
      <material name="Sink_3_m13"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1600 0.2400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_3_v14.obj" scale="1 1 1"/></geometry>
      <material name="Sink_3_m14"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 -0.1650 0.2000" rpy="0.0000 1.1970 -0.1974"/>
      <geometry><mesh filename="meshes/Sink_3_v15.obj" scale="1 1 1"/></geometry>
      <material name="Sink_3_m15"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
  </link>
</robot>
