<?xml version="1.0"?>
<!-- acrg-bench asset DiningTable_1; written by acrg-bench build-assets -->
<robot name="DiningTable_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.7013" rpy="0 0 0"/>
      <mass value="46.0000"/>
      <inertia ixx="5.2613" ixy="0" ixz="0" iyy="11.9696" iyz="0" izz="12.9183"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.7325" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 0.9000 0.0350"/></geometry>
      <material name="DiningTable_1_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.7325" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 0.9000 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.7300 -0.3800 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.7150"/></geometry>
      <material name="DiningTable_1_m1"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.7300 -0.3800 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.7150"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.7300 0.3800 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.7150"/></geometry>
      <material name="DiningTable_1_m2"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.7300 0.3800 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.7150"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.7300 -0.3800 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.7150"/></geometry>
      <material name="DiningTable_1_m3"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.7300 -0.3800 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.7150"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.7300 0.3800 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.7150"/></geometry>
      <material name="DiningTable_1_m4"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.7300 0.3800 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0400 0.7150"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.3750 0.6950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4600 0.0300 0.0400"/></geometry>
      <material name="DiningTable_1_m5"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.3750 0.6950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4600 0.0300 0.0400"/></geometry>
      <material name="DiningTable_1_m6"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.7250 0.0000 0.6950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.7600 0.0400"/></geometry>
      <material name="DiningTable_1_m7"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.7250 0.0000 0.6950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.7600 0.0400"/></geometry>
      <material name="DiningTable_1_m8"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
  </link>
</robot>
