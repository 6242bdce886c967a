<?xml version="1.0"?>
<!-- acrg-bench asset Bookshelf_1; written by acrg-bench build-assets -->
<robot name="Bookshelf_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0300 0.6542" rpy="0 0 0"/>
      <mass value="45.0000"/>
      <inertia ixx="9.9840" ixy="0" ixz="0" iyy="12.6375" iyz="0" izz="3.4215"/>
    </inertial>
    <visual>
      <origin xyz="-0.4400 0.0000 0.8000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3200 1.6000"/></geometry>
      <material name="Bookshelf_1_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4400 0.0000 0.8000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3200 1.6000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4400 0.0000 0.8000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3200 1.6000"/></geometry>
      <material name="Bookshelf_1_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4400 0.0000 0.8000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3200 1.6000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1540 0.7890" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8600 0.0120 1.5780"/></geometry>
      <material name="Bookshelf_1_m2"><color rgba="0.6900 0.6900 0.6750 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1540 0.7890" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8600 0.0120 1.5780"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0040 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8600 0.2880 0.0700"/></geometry>
      <material name="Bookshelf_1_m3"><color rgba="0.8280 0.8280 0.8100 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0040 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8600 0.2880 0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 1.5890" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9000 0.3200 0.0220"/></geometry>
      <material name="Bookshelf_1_m4"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 1.5890" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9000 0.3200 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0035 0.0810" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8600 0.3030 0.0220"/></geometry>
      <material name="Bookshelf_1_m5"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0035 0.0810" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8600 0.3030 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0035 0.4525" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8600 0.3030 0.0220"/></geometry>
      <material name="Bookshelf_1_m6"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0035 0.4525" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8600 0.3030 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0035 0.8240" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8600 0.3030 0.0220"/></geometry>
      <material name="Bookshelf_1_m7"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0035 0.8240" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8600 0.3030 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0035 1.1955" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8600 0.3030 0.0220"/></geometry>
      <material name="Bookshelf_1_m8"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0035 1.1955" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8600 0.3030 0.0220"/></geometry>
    </collision>
  </link>
</robot>
