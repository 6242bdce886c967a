<?xml version="1.0"?>
<!-- acrg-bench asset Book_1; written by acrg-bench build-assets -->
<robot name="Book_1">
  <link name="base">
    <inertial>
      <origin xyz="-0.0017 0.0000 0.0225" rpy="0 0 0"/>
      <mass value="0.5000"/>
      <inertia ixx="0.0031" ixy="0" ixz="0" iyy="0.0016" iyz="0" izz="0.0046"/>
    </inertial>
    <visual>
      <origin xyz="0.0005 0.0000 0.0015" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1900 0.2700 0.0030"/></geometry>
      <material name="Book_1_m0"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0005 0.0000 0.0015" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1900 0.2700 0.0030"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0005 0.0000 0.0435" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1900 0.2700 0.0030"/></geometry>
      <material name="Book_1_m1"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0005 0.0000 0.0435" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1900 0.2700 0.0030"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0915 0.0000 0.0225" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0060 0.2700 0.0450"/></geometry>
      <material name="Book_1_m2"><color rgba="0.2210 0.3060 0.4675 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0915 0.0000 0.0225" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0060 0.2700 0.0450"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0015 0.0000 0.0225" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1800 0.2620 0.0390"/></geometry>
      <material name="Book_1_m3"><color rgba="0.9000 0.8800 0.8200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0015 0.0000 0.0225" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1800 0.2620 0.0390"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0950 -0.0945 0.0225" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0010 0.0080 0.0360"/></geometry>
      <material name="Book_1_m4"><color rgba="0.9000 0.8800 0.8200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0950 0.0945 0.0225" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0010 0.0080 0.0360"/></geometry>
      <material name="Book_1_m5"><color rgba="0.9000 0.8800 0.8200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0105 0.0540 0.0455" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1045 0.0486 0.0010"/></geometry>
      <material name="Book_1_m6"><color rgba="0.9000 0.8800 0.8200 1.0000"/></material>
    </visual>
  </link>
</robot>
