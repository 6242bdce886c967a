<?xml version="1.0"?>
<!-- acrg-bench asset OpenShelf_3; written by acrg-bench build-assets -->
<robot name="OpenShelf_3">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0044 0.5433" rpy="0 0 0"/>
      <mass value="12.0000"/>
      <inertia ixx="1.0250" ixy="0" ixz="0" iyy="1.7125" iyz="0" izz="0.9325"/>
    </inertial>
    <visual>
      <origin xyz="-0.4300 -0.1550 0.4750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.9500"/></geometry>
      <material name="OpenShelf_3_m0"><color rgba="0.7470 0.6210 0.4410 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4300 -0.1550 0.4750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.9500"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4300 0.1550 0.4750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.9500"/></geometry>
      <material name="OpenShelf_3_m1"><color rgba="0.7470 0.6210 0.4410 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4300 0.1550 0.4750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.9500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4300 -0.1550 0.4750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.9500"/></geometry>
      <material name="OpenShelf_3_m2"><color rgba="0.7470 0.6210 0.4410 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4300 -0.1550 0.4750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.9500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4300 0.1550 0.4750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.9500"/></geometry>
      <material name="OpenShelf_3_m3"><color rgba="0.7470 0.6210 0.4410 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4300 0.1550 0.4750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.9500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1675 0.8960" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8200 0.0150 0.0600"/></geometry>
      <material name="OpenShelf_3_m4"><color rgba="0.7470 0.6210 0.4410 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1675 0.8960" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8200 0.0150 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.1380" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8200 0.3500 0.0240"/></geometry>
      <material name="OpenShelf_3_m5"><color rgba="0.8300 0.6900 0.4900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.1380" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8200 0.3500 0.0240"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.5380" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8200 0.3500 0.0240"/></geometry>
      <material name="OpenShelf_3_m6"><color rgba="0.8300 0.6900 0.4900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.5380" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8200 0.3500 0.0240"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.9380" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9000 0.3500 0.0240"/></geometry>
      <material name="OpenShelf_3_m7"><color rgba="0.8300 0.6900 0.4900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.9380" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.9000 0.3500 0.0240"/></geometry>
    </collision>
  </link>
</robot>
