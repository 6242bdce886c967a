<?xml version="1.0"?>
<!-- acrg-bench asset OpenShelf_1; written by acrg-bench build-assets -->
<robot name="OpenShelf_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0013 0.6228" rpy="0 0 0"/>
      <mass value="10.0000"/>
      <inertia ixx="1.2750" ixy="0" ixz="0" iyy="1.5000" iyz="0" izz="0.3750"/>
    </inertial>
    <visual>
      <origin xyz="-0.2910 0.0000 0.6000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0180 0.3000 1.2000"/></geometry>
      <material name="OpenShelf_1_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2910 0.0000 0.6000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0180 0.3000 1.2000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2910 0.0000 0.6000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0180 0.3000 1.2000"/></geometry>
      <material name="OpenShelf_1_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2910 0.0000 0.6000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0180 0.3000 1.2000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1410 1.1380" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5640 0.0180 0.0800"/></geometry>
      <material name="OpenShelf_1_m2"><color rgba="0.8280 0.8280 0.8100 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1410 1.1380" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5640 0.0180 0.0800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.1290 0.0290" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5640 0.0180 0.0580"/></geometry>
      <material name="OpenShelf_1_m3"><color rgba="0.8280 0.8280 0.8100 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.1290 0.0290" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5640 0.0180 0.0580"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0690" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5640 0.3000 0.0220"/></geometry>
      <material name="OpenShelf_1_m4"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0690" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5640 0.3000 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.4423" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5640 0.3000 0.0220"/></geometry>
      <material name="OpenShelf_1_m5"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.4423" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5640 0.3000 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.8157" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5640 0.3000 0.0220"/></geometry>
      <material name="OpenShelf_1_m6"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.8157" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5640 0.3000 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 1.1890" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.3000 0.0220"/></geometry>
      <material name="OpenShelf_1_m7"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 1.1890" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.3000 0.0220"/></geometry>
    </collision>
  </link>
</robot>
