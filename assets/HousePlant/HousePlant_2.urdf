<?xml version="1.0"?>
<!-- acrg-bench asset HousePlant_2; written by acrg-bench build-assets -->
<robot name="HousePlant_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.1800" rpy="0 0 0"/>
      <mass value="6.0000"/>
      <inertia ixx="0.8713" ixy="0" ixz="0" iyy="0.8769" iyz="0" izz="0.1404"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_2_pot.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_2_m0"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_2_pot.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.3375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_2_v1.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_2_m1"><color rgba="0.2500 0.1800 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.6150" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_2_v2.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_2_m2"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0948 0.0134 0.9510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_2_v3.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_2_m3"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0157 0.0004 1.1706" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_2_m4"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0049 0.0781 1.0163" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_2_v5.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_2_m5"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0849 0.0442 0.9802" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_2_v6.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_2_m6"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0871 -0.0432 1.0246" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_2_v7.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_2_m7"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0193 -0.0055 1.0110" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_2_v8.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_2_m8"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0278 0.0146 0.9372" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_2_v9.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_2_m9"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0501 0.0490 1.1559" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_2_v10.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_2_m10"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0305 -0.0455 0.9929" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_2_v11.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_2_m11"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0558 0.0795 1.1392" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_2_v12.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_2_m12"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0913 0.0039 1.0325" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_2_v13.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_2_m13"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0417 0.0776 1.1251" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_2_v14.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_2_m14"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
  </link>
</robot>
