<?xml version="1.0"?>
<!-- acrg-bench asset TowelRail_2; written by acrg-bench build-assets -->
<robot name="TowelRail_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0175 0.0336" rpy="0 0 0"/>
      <mass value="1.6000"/>
      <inertia ixx="0.0016" ixy="0" ixz="0" iyy="0.0348" iyz="0" izz="0.0351"/>
    </inertial>
    <visual>
      <origin xyz="-0.2100 -0.0390 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0080 0.0700"/></geometry>
      <material name="TowelRail_2_m0"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2100 -0.0390 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0080 0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2100 0.0010 0.0180" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0160 0.0720 0.0120"/></geometry>
      <material name="TowelRail_2_m1"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2100 0.0010 0.0180" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0160 0.0720 0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2100 0.0320 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0160 0.0100 0.0110"/></geometry>
      <material name="TowelRail_2_m2"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2100 0.0320 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0160 0.0100 0.0110"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2100 -0.0390 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0080 0.0700"/></geometry>
      <material name="TowelRail_2_m3"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2100 -0.0390 0.0350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.0080 0.0700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2100 0.0010 0.0180" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0160 0.0720 0.0120"/></geometry>
      <material name="TowelRail_2_m4"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2100 0.0010 0.0180" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0160 0.0720 0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2100 0.0320 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0160 0.0100 0.0110"/></geometry>
      <material name="TowelRail_2_m5"><color rgba="0.4000 0.4200 0.4400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2100 0.0320 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0160 0.0100 0.0110"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0270 0.0350" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/TowelRail_2_v6.obj" scale="1 1 1"/></geometry>
      <material name="TowelRail_2_m6"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0270 0.0350" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0140" length="0.5000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2500 0.0270 0.0350" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/TowelRail_2_v7.obj" scale="1 1 1"/></geometry>
      <material name="TowelRail_2_m7"><color rgba="0.5760 0.4320 0.2720 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2500 0.0270 0.0350" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/TowelRail_2_v8.obj" scale="1 1 1"/></geometry>
      <material name="TowelRail_2_m8"><color rgba="0.5760 0.4320 0.2720 1.0000"/></material>
    </visual>
  </link>
</robot>
