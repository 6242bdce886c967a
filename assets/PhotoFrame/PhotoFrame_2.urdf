<?xml version="1.0"?>
<!-- acrg-bench asset PhotoFrame_2; written by acrg-bench build-assets -->
<robot name="PhotoFrame_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0800" rpy="0 0 0"/>
      <mass value="0.5000"/>
      <inertia ixx="0.0012" ixy="0" ixz="0" iyy="0.0031" iyz="0" izz="0.0022"/>
    </inertial>
    <visual>
      <origin xyz="-0.0540 0.0000 0.0800" rpy="0.0000 0.0000 -0.4500"/>
      <geometry><box size="0.1200 0.0120 0.1600"/></geometry>
      <material name="PhotoFrame_2_m0"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0540 0.0000 0.0800" rpy="0.0000 0.0000 -0.4500"/>
      <geometry><box size="0.1200 0.0120 0.1600"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0512 0.0059 0.0800" rpy="0.0000 0.0000 -0.4500"/>
      <geometry><box size="0.0960 0.0010 0.1360"/></geometry>
      <material name="PhotoFrame_2_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0510 0.0063 0.0800" rpy="0.0000 0.0000 -0.4500"/>
      <geometry><box size="0.0840 0.0010 0.1240"/></geometry>
      <material name="PhotoFrame_2_m2"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0509 0.0065 0.0428" rpy="0.0000 0.0000 -0.4500"/>
      <geometry><box size="0.0840 0.0012 0.0496"/></geometry>
      <material name="PhotoFrame_2_m3"><color rgba="0.2200 0.4700 0.4900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0417 0.0023 0.0738" rpy="0.0000 0.0000 -0.4500"/>
      <geometry><box size="0.0185 0.0014 0.0471"/></geometry>
      <material name="PhotoFrame_2_m4"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0417 0.0023 0.1048" rpy="0.0000 0.0000 -0.4500"/>
      <geometry><box size="0.0134 0.0014 0.0134"/></geometry>
      <material name="PhotoFrame_2_m5"><color rgba="0.7360 0.7360 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0540 0.0000 0.0800" rpy="0.0000 0.0000 0.4500"/>
      <geometry><box size="0.1200 0.0120 0.1600"/></geometry>
      <material name="PhotoFrame_2_m6"><color rgba="0.7200 0.6000 0.3200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0540 0.0000 0.0800" rpy="0.0000 0.0000 0.4500"/>
      <geometry><box size="0.1200 0.0120 0.1600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0512 0.0059 0.0800" rpy="0.0000 0.0000 0.4500"/>
      <geometry><box size="0.0960 0.0010 0.1360"/></geometry>
      <material name="PhotoFrame_2_m7"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0510 0.0063 0.0800" rpy="0.0000 0.0000 0.4500"/>
      <geometry><box size="0.0840 0.0010 0.1240"/></geometry>
      <material name="PhotoFrame_2_m8"><color rgba="0.9300 0.8100 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0509 0.0065 0.0428" rpy="0.0000 0.0000 0.4500"/>
      <geometry><box size="0.0840 0.0012 0.0496"/></geometry>
      <material name="PhotoFrame_2_m9"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0599 0.0110 0.0738" rpy="0.0000 0.0000 0.4500"/>
      <geometry><box size="0.0185 0.0014 0.0471"/></geometry>
      <material name="PhotoFrame_2_m10"><color rgba="0.1500 0.1900 0.3100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0599 0.0110 0.1048" rpy="0.0000 0.0000 0.4500"/>
      <geometry><box size="0.0134 0.0014 0.0134"/></geometry>
      <material name="PhotoFrame_2_m11"><color rgba="0.1200 0.1520 0.2480 1.0000"/></material>
    </visual>
  </link>
</robot>
