<?xml version="1.0"?>
<!-- acrg-bench asset AlarmClock_3; written by acrg-bench build-assets -->
<robot name="AlarmClock_3">
  <link name="base">
    <inertial>
      <origin xyz="0.0023 -0.0015 0.0576" rpy="0 0 0"/>
      <mass value="0.3000"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0008" iyz="0" izz="0.0006"/>
    </inertial>
    <visual>
      <origin xyz="0.0023 -0.0015 0.0490" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1300 0.0800 0.0980"/></geometry>
      <material name="AlarmClock_3_m0"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0023 -0.0015 0.0490" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1300 0.0800 0.0980"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0023 -0.0015 0.1040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1300 0.0560 0.0120"/></geometry>
      <material name="AlarmClock_3_m1"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0023 -0.0015 0.1040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1300 0.0560 0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0023 -0.0295 0.0980" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_3_v2.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_3_m2"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0023 -0.0295 0.0980" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0120" length="0.1300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0023 0.0265 0.0980" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_3_v3.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_3_m3"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0023 0.0265 0.0980" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0120" length="0.1300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0023 0.0395 0.0517" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1080 0.0020 0.0638"/></geometry>
      <material name="AlarmClock_3_m4"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0502 0.0410 0.0613" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0054 0.0010 0.0191"/></geometry>
      <material name="AlarmClock_3_m5"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0502 0.0410 0.0421" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0054 0.0010 0.0191"/></geometry>
      <material name="AlarmClock_3_m6"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0310 0.0410 0.0708" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0191 0.0010 0.0054"/></geometry>
      <material name="AlarmClock_3_m7"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0215 0.0410 0.0613" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0054 0.0010 0.0191"/></geometry>
      <material name="AlarmClock_3_m8"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0310 0.0410 0.0326" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0191 0.0010 0.0054"/></geometry>
      <material name="AlarmClock_3_m9"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0406 0.0410 0.0421" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0054 0.0010 0.0191"/></geometry>
      <material name="AlarmClock_3_m10"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0310 0.0410 0.0517" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0191 0.0010 0.0054"/></geometry>
      <material name="AlarmClock_3_m11"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0023 0.0410 0.0421" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0054 0.0010 0.0054"/></geometry>
      <material name="AlarmClock_3_m12"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0023 0.0410 0.0613" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0054 0.0010 0.0054"/></geometry>
      <material name="AlarmClock_3_m13"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0264 0.0410 0.0708" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0191 0.0010 0.0054"/></geometry>
      <material name="AlarmClock_3_m14"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0359 0.0410 0.0613" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0054 0.0010 0.0191"/></geometry>
      <material name="AlarmClock_3_m15"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0359 0.0410 0.0421" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0054 0.0010 0.0191"/></geometry>
      <material name="AlarmClock_3_m16"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0264 0.0410 0.0326" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0191 0.0010 0.0054"/></geometry>
      <material name="AlarmClock_3_m17"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0264 0.0410 0.0517" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0191 0.0010 0.0054"/></geometry>
      <material name="AlarmClock_3_m18"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0551 0.0410 0.0708" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0191 0.0010 0.0054"/></geometry>
      <material name="AlarmClock_3_m19"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0647 0.0410 0.0613" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0054 0.0010 0.0191"/></geometry>
      <material name="AlarmClock_3_m20"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0647 0.0410 0.0421" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0054 0.0010 0.0191"/></geometry>
      <material name="AlarmClock_3_m21"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0551 0.0410 0.0326" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0191 0.0010 0.0054"/></geometry>
      <material name="AlarmClock_3_m22"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0455 0.0410 0.0421" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0054 0.0010 0.0191"/></geometry>
      <material name="AlarmClock_3_m23"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0455 0.0410 0.0613" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0054 0.0010 0.0191"/></geometry>
      <material name="AlarmClock_3_m24"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0023 -0.0065 0.1130" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0585 0.0250 0.0060"/></geometry>
      <material name="AlarmClock_3_m25"><color rgba="0.4400 0.3040 0.1760 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0478 -0.0115 0.1120" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/AlarmClock_3_v26.obj" scale="1 1 1"/></geometry>
      <material name="AlarmClock_3_m26"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
  </link>
</robot>
