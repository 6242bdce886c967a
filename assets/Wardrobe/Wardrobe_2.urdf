<?xml version="1.0"?>
<!-- acrg-bench asset Wardrobe_2; written by acrg-bench build-assets -->
<robot name="Wardrobe_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0102 0.9551" rpy="0 0 0"/>
      <mass value="90.0000"/>
      <inertia ixx="29.5117" ixy="0" ixz="0" iyy="40.3417" iyz="0" izz="15.7035"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0100 0.9700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Wardrobe_2_t0.obj" scale="1 1 1"/></geometry>
      <material name="Wardrobe_2_m0"><color rgba="0.5760 0.4320 0.2720 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 0.9700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.3000 0.5300 1.7800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0250 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2600 0.5000 0.0800"/></geometry>
      <material name="Wardrobe_2_m1"><color rgba="0.4320 0.3240 0.2040 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0250 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2600 0.5000 0.0800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0075 1.8800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Wardrobe_2_t2.obj" scale="1 1 1"/></geometry>
      <material name="Wardrobe_2_m2"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0075 1.8800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.3300 0.5650 0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3250 0.2640 1.1658" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Wardrobe_2_t3.obj" scale="1 1 1"/></geometry>
      <material name="Wardrobe_2_m3"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.2895 1.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="Wardrobe_2_m4"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.2785 0.9650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Wardrobe_2_m5"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.2785 1.1350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Wardrobe_2_m6"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3250 0.2640 1.1658" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Wardrobe_2_t7.obj" scale="1 1 1"/></geometry>
      <material name="Wardrobe_2_m7"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.2895 1.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="Wardrobe_2_m8"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.2785 0.9650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Wardrobe_2_m9"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.2785 1.1350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Wardrobe_2_m10"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3250 0.2640 0.2758" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Wardrobe_2_t11.obj" scale="1 1 1"/></geometry>
      <material name="Wardrobe_2_m11"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3250 0.2895 0.4016" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2925 0.0110 0.0110"/></geometry>
      <material name="Wardrobe_2_m12"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4563 0.2785 0.4016" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Wardrobe_2_m13"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1937 0.2785 0.4016" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Wardrobe_2_m14"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3250 0.2640 0.2758" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Wardrobe_2_t15.obj" scale="1 1 1"/></geometry>
      <material name="Wardrobe_2_m15"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3250 0.2895 0.4016" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2925 0.0110 0.0110"/></geometry>
      <material name="Wardrobe_2_m16"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1937 0.2785 0.4016" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Wardrobe_2_m17"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4563 0.2785 0.4016" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Wardrobe_2_m18"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
  </link>
</robot>
