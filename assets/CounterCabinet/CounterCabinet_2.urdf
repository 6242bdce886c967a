<?xml version="1.0"?>
<!-- acrg-bench asset CounterCabinet_2; written by acrg-bench build-assets -->
<robot name="CounterCabinet_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0121 0.4560" rpy="0 0 0"/>
      <mass value="70.0000"/>
      <inertia ixx="6.9673" ixy="0" ixz="0" iyy="10.5583" iyz="0" izz="8.0757"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0100 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.5800 0.7600"/></geometry>
      <material name="CounterCabinet_2_m0"><color rgba="0.7360 0.7360 0.7200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.5800 0.7600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0400 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.5200 0.1000"/></geometry>
      <material name="CounterCabinet_2_m1"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0400 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.5200 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0100 0.8800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CounterCabinet_2_t2.obj" scale="1 1 1"/></geometry>
      <material name="CounterCabinet_2_m2"><color rgba="0.8000 0.7900 0.7600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0100 0.8800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.6200 0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2500 0.2890 0.7861" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4920 0.0180 0.1398"/></geometry>
      <material name="CounterCabinet_2_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2500 0.3145 0.7861" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2250 0.0110 0.0110"/></geometry>
      <material name="CounterCabinet_2_m4"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3475 0.3035 0.7861" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="CounterCabinet_2_m5"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1525 0.3035 0.7861" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="CounterCabinet_2_m6"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2500 0.2890 0.7861" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4920 0.0180 0.1398"/></geometry>
      <material name="CounterCabinet_2_m7"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2500 0.3145 0.7861" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2250 0.0110 0.0110"/></geometry>
      <material name="CounterCabinet_2_m8"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1525 0.3035 0.7861" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="CounterCabinet_2_m9"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3475 0.3035 0.7861" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="CounterCabinet_2_m10"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2500 0.2890 0.4061" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4920 0.0180 0.6042"/></geometry>
      <material name="CounterCabinet_2_m11"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.3145 0.6122" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="CounterCabinet_2_m12"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.3035 0.5272" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="CounterCabinet_2_m13"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.3035 0.6972" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="CounterCabinet_2_m14"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2500 0.2890 0.4061" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4920 0.0180 0.6042"/></geometry>
      <material name="CounterCabinet_2_m15"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.3145 0.6122" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="CounterCabinet_2_m16"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.3035 0.5272" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="CounterCabinet_2_m17"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.3035 0.6972" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="CounterCabinet_2_m18"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
  </link>
</robot>
