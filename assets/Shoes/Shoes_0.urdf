<?xml version="1.0"?>
<!-- acrg-bench asset Shoes_0; written by acrg-bench build-assets -->
<robot name="Shoes_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0436" rpy="0 0 0"/>
      <mass value="0.9000"/>
      <inertia ixx="0.0065" ixy="0" ixz="0" iyy="0.0048" iyz="0" izz="0.0100"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_0_shoe0_sole_v.obj" scale="1 1 1"/></geometry>
      <material name="Shoes_0_m0"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_0_shoe0_sole.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_0_shoe0_upper.obj" scale="1 1 1"/></geometry>
      <material name="Shoes_0_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_0_shoe0_upper.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_0_shoe0_opening.obj" scale="1 1 1"/></geometry>
      <material name="Shoes_0_m2"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0708 0.0824 0.0534" rpy="-0.3342 0.0000 0.0700"/>
      <geometry><box size="0.0450 0.0080 0.0040"/></geometry>
      <material name="Shoes_0_m3"><color rgba="0.1500 0.1900 0.3100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0690 0.0573 0.0621" rpy="-0.3342 0.0000 0.0700"/>
      <geometry><box size="0.0450 0.0080 0.0040"/></geometry>
      <material name="Shoes_0_m4"><color rgba="0.1500 0.1900 0.3100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0673 0.0321 0.0709" rpy="-0.3342 0.0000 0.0700"/>
      <geometry><box size="0.0450 0.0080 0.0040"/></geometry>
      <material name="Shoes_0_m5"><color rgba="0.1500 0.1900 0.3100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0655 0.0070 0.0796" rpy="-0.3342 0.0000 0.0700"/>
      <geometry><box size="0.0450 0.0080 0.0040"/></geometry>
      <material name="Shoes_0_m6"><color rgba="0.1500 0.1900 0.3100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_0_shoe2_sole_v.obj" scale="1 1 1"/></geometry>
      <material name="Shoes_0_m7"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_0_shoe2_sole.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_0_shoe2_upper.obj" scale="1 1 1"/></geometry>
      <material name="Shoes_0_m8"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_0_shoe2_upper.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_0_shoe2_opening.obj" scale="1 1 1"/></geometry>
      <material name="Shoes_0_m9"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0708 0.0824 0.0534" rpy="-0.3342 0.0000 -0.0700"/>
      <geometry><box size="0.0450 0.0080 0.0040"/></geometry>
      <material name="Shoes_0_m10"><color rgba="0.1500 0.1900 0.3100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0690 0.0573 0.0621" rpy="-0.3342 0.0000 -0.0700"/>
      <geometry><box size="0.0450 0.0080 0.0040"/></geometry>
      <material name="Shoes_0_m11"><color rgba="0.1500 0.1900 0.3100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0673 0.0321 0.0709" rpy="-0.3342 0.0000 -0.0700"/>
      <geometry><box size="0.0450 0.0080 0.0040"/></geometry>
      <material name="Shoes_0_m12"><color rgba="0.1500 0.1900 0.3100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0655 0.0070 0.0796" rpy="-0.3342 0.0000 -0.0700"/>
      <geometry><box size="0.0450 0.0080 0.0040"/></geometry>
      <material name="Shoes_0_m13"><color rgba="0.1500 0.1900 0.3100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1140 0.0050 0.0450" rpy="0.0000 -0.1796 1.5163"/>
      <geometry><box size="0.1120 0.0020 0.0120"/></geometry>
      <material name="Shoes_0_m14"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1140 0.0050 0.0450" rpy="0.0000 -0.1796 1.6253"/>
      <geometry><box size="0.1120 0.0020 0.0120"/></geometry>
      <material name="Shoes_0_m15"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
  </link>
</robot>
