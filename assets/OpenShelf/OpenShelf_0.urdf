<?xml version="1.0"?>
<!-- acrg-bench asset OpenShelf_0; written by acrg-bench build-assets -->
<robot name="OpenShelf_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.8051" rpy="0 0 0"/>
      <mass value="14.0000"/>
      <inertia ixx="2.7679" ixy="0" ixz="0" iyy="3.3822" iyz="0" izz="0.9001"/>
    </inertial>
    <visual>
      <origin xyz="-0.3875 -0.1625 0.7500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.0250 1.5000"/></geometry>
      <material name="OpenShelf_0_m0"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3875 -0.1625 0.7500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.0250 1.5000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3875 0.1625 0.7500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.0250 1.5000"/></geometry>
      <material name="OpenShelf_0_m1"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3875 0.1625 0.7500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.0250 1.5000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3875 -0.1625 0.7500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.0250 1.5000"/></geometry>
      <material name="OpenShelf_0_m2"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3875 -0.1625 0.7500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.0250 1.5000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3875 0.1625 0.7500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.0250 1.5000"/></geometry>
      <material name="OpenShelf_0_m3"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3875 0.1625 0.7500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.0250 1.5000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1690 0.3625" rpy="0.0000 -0.4883 0.0000"/>
      <geometry><box size="0.9059 0.0040 0.0120"/></geometry>
      <material name="OpenShelf_0_m4"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1690 0.3625" rpy="0.0000 0.4883 0.0000"/>
      <geometry><box size="0.9059 0.0040 0.0120"/></geometry>
      <material name="OpenShelf_0_m5"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1690 0.8125" rpy="0.0000 -0.4883 0.0000"/>
      <geometry><box size="0.9059 0.0040 0.0120"/></geometry>
      <material name="OpenShelf_0_m6"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1690 0.8125" rpy="0.0000 0.4883 0.0000"/>
      <geometry><box size="0.9059 0.0040 0.0120"/></geometry>
      <material name="OpenShelf_0_m7"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1690 1.2625" rpy="0.0000 -0.4883 0.0000"/>
      <geometry><box size="0.9059 0.0040 0.0120"/></geometry>
      <material name="OpenShelf_0_m8"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1690 1.2625" rpy="0.0000 0.4883 0.0000"/>
      <geometry><box size="0.9059 0.0040 0.0120"/></geometry>
      <material name="OpenShelf_0_m9"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.1375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.3500 0.0250"/></geometry>
      <material name="OpenShelf_0_m10"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.1375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.3500 0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.5875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.3500 0.0250"/></geometry>
      <material name="OpenShelf_0_m11"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.5875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.3500 0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 1.0375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.3500 0.0250"/></geometry>
      <material name="OpenShelf_0_m12"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 1.0375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.3500 0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 1.4875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.3500 0.0250"/></geometry>
      <material name="OpenShelf_0_m13"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 1.4875" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.3500 0.0250"/></geometry>
    </collision>
  </link>
</robot>
