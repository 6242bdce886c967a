<?xml version="1.0"?>
<!-- acrg-bench asset GarbageCan_2; written by acrg-bench build-assets -->
<robot name="GarbageCan_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.2073" rpy="0 0 0"/>
      <mass value="2.0000"/>
      <inertia ixx="0.0389" ixy="0" ixz="0" iyy="0.0389" iyz="0" izz="0.0329"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0052" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/GarbageCan_2_v0.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0052" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.1200" length="0.0100"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1350 0.0000 0.1802" rpy="0.0000 0.0831 0.0000"/>
      <geometry><mesh filename="meshes/GarbageCan_2_v1.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m1"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1269 0.0462 0.1802" rpy="0.0000 0.0831 0.3491"/>
      <geometry><mesh filename="meshes/GarbageCan_2_v2.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m2"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1034 0.0868 0.1802" rpy="0.0000 0.0831 0.6981"/>
      <geometry><mesh filename="meshes/GarbageCan_2_v3.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m3"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0675 0.1169 0.1802" rpy="0.0000 0.0831 1.0472"/>
      <geometry><mesh filename="meshes/GarbageCan_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m4"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0234 0.1329 0.1802" rpy="0.0000 0.0831 1.3963"/>
      <geometry><mesh filename="meshes/GarbageCan_2_v5.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0234 0.1329 0.1802" rpy="0.0000 0.0831 1.7453"/>
      <geometry><mesh filename="meshes/GarbageCan_2_v6.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m6"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0675 0.1169 0.1802" rpy="0.0000 0.0831 2.0944"/>
      <geometry><mesh filename="meshes/GarbageCan_2_v7.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m7"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1034 0.0868 0.1802" rpy="0.0000 0.0831 2.4435"/>
      <geometry><mesh filename="meshes/GarbageCan_2_v8.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m8"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1269 0.0462 0.1802" rpy="0.0000 0.0831 2.7925"/>
      <geometry><mesh filename="meshes/GarbageCan_2_v9.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m9"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1350 0.0000 0.1802" rpy="0.0000 0.0831 3.1416"/>
      <geometry><mesh filename="meshes/GarbageCan_2_v10.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m10"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1269 -0.0462 0.1802" rpy="0.0000 0.0831 -2.7925"/>
      <geometry><mesh filename="meshes/GarbageCan_2_v11.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m11"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1034 -0.0868 0.1802" rpy="0.0000 0.0831 -2.4435"/>
      <geometry><mesh filename="meshes/GarbageCan_2_v12.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m12"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0675 -0.1169 0.1802" rpy="0.0000 0.0831 -2.0944"/>
      <geometry><mesh filename="meshes/GarbageCan_2_v13.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m13"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0234 -0.1329 0.1802" rpy="0.0000 0.0831 -1.7453"/>
      <geometry><mesh filename="meshes/GarbageCan_2_v14.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m14"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0234 -0.1329 0.1802" rpy="0.0000 0.0831 -1.3963"/>
      <geometry><mesh filename="meshes/GarbageCan_2_v15.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m15"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0675 -0.1169 0.1802" rpy="0.0000 0.0831 -1.0472"/>
      <geometry><mesh filename="meshes/GarbageCan_2_v16.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m16"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1034 -0.0868 0.1802" rpy="0.0000 0.0831 -0.6981"/>
      <geometry><mesh filename="meshes/GarbageCan_2_v17.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m17"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1269 -0.0462 0.1802" rpy="0.0000 0.0831 -0.3491"/>
      <geometry><mesh filename="meshes/GarbageCan_2_v18.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m18"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/GarbageCan_2_ring0_v.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m19"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/GarbageCan_2_ring0.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/GarbageCan_2_ring1.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m20"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/GarbageCan_2_ring1.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/GarbageCan_2_ring2.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m21"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/GarbageCan_2_ring2.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/GarbageCan_2_top.obj" scale="1 1 1"/></geometry>
      <material name="GarbageCan_2_m22"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/GarbageCan_2_top.obj" scale="1 1 1"/></geometry>
    </collision>
  </link>
</robot>
