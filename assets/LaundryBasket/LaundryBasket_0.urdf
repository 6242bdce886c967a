<?xml version="1.0"?>
<!-- acrg-bench asset LaundryBasket_0; written by acrg-bench build-assets -->
<robot name="LaundryBasket_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.1400" rpy="0 0 0"/>
      <mass value="2.5000"/>
      <inertia ixx="0.0594" ixy="0" ixz="0" iyy="0.0934" iyz="0" izz="0.1047"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_0_body.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_0_m0"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_0_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_0_rim.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_0_m1"><color rgba="0.2080 0.2880 0.4400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1800 -0.1839 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m2"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1800 0.1839 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m3"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1800 -0.1899 0.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m4"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1800 0.1899 0.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m5"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0900 -0.1839 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m6"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0900 0.1839 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m7"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0900 -0.1899 0.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m8"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0900 0.1899 0.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m9"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1839 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m10"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1839 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m11"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1899 0.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m12"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1899 0.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m13"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0900 -0.1839 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m14"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0900 0.1839 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m15"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0900 -0.1899 0.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m16"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0900 0.1899 0.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m17"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1800 -0.1839 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m18"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1800 0.1839 0.0800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m19"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1800 -0.1899 0.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m20"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1800 0.1899 0.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0040 0.0350"/></geometry>
      <material name="LaundryBasket_0_m21"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2820 0.0000 0.2300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.1200 0.0300"/></geometry>
      <material name="LaundryBasket_0_m22"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2820 0.0000 0.2300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.1200 0.0300"/></geometry>
      <material name="LaundryBasket_0_m23"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_0_cloth0_v.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_0_m24"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_0_cloth1_v.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_0_m25"><color rgba="0.7800 0.5300 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_0_cloth2_v.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_0_m26"><color rgba="0.1500 0.1900 0.3100 1.0000"/></material>
    </visual>
  </link>
</robot>
