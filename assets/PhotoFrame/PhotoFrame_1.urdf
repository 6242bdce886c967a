<?xml version="1.0"?>
<!-- acrg-bench asset PhotoFrame_1; written by acrg-bench build-assets -->
<robot name="PhotoFrame_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0325 0.0979" rpy="0 0 0"/>
      <mass value="0.4000"/>
      <inertia ixx="0.0019" ixy="0" ixz="0" iyy="0.0034" iyz="0" izz="0.0027"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0343 0.0990" rpy="0.2600 0.0000 0.0000"/>
      <geometry><box size="0.2500 0.0180 0.2000"/></geometry>
      <material name="PhotoFrame_1_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0343 0.0990" rpy="0.2600 0.0000 0.0000"/>
      <geometry><box size="0.2500 0.0180 0.2000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0434 0.1014" rpy="0.2600 0.0000 0.0000"/>
      <geometry><box size="0.2220 0.0010 0.1720"/></geometry>
      <material name="PhotoFrame_1_m1"><color rgba="0.9000 0.8800 0.8200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0439 0.1015" rpy="0.2600 0.0000 0.0000"/>
      <geometry><box size="0.2020 0.0010 0.1520"/></geometry>
      <material name="PhotoFrame_1_m2"><color rgba="0.9300 0.8100 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0558 0.0575" rpy="0.2600 0.0000 0.0000"/>
      <geometry><box size="0.2020 0.0012 0.0608"/></geometry>
      <material name="PhotoFrame_1_m3"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0242 0.0463 0.0943" rpy="0.2600 0.0000 0.0000"/>
      <geometry><box size="0.0444 0.0014 0.0578"/></geometry>
      <material name="PhotoFrame_1_m4"><color rgba="0.1500 0.1900 0.3100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0242 0.0365 0.1310" rpy="0.2600 0.0000 0.0000"/>
      <geometry><box size="0.0323 0.0014 0.0323"/></geometry>
      <material name="PhotoFrame_1_m5"><color rgba="0.1200 0.1520 0.2480 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0244 0.0648" rpy="0.0000 1.0094 -1.5708"/>
      <geometry><box size="0.1437 0.0300 0.0060"/></geometry>
      <material name="PhotoFrame_1_m6"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0244 0.0648" rpy="0.0000 1.0094 -1.5708"/>
      <geometry><box size="0.1437 0.0300 0.0060"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0627 0.0020" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0120 0.0040"/></geometry>
      <material name="PhotoFrame_1_m7"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0627 0.0020" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0120 0.0040"/></geometry>
    </collision>
  </link>
</robot>
