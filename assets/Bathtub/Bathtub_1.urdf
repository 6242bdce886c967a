<?xml version="1.0"?>
<!-- acrg-bench asset Bathtub_1; written by acrg-bench build-assets -->
<robot name="Bathtub_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.1773" rpy="0 0 0"/>
      <mass value="60.0000"/>
      <inertia ixx="4.3508" ixy="0" ixz="0" iyy="13.1227" iyz="0" izz="13.7281"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.5000 0.7000 0.0700"/></geometry>
      <material name="Bathtub_1_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.5000 0.7000 0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.3400 0.5400 0.0200"/></geometry>
      <material name="Bathtub_1_m1"><color rgba="0.8600 0.9000 0.9200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.3400 0.5400 0.0200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.3100 0.2500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.5000 0.0800 0.5000"/></geometry>
      <material name="Bathtub_1_m2"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.3100 0.2500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.5000 0.0800 0.5000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.3100 0.2500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.5000 0.0800 0.5000"/></geometry>
      <material name="Bathtub_1_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.3100 0.2500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.5000 0.0800 0.5000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.7100 0.0000 0.2500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.5400 0.5000"/></geometry>
      <material name="Bathtub_1_m4"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.7100 0.0000 0.2500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.5400 0.5000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.7100 0.0000 0.2500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.5400 0.5000"/></geometry>
      <material name="Bathtub_1_m5"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.7100 0.0000 0.2500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.5400 0.5000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2680 0.2875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.3400 0.0040 0.3950"/></geometry>
      <material name="Bathtub_1_m6"><color rgba="0.8600 0.9000 0.9200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2680 0.2875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.3400 0.0040 0.3950"/></geometry>
      <material name="Bathtub_1_m7"><color rgba="0.8600 0.9000 0.9200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.6680 0.0000 0.2875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.5400 0.3950"/></geometry>
      <material name="Bathtub_1_m8"><color rgba="0.8600 0.9000 0.9200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.6680 0.0000 0.2875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.5400 0.3950"/></geometry>
      <material name="Bathtub_1_m9"><color rgba="0.8600 0.9000 0.9200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.3520 0.2400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4800 0.0040 0.4600"/></geometry>
      <material name="Bathtub_1_m10"><color rgba="0.2900 0.3800 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.5500 0.0000 0.0915" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_1_v11.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_1_m11"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.7100 0.0000 0.5550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_1_v12.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_1_m12"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.6350 0.0000 0.5950" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_1_v13.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_1_m13"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.7100 -0.1000 0.5250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_1_v14.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_1_m14"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.7100 0.1000 0.5250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_1_v15.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_1_m15"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.7100 -0.1000 0.5500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0100 0.0600 0.0100"/></geometry>
      <material name="Bathtub_1_m16"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.7100 0.1000 0.5500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0100 0.0600 0.0100"/></geometry>
      <material name="Bathtub_1_m17"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
  </link>
</robot>
