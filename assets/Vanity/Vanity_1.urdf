<?xml version="1.0"?>
<!-- acrg-bench asset Vanity_1; written by acrg-bench build-assets -->
<robot name="Vanity_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0203 0.4350" rpy="0 0 0"/>
      <mass value="35.0000"/>
      <inertia ixx="2.7793" ixy="0" ixz="0" iyy="3.9740" iyz="0" izz="2.5387"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0200 0.4500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7800 0.4400 0.7400"/></geometry>
      <material name="Vanity_1_m0"><color rgba="0.4400 0.4480 0.4560 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0200 0.4500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7800 0.4400 0.7400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.8350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.4800 0.0300"/></geometry>
      <material name="Vanity_1_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.8350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.4800 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0350 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7200 0.3700 0.0800"/></geometry>
      <material name="Vanity_1_m2"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0350 0.0400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7200 0.3700 0.0800"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1950 0.2090 0.7275" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3820 0.0180 0.1770"/></geometry>
      <material name="Vanity_1_m3"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1950 0.2345 0.7275" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1755 0.0110 0.0110"/></geometry>
      <material name="Vanity_1_m4"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2677 0.2235 0.7275" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Vanity_1_m5"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1222 0.2235 0.7275" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Vanity_1_m6"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1950 0.2090 0.7275" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3820 0.0180 0.1770"/></geometry>
      <material name="Vanity_1_m7"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1950 0.2345 0.7275" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1755 0.0110 0.0110"/></geometry>
      <material name="Vanity_1_m8"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1222 0.2235 0.7275" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Vanity_1_m9"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2677 0.2235 0.7275" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Vanity_1_m10"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1950 0.2090 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3820 0.0180 0.5470"/></geometry>
      <material name="Vanity_1_m11"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.2345 0.5350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="Vanity_1_m12"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.2235 0.4500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Vanity_1_m13"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.2235 0.6200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Vanity_1_m14"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1950 0.2090 0.3575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3820 0.0180 0.5470"/></geometry>
      <material name="Vanity_1_m15"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.2345 0.5350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="Vanity_1_m16"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.2235 0.4500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Vanity_1_m17"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.2235 0.6200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Vanity_1_m18"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
  </link>
</robot>
