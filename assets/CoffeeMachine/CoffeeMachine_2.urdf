<?xml version="1.0"?>
<!-- acrg-bench asset CoffeeMachine_2; written by acrg-bench build-assets -->
<robot name="CoffeeMachine_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0598 0.1888" rpy="0 0 0"/>
      <mass value="3.0000"/>
      <inertia ixx="0.0673" ixy="0" ixz="0" iyy="0.0432" iyz="0" izz="0.0441"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0147 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2000 0.3300 0.0350"/></geometry>
      <material name="CoffeeMachine_2_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0147 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2000 0.3300 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1098 0.1925" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2000 0.1400 0.3150"/></geometry>
      <material name="CoffeeMachine_2_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1098 0.1925" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2000 0.1400 0.3150"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0503 0.3075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2000 0.1800 0.0850"/></geometry>
      <material name="CoffeeMachine_2_m2"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0503 0.3075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2000 0.1800 0.0850"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.1402 0.3075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1900 0.0040 0.0200"/></geometry>
      <material name="CoffeeMachine_2_m3"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0553 0.0410" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1600 0.1600 0.0120"/></geometry>
      <material name="CoffeeMachine_2_m4"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0047 0.0480" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1520 0.0060 0.0020"/></geometry>
      <material name="CoffeeMachine_2_m5"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0253 0.0480" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1520 0.0060 0.0020"/></geometry>
      <material name="CoffeeMachine_2_m6"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0553 0.0480" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1520 0.0060 0.0020"/></geometry>
      <material name="CoffeeMachine_2_m7"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0853 0.0480" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1520 0.0060 0.0020"/></geometry>
      <material name="CoffeeMachine_2_m8"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1153 0.0480" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1520 0.0060 0.0020"/></geometry>
      <material name="CoffeeMachine_2_m9"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CoffeeMachine_2_mug_v.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeMachine_2_m10"><color rgba="0.8000 0.6400 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1053 0.0900" rpy="0.0000 0.7854 1.5708"/>
      <geometry><box size="0.0424 0.0120 0.0200"/></geometry>
      <material name="CoffeeMachine_2_m11"><color rgba="0.8000 0.6400 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1402 0.3075" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/CoffeeMachine_2_v12.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeMachine_2_m12"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0503 0.3570" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.1200 0.0150"/></geometry>
      <material name="CoffeeMachine_2_m13"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1828 0.3075" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CoffeeMachine_2_v14.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeMachine_2_m14"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1598 0.1575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1700 0.0500 0.2450"/></geometry>
      <material name="CoffeeMachine_2_m15"><color rgba="0.6200 0.7200 0.7600 1.0000"/></material>
    </visual>
  </link>
</robot>
