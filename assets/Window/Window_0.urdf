<?xml version="1.0"?>
<!-- acrg-bench asset Window_0; written by acrg-bench build-assets -->
<robot name="Window_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0185 0.5728" rpy="0 0 0"/>
      <mass value="27.0000"/>
      <inertia ixx="3.2510" ixy="0" ixz="0" iyy="5.8644" iyz="0" izz="2.6354"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0800 0.0700 0.0350"/></geometry>
      <material name="Window_0_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0800 0.0700 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0140 0.0650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.0420 0.0600"/></geometry>
      <material name="Window_0_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0140 0.0650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.0420 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0140 1.1700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.0420 0.0600"/></geometry>
      <material name="Window_0_m2"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0140 1.1700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.0420 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4700 -0.0140 0.6175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0420 1.0450"/></geometry>
      <material name="Window_0_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4700 -0.0140 0.6175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0420 1.0450"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4700 -0.0140 0.6175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0420 1.0450"/></geometry>
      <material name="Window_0_m4"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4700 -0.0140 0.6175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0420 1.0450"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0228 0.6175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8800 0.0245 1.0450"/></geometry>
      <material name="Window_0_m5"><color rgba="0.6600 0.7800 0.8600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0228 0.6175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8800 0.0245 1.0450"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0060 0.6175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0160 1.0450"/></geometry>
      <material name="Window_0_m6"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0060 0.8265" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8800 0.0160 0.0350"/></geometry>
      <material name="Window_0_m7"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
  </link>
</robot>
