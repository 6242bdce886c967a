<?xml version="1.0"?>
<!-- acrg-bench asset Bookshelf_0; written by acrg-bench build-assets -->
<robot name="Bookshelf_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0285 0.7613" rpy="0 0 0"/>
      <mass value="45.0000"/>
      <inertia ixx="12.4875" ixy="0" ixz="0" iyy="14.5500" iyz="0" izz="2.7375"/>
    </inertial>
    <visual>
      <origin xyz="-0.3900 0.0000 0.9000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bookshelf_0_t0.obj" scale="1 1 1"/></geometry>
      <material name="Bookshelf_0_m0"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3900 0.0000 0.9000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3000 1.8000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3900 0.0000 0.9000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bookshelf_0_t1.obj" scale="1 1 1"/></geometry>
      <material name="Bookshelf_0_m1"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3900 0.0000 0.9000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3000 1.8000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1440 0.8890" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bookshelf_0_t2.obj" scale="1 1 1"/></geometry>
      <material name="Bookshelf_0_m2"><color rgba="0.5400 0.4050 0.2550 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1440 0.8890" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7600 0.0120 1.7780"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0040 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7600 0.2680 0.0700"/></geometry>
      <material name="Bookshelf_0_m3"><color rgba="0.6480 0.4860 0.3060 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0040 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7600 0.2680 0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 1.7890" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bookshelf_0_t4.obj" scale="1 1 1"/></geometry>
      <material name="Bookshelf_0_m4"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 1.7890" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.3000 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0035 0.0810" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bookshelf_0_t5.obj" scale="1 1 1"/></geometry>
      <material name="Bookshelf_0_m5"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0035 0.0810" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7600 0.2830 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0035 0.4182" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bookshelf_0_t6.obj" scale="1 1 1"/></geometry>
      <material name="Bookshelf_0_m6"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0035 0.4182" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7600 0.2830 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0035 0.7554" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bookshelf_0_t7.obj" scale="1 1 1"/></geometry>
      <material name="Bookshelf_0_m7"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0035 0.7554" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7600 0.2830 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0035 1.0926" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bookshelf_0_t8.obj" scale="1 1 1"/></geometry>
      <material name="Bookshelf_0_m8"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0035 1.0926" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7600 0.2830 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0035 1.4298" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Bookshelf_0_t9.obj" scale="1 1 1"/></geometry>
      <material name="Bookshelf_0_m9"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0035 1.4298" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7600 0.2830 0.0220"/></geometry>
    </collision>
  </link>
</robot>
