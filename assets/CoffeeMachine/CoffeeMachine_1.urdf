<?xml version="1.0"?>
<!-- acrg-bench asset CoffeeMachine_1; written by acrg-bench build-assets -->
<robot name="CoffeeMachine_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0686 0.1923" rpy="0 0 0"/>
      <mass value="3.0000"/>
      <inertia ixx="0.0666" ixy="0" ixz="0" iyy="0.0546" iyz="0" izz="0.0512"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0277 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2800 0.3000 0.0350"/></geometry>
      <material name="CoffeeMachine_1_m0"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0277 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2800 0.3000 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1077 0.1975" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2800 0.1400 0.3250"/></geometry>
      <material name="CoffeeMachine_1_m1"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1077 0.1975" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2800 0.1400 0.3250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0373 0.3175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2800 0.1500 0.0850"/></geometry>
      <material name="CoffeeMachine_1_m2"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0373 0.3175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2800 0.1500 0.0850"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.1123 0.3175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2700 0.0040 0.0200"/></geometry>
      <material name="CoffeeMachine_1_m3"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0423 0.0410" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2240 0.1300 0.0120"/></geometry>
      <material name="CoffeeMachine_1_m4"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0177 0.0480" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2128 0.0060 0.0020"/></geometry>
      <material name="CoffeeMachine_1_m5"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0123 0.0480" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2128 0.0060 0.0020"/></geometry>
      <material name="CoffeeMachine_1_m6"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0423 0.0480" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2128 0.0060 0.0020"/></geometry>
      <material name="CoffeeMachine_1_m7"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0723 0.0480" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2128 0.0060 0.0020"/></geometry>
      <material name="CoffeeMachine_1_m8"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1023 0.0480" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2128 0.0060 0.0020"/></geometry>
      <material name="CoffeeMachine_1_m9"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0473 0.2600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CoffeeMachine_1_v10.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeMachine_1_m10"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0473 0.2350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CoffeeMachine_1_v11.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeMachine_1_m11"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1223 0.2325" rpy="0.0000 1.6162 1.5708"/>
      <geometry><mesh filename="meshes/CoffeeMachine_1_v12.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeMachine_1_m12"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CoffeeMachine_1_cup_v.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeMachine_1_m13"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0550 -0.0357 0.2100" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CoffeeMachine_1_v14.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeMachine_1_m14"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1150 0.0398 0.1900" rpy="0.0000 2.4857 1.4841"/>
      <geometry><mesh filename="meshes/CoffeeMachine_1_v15.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeMachine_1_m15"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1300 -0.0377 0.3700" rpy="0.0000 1.5708 1.5708"/>
      <geometry><mesh filename="meshes/CoffeeMachine_1_v16.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeMachine_1_m16"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1300 -0.0377 0.3700" rpy="0.0000 1.5708 1.5708"/>
      <geometry><mesh filename="meshes/CoffeeMachine_1_v17.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeMachine_1_m17"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0600 0.1143 0.3175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0180 0.0040 0.0126"/></geometry>
      <material name="CoffeeMachine_1_m18"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0200 0.1143 0.3175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0180 0.0040 0.0126"/></geometry>
      <material name="CoffeeMachine_1_m19"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0200 0.1143 0.3175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0180 0.0040 0.0126"/></geometry>
      <material name="CoffeeMachine_1_m20"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0600 0.1143 0.3175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0180 0.0040 0.0126"/></geometry>
      <material name="CoffeeMachine_1_m21"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
  </link>
</robot>
