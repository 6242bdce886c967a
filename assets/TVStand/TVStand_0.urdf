<?xml version="1.0"?>
<!-- acrg-bench asset TVStand_0; written by acrg-bench build-assets -->
<robot name="TVStand_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0389 0.2099" rpy="0 0 0"/>
      <mass value="35.0000"/>
      <inertia ixx="1.2990" ixy="0" ixz="0" iyy="6.4458" iyz="0" izz="6.2865"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.4890" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/TVStand_0_t0.obj" scale="1 1 1"/></geometry>
      <material name="TVStand_0_m0"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.4890" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4000 0.4200 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2000 0.2590" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/TVStand_0_t1.obj" scale="1 1 1"/></geometry>
      <material name="TVStand_0_m1"><color rgba="0.2800 0.1820 0.1120 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2000 0.2590" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4000 0.0200 0.4380"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.6890 -0.0090 0.2590" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/TVStand_0_t2.obj" scale="1 1 1"/></geometry>
      <material name="TVStand_0_m2"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.6890 -0.0090 0.2590" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.4020 0.4380"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.6890 -0.0090 0.2590" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/TVStand_0_t3.obj" scale="1 1 1"/></geometry>
      <material name="TVStand_0_m3"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.6890 -0.0090 0.2590" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.4020 0.4380"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0090 0.0510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4000 0.4020 0.0220"/></geometry>
      <material name="TVStand_0_m4"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0090 0.0510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4000 0.4020 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0100 0.0200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.3200 0.3200 0.0400"/></geometry>
      <material name="TVStand_0_m5"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 0.0200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.3200 0.3200 0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4520 0.2010 0.2700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/TVStand_0_t6.obj" scale="1 1 1"/></geometry>
      <material name="TVStand_0_m6"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2710 0.2265 0.3780" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="TVStand_0_m7"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2710 0.2155 0.2930" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="TVStand_0_m8"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2710 0.2155 0.4630" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="TVStand_0_m9"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4520 0.2010 0.2700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/TVStand_0_t10.obj" scale="1 1 1"/></geometry>
      <material name="TVStand_0_m10"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.6330 0.2265 0.3780" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="TVStand_0_m11"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.6330 0.2155 0.2930" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="TVStand_0_m12"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.6330 0.2155 0.4630" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="TVStand_0_m13"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2260 0.0010 0.2700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3820 0.4160"/></geometry>
      <material name="TVStand_0_m14"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2260 0.0010 0.2700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3820 0.4160"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2260 0.0010 0.2700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3820 0.4160"/></geometry>
      <material name="TVStand_0_m15"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2260 0.0010 0.2700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3820 0.4160"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0010 0.2700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4320 0.3820 0.0200"/></geometry>
      <material name="TVStand_0_m16"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0010 0.2700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4320 0.3820 0.0200"/></geometry>
    </collision>
  </link>
</robot>
