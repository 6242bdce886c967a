<?xml version="1.0"?>
<!-- acrg-bench asset Chair_2; written by acrg-bench build-assets -->
<robot name="Chair_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.1101 0.5402" rpy="0 0 0"/>
      <mass value="5.0000"/>
      <inertia ixx="0.5418" ixy="0" ixz="0" iyy="0.5232" iyz="0" izz="0.3397"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.1529 0.0675" rpy="0.0000 0.0500 1.5708"/>
      <geometry><box size="0.3004 0.0400 0.0250"/></geometry>
      <material name="Chair_2_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.1529 0.0675" rpy="0.0000 0.0500 1.5708"/>
      <geometry><box size="0.3004 0.0400 0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.3029 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_2_v1.obj" scale="1 1 1"/></geometry>
      <material name="Chair_2_m1"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.3029 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.3029 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0200 0.0250"/></geometry>
      <material name="Chair_2_m2"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1427 0.0492 0.0675" rpy="0.0000 0.0500 2.8274"/>
      <geometry><box size="0.3004 0.0400 0.0250"/></geometry>
      <material name="Chair_2_m3"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1427 0.0492 0.0675" rpy="0.0000 0.0500 2.8274"/>
      <geometry><box size="0.3004 0.0400 0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2853 0.0956 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="Chair_2_m4"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2853 0.0956 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2853 0.0956 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0200 0.0250"/></geometry>
      <material name="Chair_2_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0882 -0.1185 0.0675" rpy="0.0000 0.0500 -2.1991"/>
      <geometry><box size="0.3004 0.0400 0.0250"/></geometry>
      <material name="Chair_2_m6"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0882 -0.1185 0.0675" rpy="0.0000 0.0500 -2.1991"/>
      <geometry><box size="0.3004 0.0400 0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1763 -0.2398 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_2_v7.obj" scale="1 1 1"/></geometry>
      <material name="Chair_2_m7"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1763 -0.2398 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1763 -0.2398 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0200 0.0250"/></geometry>
      <material name="Chair_2_m8"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0882 -0.1185 0.0675" rpy="0.0000 0.0500 -0.9425"/>
      <geometry><box size="0.3004 0.0400 0.0250"/></geometry>
      <material name="Chair_2_m9"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0882 -0.1185 0.0675" rpy="0.0000 0.0500 -0.9425"/>
      <geometry><box size="0.3004 0.0400 0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1763 -0.2398 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_2_v10.obj" scale="1 1 1"/></geometry>
      <material name="Chair_2_m10"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1763 -0.2398 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1763 -0.2398 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0200 0.0250"/></geometry>
      <material name="Chair_2_m11"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1427 0.0492 0.0675" rpy="0.0000 0.0500 0.3142"/>
      <geometry><box size="0.3004 0.0400 0.0250"/></geometry>
      <material name="Chair_2_m12"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1427 0.0492 0.0675" rpy="0.0000 0.0500 0.3142"/>
      <geometry><box size="0.3004 0.0400 0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2853 0.0956 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_2_v13.obj" scale="1 1 1"/></geometry>
      <material name="Chair_2_m13"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2853 0.0956 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2853 0.0956 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0200 0.0250"/></geometry>
      <material name="Chair_2_m14"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0029 0.0750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_2_v15.obj" scale="1 1 1"/></geometry>
      <material name="Chair_2_m15"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0029 0.0750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0450" length="0.0500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0029 0.2500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_2_v16.obj" scale="1 1 1"/></geometry>
      <material name="Chair_2_m16"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0029 0.2500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0280" length="0.3000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0029 0.4000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2000 0.2000 0.0400"/></geometry>
      <material name="Chair_2_m17"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0029 0.4600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4800 0.4600 0.0800"/></geometry>
      <material name="Chair_2_m18"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0029 0.4600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4800 0.4600 0.0800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2471 0.5500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0500 0.5000"/></geometry>
      <material name="Chair_2_m19"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2671 0.7200" rpy="0.1000 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.0800 0.4200"/></geometry>
      <material name="Chair_2_m20"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2671 0.7200" rpy="0.1000 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.0800 0.4200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2200 -0.0371 0.5800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.2000"/></geometry>
      <material name="Chair_2_m21"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2200 -0.0171 0.6900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.2600 0.0300"/></geometry>
      <material name="Chair_2_m22"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2200 -0.0371 0.5800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.2000"/></geometry>
      <material name="Chair_2_m23"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2200 -0.0171 0.6900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.2600 0.0300"/></geometry>
      <material name="Chair_2_m24"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
  </link>
</robot>
