<?xml version="1.0"?>
<!-- acrg-bench asset RemoteHolder_1; written by acrg-bench build-assets -->
<robot name="RemoteHolder_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0105" rpy="0 0 0"/>
      <mass value="0.4000"/>
      <inertia ixx="0.0010" ixy="0" ixz="0" iyy="0.0030" iyz="0" izz="0.0040"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.1700 0.0080"/></geometry>
      <material name="RemoteHolder_1_m0"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.1700 0.0080"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0790 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.0120 0.0350"/></geometry>
      <material name="RemoteHolder_1_m1"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0790 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.0120 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0790 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.0120 0.0350"/></geometry>
      <material name="RemoteHolder_1_m2"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0790 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3000 0.0120 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1440 0.0000 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0120 0.1460 0.0350"/></geometry>
      <material name="RemoteHolder_1_m3"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1440 0.0000 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0120 0.1460 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1440 0.0000 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0120 0.1460 0.0350"/></geometry>
      <material name="RemoteHolder_1_m4"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1440 0.0000 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0120 0.1460 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0795 0.0280" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2800 0.0010 0.0010"/></geometry>
      <material name="RemoteHolder_1_m5"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0795 0.0280" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2800 0.0010 0.0010"/></geometry>
      <material name="RemoteHolder_1_m6"><color rgba="0.9000 0.8400 0.6800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0085" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2700 0.1400 0.0010"/></geometry>
      <material name="RemoteHolder_1_m7"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
  </link>
</robot>
