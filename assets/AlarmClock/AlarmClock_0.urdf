<?xml version="1.0"?>
<!-- acrg-bench asset AlarmClock_0; written by acrg-bench build-assets -->
<robot name="AlarmClock_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0015 0.0529" rpy="0 0 0"/>
      <mass value="0.3000"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0008" iyz="0" izz="0.0007"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0015 0.0440" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1500 0.0700 0.0880"/></geometry>
      <material name="AlarmClock_0_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0015 0.0440" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1500 0.0700 0.0880"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0015 0.0940" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1500 0.0460 0.0120"/></geometry>
      <material name="AlarmClock_0_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0015 0.0940" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1500 0.0460 0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0245 0.0880" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_0_v2.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_0_m2"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0245 0.0880" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0120" length="0.1500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0215 0.0880" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_0_v3.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_0_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0215 0.0880" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0120" length="0.1500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0345 0.0470" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1280 0.0020 0.0580"/></geometry>
      <material name="AlarmClock_0_m4"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0435 0.0360 0.0557" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0049 0.0010 0.0174"/></geometry>
      <material name="AlarmClock_0_m5"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0435 0.0360 0.0383" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0049 0.0010 0.0174"/></geometry>
      <material name="AlarmClock_0_m6"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0261 0.0360 0.0644" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0174 0.0010 0.0049"/></geometry>
      <material name="AlarmClock_0_m7"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0174 0.0360 0.0557" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0049 0.0010 0.0174"/></geometry>
      <material name="AlarmClock_0_m8"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0261 0.0360 0.0296" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0174 0.0010 0.0049"/></geometry>
      <material name="AlarmClock_0_m9"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0348 0.0360 0.0383" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0049 0.0010 0.0174"/></geometry>
      <material name="AlarmClock_0_m10"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0261 0.0360 0.0470" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0174 0.0010 0.0049"/></geometry>
      <material name="AlarmClock_0_m11"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0360 0.0383" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0049 0.0010 0.0049"/></geometry>
      <material name="AlarmClock_0_m12"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0360 0.0557" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0049 0.0010 0.0049"/></geometry>
      <material name="AlarmClock_0_m13"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0261 0.0360 0.0644" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0174 0.0010 0.0049"/></geometry>
      <material name="AlarmClock_0_m14"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0348 0.0360 0.0557" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0049 0.0010 0.0174"/></geometry>
      <material name="AlarmClock_0_m15"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0348 0.0360 0.0383" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0049 0.0010 0.0174"/></geometry>
      <material name="AlarmClock_0_m16"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0261 0.0360 0.0296" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0174 0.0010 0.0049"/></geometry>
      <material name="AlarmClock_0_m17"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0261 0.0360 0.0470" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0174 0.0010 0.0049"/></geometry>
      <material name="AlarmClock_0_m18"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0522 0.0360 0.0644" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0174 0.0010 0.0049"/></geometry>
      <material name="AlarmClock_0_m19"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0609 0.0360 0.0557" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0049 0.0010 0.0174"/></geometry>
      <material name="AlarmClock_0_m20"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0609 0.0360 0.0383" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0049 0.0010 0.0174"/></geometry>
      <material name="AlarmClock_0_m21"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0522 0.0360 0.0296" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0174 0.0010 0.0049"/></geometry>
      <material name="AlarmClock_0_m22"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0435 0.0360 0.0383" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0049 0.0010 0.0174"/></geometry>
      <material name="AlarmClock_0_m23"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0435 0.0360 0.0557" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0049 0.0010 0.0174"/></geometry>
      <material name="AlarmClock_0_m24"><color rgba="1.0000 0.3000 0.2500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0065 0.1030" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0675 0.0250 0.0060"/></geometry>
      <material name="AlarmClock_0_m25"><color rgba="0.7360 0.7360 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0525 -0.0115 0.1020" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_0_v26.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_0_m26"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
  </link>
</robot>
