<?xml version="1.0"?>
<!-- acrg-bench asset Window_1; written by acrg-bench build-assets -->
<robot name="Window_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0217 0.6225" rpy="0 0 0"/>
      <mass value="33.2000"/>
      <inertia ixx="4.6934" ixy="0" ixz="0" iyy="10.7358" iyz="0" izz="6.0778"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4800 0.0800 0.0350"/></geometry>
      <material name="Window_1_m0"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4800 0.0800 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0160 0.0650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4000 0.0480 0.0600"/></geometry>
      <material name="Window_1_m1"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0160 0.0650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4000 0.0480 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0160 1.2700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4000 0.0480 0.0600"/></geometry>
      <material name="Window_1_m2"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0160 1.2700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4000 0.0480 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.6700 -0.0160 0.6675" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0480 1.1450"/></geometry>
      <material name="Window_1_m3"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.6700 -0.0160 0.6675" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0480 1.1450"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.6700 -0.0160 0.6675" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0480 1.1450"/></geometry>
      <material name="Window_1_m4"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.6700 -0.0160 0.6675" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0480 1.1450"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0260 0.6675" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2800 0.0280 1.1450"/></geometry>
      <material name="Window_1_m5"><color rgba="0.6600 0.7800 0.8600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0260 0.6675" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2800 0.0280 1.1450"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2133 -0.0065 0.6675" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0190 1.1450"/></geometry>
      <material name="Window_1_m6"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2133 -0.0065 0.6675" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0190 1.1450"/></geometry>
      <material name="Window_1_m7"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0065 0.9400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2800 0.0190 0.0350"/></geometry>
      <material name="Window_1_m8"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
  </link>
</robot>
