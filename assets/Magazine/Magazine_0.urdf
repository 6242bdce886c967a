<?xml version="1.0"?>
<!-- acrg-bench asset Magazine_0; written by acrg-bench build-assets -->
<robot name="Magazine_0">
  <link name="base">
    <inertial>
      <origin xyz="-0.0034 0.0028 0.0093" rpy="0 0 0"/>
      <mass value="0.9000"/>
      <inertia ixx="0.0073" ixy="0" ixz="0" iyy="0.0050" iyz="0" izz="0.0122"/>
    </inertial>
    <visual>
      <origin xyz="-0.0028 0.0028 0.0030" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2100 0.2800 0.0050"/></geometry>
      <material name="Magazine_0_m0"><color rgba="0.9600 0.9600 0.9300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0028 0.0028 0.0030" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2100 0.2800 0.0050"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0028 0.0028 0.0059" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2110 0.2810 0.0008"/></geometry>
      <material name="Magazine_0_m1"><color rgba="0.2200 0.4700 0.4900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0028 -0.0196 0.0066" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1680 0.1540 0.0006"/></geometry>
      <material name="Magazine_0_m2"><color rgba="0.9300 0.8100 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0028 0.1036 0.0066" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1680 0.0336 0.0006"/></geometry>
      <material name="Magazine_0_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1078 0.0028 0.0030" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.2810 0.0060"/></geometry>
      <material name="Magazine_0_m4"><color rgba="0.2200 0.4700 0.4900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0072 -0.0032 0.0087" rpy="0.0000 0.0000 0.1200"/>
      <geometry><box size="0.2100 0.2800 0.0040"/></geometry>
      <material name="Magazine_0_m5"><color rgba="0.9600 0.9600 0.9300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0072 -0.0032 0.0087" rpy="0.0000 0.0000 0.1200"/>
      <geometry><box size="0.2100 0.2800 0.0040"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0072 -0.0032 0.0111" rpy="0.0000 0.0000 0.1200"/>
      <geometry><box size="0.2110 0.2810 0.0008"/></geometry>
      <material name="Magazine_0_m6"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0098 -0.0254 0.0118" rpy="0.0000 0.0000 0.1200"/>
      <geometry><box size="0.1680 0.1540 0.0006"/></geometry>
      <material name="Magazine_0_m7"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0049 0.0969 0.0118" rpy="0.0000 0.0000 0.1200"/>
      <geometry><box size="0.1680 0.0336 0.0006"/></geometry>
      <material name="Magazine_0_m8"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0971 -0.0157 0.0087" rpy="0.0000 0.0000 0.1200"/>
      <geometry><box size="0.0040 0.2810 0.0050"/></geometry>
      <material name="Magazine_0_m9"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0108 0.0068 0.0149" rpy="0.0000 0.0000 -0.0800"/>
      <geometry><box size="0.2100 0.2800 0.0060"/></geometry>
      <material name="Magazine_0_m10"><color rgba="0.9600 0.9600 0.9300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0108 0.0068 0.0149" rpy="0.0000 0.0000 -0.0800"/>
      <geometry><box size="0.2100 0.2800 0.0060"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0108 0.0068 0.0183" rpy="0.0000 0.0000 -0.0800"/>
      <geometry><box size="0.2110 0.2810 0.0008"/></geometry>
      <material name="Magazine_0_m11"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0126 -0.0155 0.0190" rpy="0.0000 0.0000 -0.0800"/>
      <geometry><box size="0.1680 0.1540 0.0006"/></geometry>
      <material name="Magazine_0_m12"><color rgba="0.8800 0.5000 0.1500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0028 0.1073 0.0190" rpy="0.0000 0.0000 -0.0800"/>
      <geometry><box size="0.1680 0.0336 0.0006"/></geometry>
      <material name="Magazine_0_m13"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1155 0.0152 0.0149" rpy="0.0000 0.0000 -0.0800"/>
      <geometry><box size="0.0040 0.2810 0.0070"/></geometry>
      <material name="Magazine_0_m14"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
  </link>
</robot>
