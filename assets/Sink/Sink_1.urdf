<?xml version="1.0"?>
<!-- acrg-bench asset Sink_1; written by acrg-bench build-assets -->
<robot name="Sink_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0553 0.0729" rpy="0 0 0"/>
      <mass value="10.0000"/>
      <inertia ixx="0.3703" ixy="0" ixz="0" iyy="0.6407" iyz="0" izz="0.7280"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7500 0.5000 0.0200"/></geometry>
      <material name="Sink_1_m0"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7500 0.5000 0.0200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2400 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7500 0.0200 0.2000"/></geometry>
      <material name="Sink_1_m1"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.2400 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7500 0.0200 0.2000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2150 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7500 0.0700 0.2000"/></geometry>
      <material name="Sink_1_m2"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2150 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7500 0.0700 0.2000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3650 0.0250 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.4100 0.2000"/></geometry>
      <material name="Sink_1_m3"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3650 0.0250 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.4100 0.2000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3650 0.0250 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.4100 0.2000"/></geometry>
      <material name="Sink_1_m4"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3650 0.0250 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.4100 0.2000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2460 0.1970" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7740 0.0320 0.0060"/></geometry>
      <material name="Sink_1_m5"><color rgba="0.6624 0.6716 0.6900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2210 0.1970" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7740 0.0820 0.0060"/></geometry>
      <material name="Sink_1_m6"><color rgba="0.6624 0.6716 0.6900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3710 0.0250 0.1970" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0320 0.4100 0.0060"/></geometry>
      <material name="Sink_1_m7"><color rgba="0.6624 0.6716 0.6900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3710 0.0250 0.1970" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0320 0.4100 0.0060"/></geometry>
      <material name="Sink_1_m8"><color rgba="0.6624 0.6716 0.6900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0250 0.0850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.4100 0.1700"/></geometry>
      <material name="Sink_1_m9"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0250 0.0850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.4100 0.1700"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1825 0.0250 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_1_v10.obj" scale="1 1 1"/></geometry>
      <material name="Sink_1_m10"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1825 0.0250 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_1_v11.obj" scale="1 1 1"/></geometry>
      <material name="Sink_1_m11"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1825 0.0250 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_1_v12.obj" scale="1 1 1"/></geometry>
      <material name="Sink_1_m12"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1825 0.0250 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_1_v13.obj" scale="1 1 1"/></geometry>
      <material name="Sink_1_m13"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2150 0.2100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_1_v14.obj" scale="1 1 1"/></geometry>
      <material name="Sink_1_m14"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2150 0.3100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_1_v15.obj" scale="1 1 1"/></geometry>
      <material name="Sink_1_m15"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1150 0.3950" rpy="0.0000 1.6208 1.5708"/>
      <geometry><mesh filename="meshes/Sink_1_v16.obj" scale="1 1 1"/></geometry>
      <material name="Sink_1_m16"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2150 0.4000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_1_v17.obj" scale="1 1 1"/></geometry>
      <material name="Sink_1_m17"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 -0.2200 0.2600" rpy="0.0000 1.1970 -0.1974"/>
      <geometry><mesh filename="meshes/Sink_1_v18.obj" scale="1 1 1"/></geometry>
      <material name="Sink_1_m18"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
  </link>
</robot>
