<?xml version="1.0"?>
<!-- acrg-bench asset Bookshelf_2; written by acrg-bench build-assets -->
<robot name="Bookshelf_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0332 0.8344" rpy="0 0 0"/>
      <mass value="45.0000"/>
      <inertia ixx="15.4594" ixy="0" ixz="0" iyy="18.7500" iyz="0" izz="4.2094"/>
    </inertial>
    <visual>
      <origin xyz="-0.4900 0.0000 1.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3500 2.0000"/></geometry>
      <material name="Bookshelf_2_m0"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4900 0.0000 1.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3500 2.0000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4900 0.0000 1.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3500 2.0000"/></geometry>
      <material name="Bookshelf_2_m1"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4900 0.0000 1.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3500 2.0000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1690 0.9890" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9600 0.0120 1.9780"/></geometry>
      <material name="Bookshelf_2_m2"><color rgba="0.0825 0.0825 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1690 0.9890" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9600 0.0120 1.9780"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0040 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9600 0.3180 0.0700"/></geometry>
      <material name="Bookshelf_2_m3"><color rgba="0.0990 0.0990 0.1080 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0040 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9600 0.3180 0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 1.9890" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.3500 0.0220"/></geometry>
      <material name="Bookshelf_2_m4"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 1.9890" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.3500 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0035 0.0810" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9600 0.3330 0.0220"/></geometry>
      <material name="Bookshelf_2_m5"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0035 0.0810" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9600 0.3330 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0035 0.4582" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9600 0.3330 0.0220"/></geometry>
      <material name="Bookshelf_2_m6"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0035 0.4582" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9600 0.3330 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0035 0.8354" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9600 0.3330 0.0220"/></geometry>
      <material name="Bookshelf_2_m7"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0035 0.8354" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9600 0.3330 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0035 1.2126" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9600 0.3330 0.0220"/></geometry>
      <material name="Bookshelf_2_m8"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0035 1.2126" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9600 0.3330 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0035 1.5898" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9600 0.3330 0.0220"/></geometry>
      <material name="Bookshelf_2_m9"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0035 1.5898" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9600 0.3330 0.0220"/></geometry>
    </collision>
  </link>
</robot>
