<?xml version="1.0"?>
<!-- acrg-bench asset Shoes_2; written by acrg-bench build-assets -->
<robot name="Shoes_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0831" rpy="0 0 0"/>
      <mass value="0.9000"/>
      <inertia ixx="0.0080" ixy="0" ixz="0" iyy="0.0063" iyz="0" izz="0.0099"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_2_shoe0_sole_v.obj" scale="1 1 1"/></geometry>
      <material name="Shoes_2_m0"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_2_shoe0_sole.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_2_shoe0_upper.obj" scale="1 1 1"/></geometry>
      <material name="Shoes_2_m1"><color rgba="0.8000 0.6400 0.2800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_2_shoe0_upper.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_2_shoe0_opening.obj" scale="1 1 1"/></geometry>
      <material name="Shoes_2_m2"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0708 0.0824 0.0540" rpy="-0.3778 0.0000 0.0700"/>
      <geometry><box size="0.0450 0.0080 0.0040"/></geometry>
      <material name="Shoes_2_m3"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0690 0.0573 0.0640" rpy="-0.3778 0.0000 0.0700"/>
      <geometry><box size="0.0450 0.0080 0.0040"/></geometry>
      <material name="Shoes_2_m4"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0673 0.0321 0.0740" rpy="-0.3778 0.0000 0.0700"/>
      <geometry><box size="0.0450 0.0080 0.0040"/></geometry>
      <material name="Shoes_2_m5"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0655 0.0070 0.0840" rpy="-0.3778 0.0000 0.0700"/>
      <geometry><box size="0.0450 0.0080 0.0040"/></geometry>
      <material name="Shoes_2_m6"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_2_shoe2_sole_v.obj" scale="1 1 1"/></geometry>
      <material name="Shoes_2_m7"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_2_shoe2_sole.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_2_shoe2_upper.obj" scale="1 1 1"/></geometry>
      <material name="Shoes_2_m8"><color rgba="0.8000 0.6400 0.2800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_2_shoe2_upper.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Shoes_2_shoe2_opening.obj" scale="1 1 1"/></geometry>
      <material name="Shoes_2_m9"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0708 0.0824 0.0540" rpy="-0.3778 0.0000 -0.0700"/>
      <geometry><box size="0.0450 0.0080 0.0040"/></geometry>
      <material name="Shoes_2_m10"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0690 0.0573 0.0640" rpy="-0.3778 0.0000 -0.0700"/>
      <geometry><box size="0.0450 0.0080 0.0040"/></geometry>
      <material name="Shoes_2_m11"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0673 0.0321 0.0740" rpy="-0.3778 0.0000 -0.0700"/>
      <geometry><box size="0.0450 0.0080 0.0040"/></geometry>
      <material name="Shoes_2_m12"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0655 0.0070 0.0840" rpy="-0.3778 0.0000 -0.0700"/>
      <geometry><box size="0.0450 0.0080 0.0040"/></geometry>
      <material name="Shoes_2_m13"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
  </link>
</robot>
