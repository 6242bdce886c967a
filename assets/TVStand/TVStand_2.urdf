<?xml version="1.0"?>
<!-- acrg-bench asset TVStand_2; written by acrg-bench build-assets -->
<robot name="TVStand_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0422 0.2295" rpy="0 0 0"/>
      <mass value="35.0000"/>
      <inertia ixx="1.4729" ixy="0" ixz="0" iyy="5.0823" iyz="0" izz="4.7906"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.5390" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2000 0.4500 0.0220"/></geometry>
      <material name="TVStand_2_m0"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.5390" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2000 0.4500 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2150 0.2840" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2000 0.0200 0.4880"/></geometry>
      <material name="TVStand_2_m1"><color rgba="0.0770 0.0770 0.0840 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2150 0.2840" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2000 0.0200 0.4880"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.5890 -0.0090 0.2840" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.4320 0.4880"/></geometry>
      <material name="TVStand_2_m2"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.5890 -0.0090 0.2840" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.4320 0.4880"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.5890 -0.0090 0.2840" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.4320 0.4880"/></geometry>
      <material name="TVStand_2_m3"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.5890 -0.0090 0.2840" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.4320 0.4880"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0090 0.0510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2000 0.4320 0.0220"/></geometry>
      <material name="TVStand_2_m4"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0090 0.0510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2000 0.4320 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0100 0.0200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1200 0.3500 0.0400"/></geometry>
      <material name="TVStand_2_m5"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 0.0200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1200 0.3500 0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1927 0.0010 0.2950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.4120 0.4660"/></geometry>
      <material name="TVStand_2_m6"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1927 0.0010 0.2950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.4120 0.4660"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1927 0.0010 0.2950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.4120 0.4660"/></geometry>
      <material name="TVStand_2_m7"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1927 0.0010 0.2950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.4120 0.4660"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2090 0.0520" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1560 0.0040 0.0200"/></geometry>
      <material name="TVStand_2_m8"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
  </link>
</robot>
