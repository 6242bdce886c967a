<?xml version="1.0"?>
<!-- acrg-bench asset AlarmClock_2; written by acrg-bench build-assets -->
<robot name="AlarmClock_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0005 0.0501" rpy="0 0 0"/>
      <mass value="0.3000"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0007" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0005 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1240 0.0750 0.0100"/></geometry>
      <material name="AlarmClock_2_m0"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0005 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1240 0.0750 0.0100"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0005 0.0375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1100 0.0650 0.0550"/></geometry>
      <material name="AlarmClock_2_m1"><color rgba="0.7600 0.6000 0.4200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0005 0.0375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1100 0.0650 0.0550"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0005 0.0650" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_2_v2.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_2_m2"><color rgba="0.7600 0.6000 0.4200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0005 0.0650" rpy="1.5708 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0550" length="0.0650"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0330 0.0650" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_2_v3.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_2_m3"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_2_bezel_v.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_2_m4"><color rgba="0.8000 0.6400 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0345 0.0978" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0080"/></geometry>
      <material name="AlarmClock_2_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0164 0.0345 0.0934" rpy="0.0000 -0.5236 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0040"/></geometry>
      <material name="AlarmClock_2_m6"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0284 0.0345 0.0814" rpy="0.0000 -1.0472 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0040"/></geometry>
      <material name="AlarmClock_2_m7"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0328 0.0345 0.0650" rpy="0.0000 -1.5708 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0080"/></geometry>
      <material name="AlarmClock_2_m8"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0284 0.0345 0.0486" rpy="0.0000 -2.0944 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0040"/></geometry>
      <material name="AlarmClock_2_m9"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0164 0.0345 0.0366" rpy="0.0000 -2.6180 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0040"/></geometry>
      <material name="AlarmClock_2_m10"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0345 0.0322" rpy="0.0000 -3.1416 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0080"/></geometry>
      <material name="AlarmClock_2_m11"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0164 0.0345 0.0366" rpy="0.0000 -3.6652 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0040"/></geometry>
      <material name="AlarmClock_2_m12"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0284 0.0345 0.0486" rpy="0.0000 -4.1888 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0040"/></geometry>
      <material name="AlarmClock_2_m13"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0328 0.0345 0.0650" rpy="0.0000 -4.7124 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0080"/></geometry>
      <material name="AlarmClock_2_m14"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0284 0.0345 0.0814" rpy="0.0000 -5.2360 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0040"/></geometry>
      <material name="AlarmClock_2_m15"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0164 0.0345 0.0934" rpy="0.0000 -5.7596 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0040"/></geometry>
      <material name="AlarmClock_2_m16"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0087 0.0350 0.0600" rpy="0.0000 -2.0944 0.0000"/>
      <geometry><box size="0.0040 0.0010 0.0200"/></geometry>
      <material name="AlarmClock_2_m17"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0150 0.0350 0.0650" rpy="0.0000 -4.7124 0.0000"/>
      <geometry><box size="0.0025 0.0010 0.0300"/></geometry>
      <material name="AlarmClock_2_m18"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0350 0.0650" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_2_v19.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_2_m19"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
  </link>
</robot>
