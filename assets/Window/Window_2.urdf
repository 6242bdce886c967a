<?xml version="1.0"?>
<!-- acrg-bench asset Window_2; written by acrg-bench build-assets -->
<robot name="Window_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0153 0.4735" rpy="0 0 0"/>
      <mass value="23.0000"/>
      <inertia ixx="1.9236" ixy="0" ixz="0" iyy="3.4009" iyz="0" izz="1.4912"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8800 0.0600 0.0350"/></geometry>
      <material name="Window_2_m0"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8800 0.0600 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0120 0.0650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.0360 0.0600"/></geometry>
      <material name="Window_2_m1"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0120 0.0650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.0360 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0120 0.9700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.0360 0.0600"/></geometry>
      <material name="Window_2_m2"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0120 0.9700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.0360 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3700 -0.0120 0.5175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0360 0.8450"/></geometry>
      <material name="Window_2_m3"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3700 -0.0120 0.5175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0360 0.8450"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3700 -0.0120 0.5175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0360 0.8450"/></geometry>
      <material name="Window_2_m4"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3700 -0.0120 0.5175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0360 0.8450"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0195 0.5175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6800 0.0210 0.8450"/></geometry>
      <material name="Window_2_m5"><color rgba="0.6600 0.7800 0.8600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0195 0.5175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6800 0.0210 0.8450"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0055 0.5175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6800 0.0130 0.0500"/></geometry>
      <material name="Window_2_m6"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0055 0.5175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0240 0.0130 0.8450"/></geometry>
      <material name="Window_2_m7"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0055 0.3062" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6800 0.0130 0.0240"/></geometry>
      <material name="Window_2_m8"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0055 0.7288" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6800 0.0130 0.0240"/></geometry>
      <material name="Window_2_m9"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
  </link>
</robot>
