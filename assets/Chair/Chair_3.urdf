<?xml version="1.0"?>
<!-- acrg-bench asset Chair_3; written by acrg-bench build-assets -->
<robot name="Chair_3">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0712 0.5331" rpy="0 0 0"/>
      <mass value="5.0000"/>
      <inertia ixx="0.4306" ixy="0" ixz="0" iyy="0.4087" iyz="0" izz="0.2064"/>
    </inertial>
    <visual>
      <origin xyz="-0.1850 -0.1387 0.2101" rpy="0.0000 0.2342 0.7854"/>
      <geometry><mesh filename="meshes/Chair_3_v0.obj" scale="1 1 1"/></geometry>
      <material name="Chair_3_m0"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1850 -0.1387 0.2101" rpy="0.0000 0.2342 0.7854"/>
      <geometry><cylinder radius="0.0110" length="0.4266"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1850 0.2113 0.2101" rpy="0.0000 0.2342 -0.7854"/>
      <geometry><mesh filename="meshes/Chair_3_v1.obj" scale="1 1 1"/></geometry>
      <material name="Chair_3_m1"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1850 0.2113 0.2101" rpy="0.0000 0.2342 -0.7854"/>
      <geometry><cylinder radius="0.0110" length="0.4266"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1500 0.0363 0.4176" rpy="0.0000 1.5708 1.5708"/>
      <geometry><mesh filename="meshes/Chair_3_v2.obj" scale="1 1 1"/></geometry>
      <material name="Chair_3_m2"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1450 -0.1787 0.5426" rpy="0.0000 0.2278 -1.7682"/>
      <geometry><mesh filename="meshes/Chair_3_v3.obj" scale="1 1 1"/></geometry>
      <material name="Chair_3_m3"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1850 -0.1387 0.2101" rpy="0.0000 0.2342 2.3562"/>
      <geometry><mesh filename="meshes/Chair_3_v4.obj" scale="1 1 1"/></geometry>
      <material name="Chair_3_m4"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1850 -0.1387 0.2101" rpy="0.0000 0.2342 2.3562"/>
      <geometry><cylinder radius="0.0110" length="0.4266"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1850 0.2113 0.2101" rpy="0.0000 0.2342 -2.3562"/>
      <geometry><mesh filename="meshes/Chair_3_v5.obj" scale="1 1 1"/></geometry>
      <material name="Chair_3_m5"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1850 0.2113 0.2101" rpy="0.0000 0.2342 -2.3562"/>
      <geometry><cylinder radius="0.0110" length="0.4266"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1500 0.0363 0.4176" rpy="0.0000 1.5708 1.5708"/>
      <geometry><mesh filename="meshes/Chair_3_v6.obj" scale="1 1 1"/></geometry>
      <material name="Chair_3_m6"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1450 -0.1787 0.5426" rpy="0.0000 0.2278 -1.3734"/>
      <geometry><mesh filename="meshes/Chair_3_v7.obj" scale="1 1 1"/></geometry>
      <material name="Chair_3_m7"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0363 0.4401" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4500 0.4300 0.0250"/></geometry>
      <material name="Chair_3_m8"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0363 0.4401" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4500 0.4300 0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2363 0.4426" rpy="-0.4000 0.0000 0.0000"/>
      <geometry><box size="0.4500 0.0300 0.0300"/></geometry>
      <material name="Chair_3_m9"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2137 0.6926" rpy="0.2000 0.0000 0.0000"/>
      <geometry><box size="0.4600 0.0250 0.3600"/></geometry>
      <material name="Chair_3_m10"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2137 0.6926" rpy="0.2000 0.0000 0.0000"/>
      <geometry><box size="0.4600 0.0250 0.3600"/></geometry>
    </collision>
  </link>
</robot>
