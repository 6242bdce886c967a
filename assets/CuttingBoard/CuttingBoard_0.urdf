<?xml version="1.0"?>
<!-- acrg-bench asset CuttingBoard_0; written by acrg-bench build-assets -->
<robot name="CuttingBoard_0">
  <link name="base">
    <inertial>
      <origin xyz="-0.0262 0.0000 0.0110" rpy="0 0 0"/>
      <mass value="1.1000"/>
      <inertia ixx="0.0058" ixy="0" ixz="0" iyy="0.0203" iyz="0" izz="0.0260"/>
    </inertial>
    <visual>
      <origin xyz="-0.0450 0.0000 0.0110" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3800 0.2500 0.0220"/></geometry>
      <material name="CuttingBoard_0_m0"><color rgba="0.7600 0.6000 0.4200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0450 0.0000 0.0110" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3800 0.2500 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1900 -0.0350 0.0110" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0900 0.0300 0.0220"/></geometry>
      <material name="CuttingBoard_0_m1"><color rgba="0.7600 0.6000 0.4200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1900 -0.0350 0.0110" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0900 0.0300 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1900 0.0350 0.0110" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0900 0.0300 0.0220"/></geometry>
      <material name="CuttingBoard_0_m2"><color rgba="0.7600 0.6000 0.4200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1900 0.0350 0.0110" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0900 0.0300 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2225 0.0000 0.0110" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.1000 0.0220"/></geometry>
      <material name="CuttingBoard_0_m3"><color rgba="0.7600 0.6000 0.4200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2225 0.0000 0.0110" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.1000 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0450 -0.1000 0.0225" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3300 0.0060 0.0010"/></geometry>
      <material name="CuttingBoard_0_m4"><color rgba="0.6080 0.4800 0.3360 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.1000 0.0225" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3300 0.0060 0.0010"/></geometry>
      <material name="CuttingBoard_0_m5"><color rgba="0.6080 0.4800 0.3360 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2100 0.0000 0.0225" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0060 0.2000 0.0010"/></geometry>
      <material name="CuttingBoard_0_m6"><color rgba="0.6080 0.4800 0.3360 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1200 0.0000 0.0225" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0060 0.2000 0.0010"/></geometry>
      <material name="CuttingBoard_0_m7"><color rgba="0.6080 0.4800 0.3360 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1950 0.0000 0.0223" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.2500 0.0006"/></geometry>
      <material name="CuttingBoard_0_m8"><color rgba="0.6840 0.5400 0.3780 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1200 0.0000 0.0223" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.2500 0.0006"/></geometry>
      <material name="CuttingBoard_0_m9"><color rgba="0.6840 0.5400 0.3780 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.0000 0.0223" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.2500 0.0006"/></geometry>
      <material name="CuttingBoard_0_m10"><color rgba="0.6840 0.5400 0.3780 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0300 0.0000 0.0223" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.2500 0.0006"/></geometry>
      <material name="CuttingBoard_0_m11"><color rgba="0.6840 0.5400 0.3780 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1050 0.0000 0.0223" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.2500 0.0006"/></geometry>
      <material name="CuttingBoard_0_m12"><color rgba="0.6840 0.5400 0.3780 1.0000"/></material>
    </visual>
  </link>
</robot>
