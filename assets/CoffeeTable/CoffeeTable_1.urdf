<?xml version="1.0"?>
<!-- acrg-bench asset CoffeeTable_1; written by acrg-bench build-assets -->
<robot name="CoffeeTable_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.2366" rpy="0 0 0"/>
      <mass value="20.0000"/>
      <inertia ixx="0.8667" ixy="0" ixz="0" iyy="2.2833" iyz="0" izz="2.6167"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.3940" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1000 0.6000 0.0120"/></geometry>
      <material name="CoffeeTable_1_m0"><color rgba="0.7400 0.8500 0.8800 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.3940" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1000 0.6000 0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.5375 -0.2875 0.1940" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.0250 0.3880"/></geometry>
      <material name="CoffeeTable_1_m1"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.5375 -0.2875 0.1940" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.0250 0.3880"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.5375 0.2875 0.1940" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.0250 0.3880"/></geometry>
      <material name="CoffeeTable_1_m2"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.5375 0.2875 0.1940" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.0250 0.3880"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.5375 -0.2875 0.1940" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.0250 0.3880"/></geometry>
      <material name="CoffeeTable_1_m3"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.5375 -0.2875 0.1940" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.0250 0.3880"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.5375 0.2875 0.1940" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.0250 0.3880"/></geometry>
      <material name="CoffeeTable_1_m4"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.5375 0.2875 0.1940" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.0250 0.3880"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2875 0.3755" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1000 0.0250 0.0250"/></geometry>
      <material name="CoffeeTable_1_m5"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2875 0.3755" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1000 0.0250 0.0250"/></geometry>
      <material name="CoffeeTable_1_m6"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.5375 0.0000 0.3755" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.6000 0.0250"/></geometry>
      <material name="CoffeeTable_1_m7"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.5375 0.0000 0.3755" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.6000 0.0250"/></geometry>
      <material name="CoffeeTable_1_m8"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2875 0.0925" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1000 0.0250 0.0250"/></geometry>
      <material name="CoffeeTable_1_m9"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2875 0.0925" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1000 0.0250 0.0250"/></geometry>
      <material name="CoffeeTable_1_m10"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.5375 0.0000 0.0925" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.6000 0.0250"/></geometry>
      <material name="CoffeeTable_1_m11"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.5375 0.0000 0.0925" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.6000 0.0250"/></geometry>
      <material name="CoffeeTable_1_m12"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0975" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CoffeeTable_1_t13.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeTable_1_m13"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0975" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0500 0.5500 0.0150"/></geometry>
    </collision>
  </link>
</robot>
