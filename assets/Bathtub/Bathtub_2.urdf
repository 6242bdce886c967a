<?xml version="1.0"?>
<!-- acrg-bench asset Bathtub_2; written by acrg-bench build-assets -->
<robot name="Bathtub_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.2700" rpy="0 0 0"/>
      <mass value="60.0000"/>
      <inertia ixx="5.7668" ixy="0" ixz="0" iyy="16.9847" iyz="0" izz="17.6821"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.1350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.7000 0.8000 0.0700"/></geometry>
      <material name="Bathtub_2_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.1350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.7000 0.8000 0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.1800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.5400 0.6400 0.0200"/></geometry>
      <material name="Bathtub_2_m1"><color rgba="0.8600 0.9000 0.9200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.1800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.5400 0.6400 0.0200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.3600 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.7000 0.0800 0.5000"/></geometry>
      <material name="Bathtub_2_m2"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.3600 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.7000 0.0800 0.5000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.3600 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.7000 0.0800 0.5000"/></geometry>
      <material name="Bathtub_2_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.3600 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.7000 0.0800 0.5000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.8100 0.0000 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.6400 0.5000"/></geometry>
      <material name="Bathtub_2_m4"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.8100 0.0000 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.6400 0.5000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.8100 0.0000 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.6400 0.5000"/></geometry>
      <material name="Bathtub_2_m5"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.8100 0.0000 0.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.6400 0.5000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.3180 0.3875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.5400 0.0040 0.3950"/></geometry>
      <material name="Bathtub_2_m6"><color rgba="0.8600 0.9000 0.9200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.3180 0.3875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.5400 0.0040 0.3950"/></geometry>
      <material name="Bathtub_2_m7"><color rgba="0.8600 0.9000 0.9200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.7680 0.0000 0.3875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.6400 0.3950"/></geometry>
      <material name="Bathtub_2_m8"><color rgba="0.8600 0.9000 0.9200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.7680 0.0000 0.3875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.6400 0.3950"/></geometry>
      <material name="Bathtub_2_m9"><color rgba="0.8600 0.9000 0.9200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.4020 0.3400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6800 0.0040 0.4600"/></geometry>
      <material name="Bathtub_2_m10"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.6500 0.0000 0.1915" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_2_v11.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_2_m11"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.7000 -0.3000 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_2_v12.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_2_m12"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.7000 -0.3000 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0350" length="0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.7000 -0.3000 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_2_v13.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_2_m13"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.7000 0.3000 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_2_v14.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_2_m14"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.7000 0.3000 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0350" length="0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.7000 0.3000 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_2_v15.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_2_m15"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.7000 -0.3000 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_2_v16.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_2_m16"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.7000 -0.3000 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0350" length="0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.7000 -0.3000 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_2_v17.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_2_m17"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.7000 0.3000 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_2_v18.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_2_m18"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.7000 0.3000 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0350" length="0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.7000 0.3000 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_2_v19.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_2_m19"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.8100 0.0000 0.6550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_2_v20.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_2_m20"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.7350 0.0000 0.6950" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_2_v21.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_2_m21"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.8100 -0.1000 0.6250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_2_v22.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_2_m22"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.8100 0.1000 0.6250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_2_v23.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_2_m23"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.8100 -0.1000 0.6500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0100 0.0600 0.0100"/></geometry>
      <material name="Bathtub_2_m24"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.8100 0.1000 0.6500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0100 0.0600 0.0100"/></geometry>
      <material name="Bathtub_2_m25"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
  </link>
</robot>
