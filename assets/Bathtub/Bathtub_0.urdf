<?xml version="1.0"?>
<!-- acrg-bench asset Bathtub_0; written by acrg-bench build-assets -->
<robot name="Bathtub_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.1951" rpy="0 0 0"/>
      <mass value="60.0000"/>
      <inertia ixx="5.0338" ixy="0" ixz="0" iyy="14.9912" iyz="0" izz="15.6426"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 0.7500 0.0700"/></geometry>
      <material name="Bathtub_0_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 0.7500 0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4400 0.5900 0.0200"/></geometry>
      <material name="Bathtub_0_m1"><color rgba="0.8600 0.9000 0.9200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4400 0.5900 0.0200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.3350 0.2750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 0.0800 0.5500"/></geometry>
      <material name="Bathtub_0_m2"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.3350 0.2750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 0.0800 0.5500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.3350 0.2750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 0.0800 0.5500"/></geometry>
      <material name="Bathtub_0_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.3350 0.2750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 0.0800 0.5500"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.7600 0.0000 0.2750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.5900 0.5500"/></geometry>
      <material name="Bathtub_0_m4"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.7600 0.0000 0.2750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.5900 0.5500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.7600 0.0000 0.2750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.5900 0.5500"/></geometry>
      <material name="Bathtub_0_m5"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.7600 0.0000 0.2750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0800 0.5900 0.5500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2930 0.3125" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4400 0.0040 0.4450"/></geometry>
      <material name="Bathtub_0_m6"><color rgba="0.8600 0.9000 0.9200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2930 0.3125" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4400 0.0040 0.4450"/></geometry>
      <material name="Bathtub_0_m7"><color rgba="0.8600 0.9000 0.9200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.7180 0.0000 0.3125" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.5900 0.4450"/></geometry>
      <material name="Bathtub_0_m8"><color rgba="0.8600 0.9000 0.9200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.7180 0.0000 0.3125" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.5900 0.4450"/></geometry>
      <material name="Bathtub_0_m9"><color rgba="0.8600 0.9000 0.9200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.3770 0.2650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.5800 0.0040 0.5100"/></geometry>
      <material name="Bathtub_0_m10"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.6000 0.0000 0.0915" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_0_v11.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_0_m11"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.7600 0.0000 0.6050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_0_v12.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_0_m12"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.6850 0.0000 0.6450" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_0_v13.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_0_m13"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.7600 -0.1000 0.5750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_0_v14.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_0_m14"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.7600 0.1000 0.5750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bathtub_0_v15.obj" scale="1 1 1"/></geometry>
      <material name="Bathtub_0_m15"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.7600 -0.1000 0.6000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0100 0.0600 0.0100"/></geometry>
      <material name="Bathtub_0_m16"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.7600 0.1000 0.6000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0100 0.0600 0.0100"/></geometry>
      <material name="Bathtub_0_m17"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
  </link>
</robot>
