<?xml version="1.0"?>
<!-- acrg-bench asset Fridge_0; written by acrg-bench build-assets -->
<robot name="Fridge_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0244 0.9029" rpy="0 0 0"/>
      <mass value="60.0000"/>
      <inertia ixx="19.1993" ixy="0" ixz="0" iyy="18.8667" iyz="0" izz="5.2326"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0480 0.9000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7000 0.6500 1.8000"/></geometry>
      <material name="Fridge_0_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0480 0.9000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7000 0.6500 1.8000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2730 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6400 0.0100 0.0700"/></geometry>
      <material name="Fridge_0_m1"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2700 0.2800 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_0_m2"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1620 0.2800 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_0_m3"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0540 0.2800 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_0_m4"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0540 0.2800 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_0_m5"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1620 0.2800 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_0_m6"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2700 0.2800 0.0450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0040 0.0550"/></geometry>
      <material name="Fridge_0_m7"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.3020 1.5750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6960 0.0500 0.4440"/></geometry>
      <material name="Fridge_0_m8"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.3020 1.5750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6960 0.0500 0.4440"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.3020 0.7200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6960 0.0500 1.2540"/></geometry>
      <material name="Fridge_0_m9"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.3020 0.7200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6960 0.0500 1.2540"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.3020 1.3500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7000 0.0520 0.0060"/></geometry>
      <material name="Fridge_0_m10"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2900 0.3620 1.5200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.0220 0.2600"/></geometry>
      <material name="Fridge_0_m11"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2900 0.3420 1.4100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 0.0300 0.0200"/></geometry>
      <material name="Fridge_0_m12"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2900 0.3420 1.6300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 0.0300 0.0200"/></geometry>
      <material name="Fridge_0_m13"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2900 0.3620 1.0750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.0220 0.4500"/></geometry>
      <material name="Fridge_0_m14"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2900 0.3420 0.8700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 0.0300 0.0200"/></geometry>
      <material name="Fridge_0_m15"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2900 0.3420 1.2800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0150 0.0300 0.0200"/></geometry>
      <material name="Fridge_0_m16"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.3630 1.8060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6600 0.0040 0.0120"/></geometry>
      <material name="Fridge_0_m17"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
  </link>
</robot>
