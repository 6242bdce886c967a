<?xml version="1.0"?>
<!-- acrg-bench asset LaundryBasket_2; written by acrg-bench build-assets -->
<robot name="LaundryBasket_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.3372" rpy="0 0 0"/>
      <mass value="1.8000"/>
      <inertia ixx="0.0802" ixy="0" ixz="0" iyy="0.0875" iyz="0" izz="0.0497"/>
    </inertial>
    <visual>
      <origin xyz="-0.2100 -0.1800 0.3100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_2_v0.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_2_m0"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2100 -0.1800 0.3100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0080" length="0.6200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2100 0.1800 0.3100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_2_v1.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_2_m1"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2100 0.1800 0.3100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0080" length="0.6200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2100 0.0000 0.6200" rpy="0.0000 1.5708 1.5708"/>
      <geometry><mesh filename="meshes/LaundryBasket_2_v2.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_2_m2"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2100 -0.1800 0.3100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_2_v3.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_2_m3"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2100 -0.1800 0.3100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0080" length="0.6200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2100 0.1800 0.3100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_2_m4"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2100 0.1800 0.3100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0080" length="0.6200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2100 0.0000 0.6200" rpy="0.0000 1.5708 1.5708"/>
      <geometry><mesh filename="meshes/LaundryBasket_2_v5.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_2_m5"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1800 0.6200" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_2_v6.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_2_m6"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1800 0.6200" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_2_v7.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_2_m7"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_2_bag.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_2_m8"><color rgba="0.8500 0.8100 0.7200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_2_bag.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/LaundryBasket_2_cuff.obj" scale="1 1 1"/></geometry>
      <material name="LaundryBasket_2_m9"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1760 0.4200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1000 0.0030 0.0500"/></geometry>
      <material name="LaundryBasket_2_m10"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
  </link>
</robot>
