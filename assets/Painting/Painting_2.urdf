<?xml version="1.0"?>
<!-- acrg-bench asset Painting_2; written by acrg-bench build-assets -->
<robot name="Painting_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0042 0.2750" rpy="0 0 0"/>
      <mass value="2.6600"/>
      <inertia ixx="0.0673" ixy="0" ixz="0" iyy="0.1025" iyz="0" izz="0.0357"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4000 0.0300 0.0350"/></geometry>
      <material name="Painting_2_m0"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4000 0.0300 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.5325" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4000 0.0300 0.0350"/></geometry>
      <material name="Painting_2_m1"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.5325" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4000 0.0300 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1825 0.0000 0.2750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0300 0.4800"/></geometry>
      <material name="Painting_2_m2"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1825 0.0000 0.2750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0300 0.4800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1825 0.0000 0.2750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0300 0.4800"/></geometry>
      <material name="Painting_2_m3"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1825 0.0000 0.2750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0300 0.4800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0075 0.2750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3300 0.0150 0.4800"/></geometry>
      <material name="Painting_2_m4"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0075 0.2750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3300 0.0150 0.4800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0005 0.1290" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2900 0.0010 0.1480"/></geometry>
      <material name="Painting_2_m5"><color rgba="0.8500 0.5500 0.4500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0245 0.0015 0.2369" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Painting_2_v6.obj" scale="1 1 1"/></geometry>
      <material name="Painting_2_m6"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0629 0.0025 0.2136" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1443 0.0010 0.1022"/></geometry>
      <material name="Painting_2_m7"><color rgba="0.8000 0.6200 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0467 0.0035 0.2760" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Painting_2_v8.obj" scale="1 1 1"/></geometry>
      <material name="Painting_2_m8"><color rgba="0.2900 0.3800 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0638 0.0045 0.2957" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1670 0.0010 0.1204"/></geometry>
      <material name="Painting_2_m9"><color rgba="0.6000 0.2600 0.2300 1.0000"/></material>
    </visual>
  </link>
</robot>
