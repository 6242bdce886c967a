<?xml version="1.0"?>
<!-- acrg-bench asset Chair_5; written by acrg-bench build-assets -->
<robot name="Chair_5">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0904 0.5239" rpy="0 0 0"/>
      <mass value="11.0000"/>
      <inertia ixx="1.0832" ixy="0" ixz="0" iyy="1.0830" iyz="0" izz="0.7018"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.1354 0.0710" rpy="0.0000 0.0666 1.5708"/>
      <geometry><box size="0.3007 0.0360 0.0220"/></geometry>
      <material name="Chair_5_m0"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.1354 0.0710" rpy="0.0000 0.0666 1.5708"/>
      <geometry><box size="0.3007 0.0360 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2854 0.0510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0280 0.0200 0.0200"/></geometry>
      <material name="Chair_5_m1"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2854 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_5_v2.obj" scale="1 1 1"/></geometry>
      <material name="Chair_5_m2"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.2854 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0240"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2854 0.0250" rpy="0.0000 1.5708 1.5708"/>
      <geometry><mesh filename="meshes/Chair_5_v3.obj" scale="1 1 1"/></geometry>
      <material name="Chair_5_m3"><color rgba="0.3560 0.3560 0.3630 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1427 0.0318 0.0710" rpy="0.0000 0.0666 2.8274"/>
      <geometry><box size="0.3007 0.0360 0.0220"/></geometry>
      <material name="Chair_5_m4"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1427 0.0318 0.0710" rpy="0.0000 0.0666 2.8274"/>
      <geometry><box size="0.3007 0.0360 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2853 0.0781 0.0510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0280 0.0200 0.0200"/></geometry>
      <material name="Chair_5_m5"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2853 0.0781 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_5_v6.obj" scale="1 1 1"/></geometry>
      <material name="Chair_5_m6"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2853 0.0781 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0240"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2853 0.0781 0.0250" rpy="0.0000 1.5708 2.8274"/>
      <geometry><mesh filename="meshes/Chair_5_v7.obj" scale="1 1 1"/></geometry>
      <material name="Chair_5_m7"><color rgba="0.3560 0.3560 0.3630 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0882 -0.1360 0.0710" rpy="0.0000 0.0666 -2.1991"/>
      <geometry><box size="0.3007 0.0360 0.0220"/></geometry>
      <material name="Chair_5_m8"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0882 -0.1360 0.0710" rpy="0.0000 0.0666 -2.1991"/>
      <geometry><box size="0.3007 0.0360 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1763 -0.2573 0.0510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0280 0.0200 0.0200"/></geometry>
      <material name="Chair_5_m9"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1763 -0.2573 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_5_v10.obj" scale="1 1 1"/></geometry>
      <material name="Chair_5_m10"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1763 -0.2573 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0240"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1763 -0.2573 0.0250" rpy="0.0000 1.5708 4.0841"/>
      <geometry><mesh filename="meshes/Chair_5_v11.obj" scale="1 1 1"/></geometry>
      <material name="Chair_5_m11"><color rgba="0.3560 0.3560 0.3630 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0882 -0.1360 0.0710" rpy="0.0000 0.0666 -0.9425"/>
      <geometry><box size="0.3007 0.0360 0.0220"/></geometry>
      <material name="Chair_5_m12"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0882 -0.1360 0.0710" rpy="0.0000 0.0666 -0.9425"/>
      <geometry><box size="0.3007 0.0360 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1763 -0.2573 0.0510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0280 0.0200 0.0200"/></geometry>
      <material name="Chair_5_m13"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1763 -0.2573 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_5_v14.obj" scale="1 1 1"/></geometry>
      <material name="Chair_5_m14"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1763 -0.2573 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0240"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1763 -0.2573 0.0250" rpy="0.0000 1.5708 5.3407"/>
      <geometry><mesh filename="meshes/Chair_5_v15.obj" scale="1 1 1"/></geometry>
      <material name="Chair_5_m15"><color rgba="0.3560 0.3560 0.3630 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1427 0.0318 0.0710" rpy="0.0000 0.0666 0.3142"/>
      <geometry><box size="0.3007 0.0360 0.0220"/></geometry>
      <material name="Chair_5_m16"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1427 0.0318 0.0710" rpy="0.0000 0.0666 0.3142"/>
      <geometry><box size="0.3007 0.0360 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2853 0.0781 0.0510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0280 0.0200 0.0200"/></geometry>
      <material name="Chair_5_m17"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2853 0.0781 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_5_v18.obj" scale="1 1 1"/></geometry>
      <material name="Chair_5_m18"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2853 0.0781 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0240"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2853 0.0781 0.0250" rpy="0.0000 1.5708 6.5973"/>
      <geometry><mesh filename="meshes/Chair_5_v19.obj" scale="1 1 1"/></geometry>
      <material name="Chair_5_m19"><color rgba="0.3560 0.3560 0.3630 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0146 0.0810" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_5_v20.obj" scale="1 1 1"/></geometry>
      <material name="Chair_5_m20"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0146 0.0810" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0350" length="0.0500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0146 0.2510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_5_v21.obj" scale="1 1 1"/></geometry>
      <material name="Chair_5_m21"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0146 0.2510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0220" length="0.3000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0146 0.4110" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1800 0.2000 0.0350"/></geometry>
      <material name="Chair_5_m22"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0146 0.4510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4600 0.4400 0.0500"/></geometry>
      <material name="Chair_5_m23"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0146 0.4510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4600 0.4400 0.0500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0146 0.4910" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4600 0.3800 0.0300"/></geometry>
      <material name="Chair_5_m24"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0146 0.4910" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4600 0.3800 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2046 0.4760" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Chair_5_v25.obj" scale="1 1 1"/></geometry>
      <material name="Chair_5_m25"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2046 0.4760" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0300" length="0.4600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.1754 0.4760" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Chair_5_v26.obj" scale="1 1 1"/></geometry>
      <material name="Chair_5_m26"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.1754 0.4760" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0300" length="0.4600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1646 0.4360" rpy="0.0000 1.4995 -1.5708"/>
      <geometry><mesh filename="meshes/Chair_5_v27.obj" scale="1 1 1"/></geometry>
      <material name="Chair_5_m27"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2571 0.4710" rpy="0.0000 0.6435 -1.5708"/>
      <geometry><mesh filename="meshes/Chair_5_v28.obj" scale="1 1 1"/></geometry>
      <material name="Chair_5_m28"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2821 0.5610" rpy="0.0000 0.0416 -1.5708"/>
      <geometry><mesh filename="meshes/Chair_5_v29.obj" scale="1 1 1"/></geometry>
      <material name="Chair_5_m29"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2346 0.4410" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_5_v30.obj" scale="1 1 1"/></geometry>
      <material name="Chair_5_m30"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2796 0.5010" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_5_v31.obj" scale="1 1 1"/></geometry>
      <material name="Chair_5_m31"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2846 0.6010" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0200 0.2000"/></geometry>
      <material name="Chair_5_m32"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2846 0.6010" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0200 0.2000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2596 0.7410" rpy="0.1000 0.0000 0.0000"/>
      <geometry><box size="0.4200 0.0700 0.3000"/></geometry>
      <material name="Chair_5_m33"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2596 0.7410" rpy="0.1000 0.0000 0.0000"/>
      <geometry><box size="0.4200 0.0700 0.3000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2226 0.7410" rpy="0.1000 0.0000 0.0000"/>
      <geometry><box size="0.3800 0.0100 0.2600"/></geometry>
      <material name="Chair_5_m34"><color rgba="0.3340 0.4240 0.5950 1.0000"/></material>
    </visual>
  </link>
</robot>
