<?xml version="1.0"?>
<!-- acrg-bench asset AlarmClock_1; written by acrg-bench build-assets -->
<robot name="AlarmClock_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0458" rpy="0 0 0"/>
      <mass value="0.3000"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0007" iyz="0" izz="0.0004"/>
    </inertial>
    <visual>
      <origin xyz="-0.0300 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0650 0.0120"/></geometry>
      <material name="AlarmClock_1_m0"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0300 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0650 0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0260 0.0000 0.0160" rpy="0.0000 2.3562 3.1416"/>
      <geometry><mesh filename="meshes/AlarmClock_1_v1.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_1_m1"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_1_bell0_v.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_1_m2"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0300 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0650 0.0120"/></geometry>
      <material name="AlarmClock_1_m3"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0300 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0650 0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0260 0.0000 0.0160" rpy="0.0000 2.3562 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_1_v4.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_1_m4"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_1_bell2_v.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_1_m5"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0520" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_1_v6.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_1_m6"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0520" rpy="1.5708 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0400" length="0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.1100" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_1_v7.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_1_m7"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.1040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_1_v8.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_1_m8"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.1180" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_1_v9.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_1_m9"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0210 0.0520" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_1_v10.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_1_m10"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_1_bezel_v.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_1_m11"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0225 0.0809" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0080"/></geometry>
      <material name="AlarmClock_1_m12"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0144 0.0225 0.0770" rpy="0.0000 -0.5236 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0040"/></geometry>
      <material name="AlarmClock_1_m13"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0250 0.0225 0.0664" rpy="0.0000 -1.0472 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0040"/></geometry>
      <material name="AlarmClock_1_m14"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0289 0.0225 0.0520" rpy="0.0000 -1.5708 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0080"/></geometry>
      <material name="AlarmClock_1_m15"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0250 0.0225 0.0376" rpy="0.0000 -2.0944 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0040"/></geometry>
      <material name="AlarmClock_1_m16"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0144 0.0225 0.0270" rpy="0.0000 -2.6180 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0040"/></geometry>
      <material name="AlarmClock_1_m17"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0225 0.0231" rpy="0.0000 -3.1416 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0080"/></geometry>
      <material name="AlarmClock_1_m18"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0144 0.0225 0.0270" rpy="0.0000 -3.6652 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0040"/></geometry>
      <material name="AlarmClock_1_m19"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0250 0.0225 0.0376" rpy="0.0000 -4.1888 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0040"/></geometry>
      <material name="AlarmClock_1_m20"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0289 0.0225 0.0520" rpy="0.0000 -4.7124 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0080"/></geometry>
      <material name="AlarmClock_1_m21"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0250 0.0225 0.0664" rpy="0.0000 -5.2360 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0040"/></geometry>
      <material name="AlarmClock_1_m22"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0144 0.0225 0.0770" rpy="0.0000 -5.7596 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0040"/></geometry>
      <material name="AlarmClock_1_m23"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0074 0.0230 0.0568" rpy="0.0000 -5.2883 0.0000"/>
      <geometry><box size="0.0040 0.0010 0.0176"/></geometry>
      <material name="AlarmClock_1_m24"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0114 0.0230 0.0586" rpy="0.0000 -1.0472 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0264"/></geometry>
      <material name="AlarmClock_1_m25"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0230 0.0520" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_1_v26.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_1_m26"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
  </link>
</robot>
