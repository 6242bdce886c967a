<?xml version="1.0"?>
<!-- acrg-bench asset Wardrobe_1; written by acrg-bench build-assets -->
<robot name="Wardrobe_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0102 1.0549" rpy="0 0 0"/>
      <mass value="90.0000"/>
      <inertia ixx="35.9580" ixy="0" ixz="0" iyy="44.4218" iyz="0" izz="14.2298"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0100 1.0700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Wardrobe_1_t0.obj" scale="1 1 1"/></geometry>
      <material name="Wardrobe_1_m0"><color rgba="0.3200 0.2080 0.1280 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 1.0700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2000 0.5800 1.9800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0250 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1600 0.5500 0.0800"/></geometry>
      <material name="Wardrobe_1_m1"><color rgba="0.2400 0.1560 0.0960 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0250 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1600 0.5500 0.0800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0075 2.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Wardrobe_1_t2.obj" scale="1 1 1"/></geometry>
      <material name="Wardrobe_1_m2"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0075 2.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2300 0.6150 0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3000 0.2890 1.0700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Wardrobe_1_t3.obj" scale="1 1 1"/></geometry>
      <material name="Wardrobe_1_m3"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.3145 1.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="Wardrobe_1_m4"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.3035 0.9650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Wardrobe_1_m5"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.3035 1.1350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Wardrobe_1_m6"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3000 0.2890 1.0700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Wardrobe_1_t7.obj" scale="1 1 1"/></geometry>
      <material name="Wardrobe_1_m7"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.3145 1.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="Wardrobe_1_m8"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.3035 0.9650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Wardrobe_1_m9"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.3035 1.1350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Wardrobe_1_m10"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3000 0.2995 1.0750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4800 0.0030 1.6500"/></geometry>
      <material name="Wardrobe_1_m11"><color rgba="0.8000 0.8600 0.9000 1.0000"/></material>
    </visual>
  </link>
</robot>
