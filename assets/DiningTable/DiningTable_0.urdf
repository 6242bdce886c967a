<?xml version="1.0"?>
<!-- acrg-bench asset DiningTable_0; written by acrg-bench build-assets -->
<robot name="DiningTable_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.6445" rpy="0 0 0"/>
      <mass value="42.0000"/>
      <inertia ixx="4.2088" ixy="0" ixz="0" iyy="7.0088" iyz="0" izz="7.2800"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.7325" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DiningTable_0_t0.obj" scale="1 1 1"/></geometry>
      <material name="DiningTable_0_m0"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.7325" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2000 0.8000 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.5300 -0.3300 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.7150"/></geometry>
      <material name="DiningTable_0_m1"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.5300 -0.3300 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.7150"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.5300 0.3300 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.7150"/></geometry>
      <material name="DiningTable_0_m2"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.5300 0.3300 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.7150"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.5300 -0.3300 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.7150"/></geometry>
      <material name="DiningTable_0_m3"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.5300 -0.3300 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.7150"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.5300 0.3300 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.7150"/></geometry>
      <material name="DiningTable_0_m4"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.5300 0.3300 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0600 0.7150"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.3250 0.6750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0600 0.0500 0.0800"/></geometry>
      <material name="DiningTable_0_m5"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.3250 0.6750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0600 0.0500 0.0800"/></geometry>
      <material name="DiningTable_0_m6"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.5250 0.0000 0.6750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.6600 0.0800"/></geometry>
      <material name="DiningTable_0_m7"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.5250 0.0000 0.6750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.6600 0.0800"/></geometry>
      <material name="DiningTable_0_m8"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
  </link>
</robot>
