<?xml version="1.0"?>
<!-- acrg-bench asset Dresser_0; written by acrg-bench build-assets -->
<robot name="Dresser_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0084 0.4299" rpy="0 0 0"/>
      <mass value="50.0000"/>
      <inertia ixx="4.0604" ixy="0" ixz="0" iyy="9.0104" iyz="0" izz="7.0500"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.8350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2000 0.4800 0.0300"/></geometry>
      <material name="Dresser_0_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.8350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2000 0.4800 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0090 0.4400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2000 0.4620 0.7600"/></geometry>
      <material name="Dresser_0_m1"><color rgba="0.7360 0.7360 0.7200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0090 0.4400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2000 0.4620 0.7600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0040 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1400 0.4120 0.0600"/></geometry>
      <material name="Dresser_0_m2"><color rgba="0.5520 0.5520 0.5400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0040 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1400 0.4120 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2950 0.2310 0.6908" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5820 0.0180 0.2403"/></geometry>
      <material name="Dresser_0_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2950 0.2565 0.7450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2655 0.0110 0.0110"/></geometry>
      <material name="Dresser_0_m4"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4127 0.2455 0.7450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_0_m5"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1772 0.2455 0.7450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_0_m6"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2950 0.2310 0.6908" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5820 0.0180 0.2403"/></geometry>
      <material name="Dresser_0_m7"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2950 0.2565 0.7450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2655 0.0110 0.0110"/></geometry>
      <material name="Dresser_0_m8"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1772 0.2455 0.7450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_0_m9"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4127 0.2455 0.7450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_0_m10"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2950 0.2310 0.4425" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5820 0.0180 0.2403"/></geometry>
      <material name="Dresser_0_m11"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2950 0.2565 0.4967" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2655 0.0110 0.0110"/></geometry>
      <material name="Dresser_0_m12"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4127 0.2455 0.4967" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_0_m13"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1772 0.2455 0.4967" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_0_m14"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2950 0.2310 0.4425" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5820 0.0180 0.2403"/></geometry>
      <material name="Dresser_0_m15"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2950 0.2565 0.4967" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2655 0.0110 0.0110"/></geometry>
      <material name="Dresser_0_m16"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1772 0.2455 0.4967" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_0_m17"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4127 0.2455 0.4967" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_0_m18"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2950 0.2310 0.1942" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5820 0.0180 0.2403"/></geometry>
      <material name="Dresser_0_m19"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2950 0.2565 0.2483" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2655 0.0110 0.0110"/></geometry>
      <material name="Dresser_0_m20"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4127 0.2455 0.2483" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_0_m21"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1772 0.2455 0.2483" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_0_m22"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2950 0.2310 0.1942" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5820 0.0180 0.2403"/></geometry>
      <material name="Dresser_0_m23"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2950 0.2565 0.2483" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2655 0.0110 0.0110"/></geometry>
      <material name="Dresser_0_m24"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1772 0.2455 0.2483" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_0_m25"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4127 0.2455 0.2483" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_0_m26"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
  </link>
</robot>
