<?xml version="1.0"?>
<!-- acrg-bench asset Cushion_2; written by acrg-bench build-assets -->
<robot name="Cushion_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0640" rpy="0 0 0"/>
      <mass value="0.4500"/>
      <inertia ixx="0.0067" ixy="0" ixz="0" iyy="0.0067" iyz="0" izz="0.0120"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cushion_2_cushion.obj" scale="1 1 1"/></geometry>
      <material name="Cushion_2_m0"><color rgba="0.2200 0.4700 0.4900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cushion_2_cushion.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0900 0.0000 0.1210" rpy="0.0000 -0.0500 0.0000"/>
      <geometry><box size="0.1200 0.0030 0.0020"/></geometry>
      <material name="Cushion_2_m1"><color rgba="0.1650 0.3525 0.3675 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0779 0.0450 0.1210" rpy="0.0000 -0.0500 0.5236"/>
      <geometry><box size="0.1200 0.0030 0.0020"/></geometry>
      <material name="Cushion_2_m2"><color rgba="0.1650 0.3525 0.3675 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.0779 0.1210" rpy="0.0000 -0.0500 1.0472"/>
      <geometry><box size="0.1200 0.0030 0.0020"/></geometry>
      <material name="Cushion_2_m3"><color rgba="0.1650 0.3525 0.3675 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0900 0.1210" rpy="0.0000 -0.0500 1.5708"/>
      <geometry><box size="0.1200 0.0030 0.0020"/></geometry>
      <material name="Cushion_2_m4"><color rgba="0.1650 0.3525 0.3675 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.0779 0.1210" rpy="0.0000 -0.0500 2.0944"/>
      <geometry><box size="0.1200 0.0030 0.0020"/></geometry>
      <material name="Cushion_2_m5"><color rgba="0.1650 0.3525 0.3675 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0779 0.0450 0.1210" rpy="0.0000 -0.0500 2.6180"/>
      <geometry><box size="0.1200 0.0030 0.0020"/></geometry>
      <material name="Cushion_2_m6"><color rgba="0.1650 0.3525 0.3675 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0900 0.0000 0.1210" rpy="0.0000 -0.0500 3.1416"/>
      <geometry><box size="0.1200 0.0030 0.0020"/></geometry>
      <material name="Cushion_2_m7"><color rgba="0.1650 0.3525 0.3675 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0779 -0.0450 0.1210" rpy="0.0000 -0.0500 3.6652"/>
      <geometry><box size="0.1200 0.0030 0.0020"/></geometry>
      <material name="Cushion_2_m8"><color rgba="0.1650 0.3525 0.3675 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 -0.0779 0.1210" rpy="0.0000 -0.0500 4.1888"/>
      <geometry><box size="0.1200 0.0030 0.0020"/></geometry>
      <material name="Cushion_2_m9"><color rgba="0.1650 0.3525 0.3675 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0900 0.1210" rpy="0.0000 -0.0500 4.7124"/>
      <geometry><box size="0.1200 0.0030 0.0020"/></geometry>
      <material name="Cushion_2_m10"><color rgba="0.1650 0.3525 0.3675 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 -0.0779 0.1210" rpy="0.0000 -0.0500 5.2360"/>
      <geometry><box size="0.1200 0.0030 0.0020"/></geometry>
      <material name="Cushion_2_m11"><color rgba="0.1650 0.3525 0.3675 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0779 -0.0450 0.1210" rpy="0.0000 -0.0500 5.7596"/>
      <geometry><box size="0.1200 0.0030 0.0020"/></geometry>
      <material name="Cushion_2_m12"><color rgba="0.1650 0.3525 0.3675 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.1260" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Cushion_2_v13.obj" scale="1 1 1"/></geometry>
      <material name="Cushion_2_m13"><color rgba="0.1760 0.3760 0.3920 1.0000"/></material>
    </visual>
  </link>
</robot>
