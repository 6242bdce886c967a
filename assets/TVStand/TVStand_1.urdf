<?xml version="1.0"?>
<!-- acrg-bench asset TVStand_1; written by acrg-bench build-assets -->
<robot name="TVStand_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0474 0.2810" rpy="0 0 0"/>
      <mass value="35.0000"/>
      <inertia ixx="1.1100" ixy="0" ixz="0" iyy="8.0573" iyz="0" izz="7.9861"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.4390" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 0.4000 0.0220"/></geometry>
      <material name="TVStand_1_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.4390" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 0.4000 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1900 0.2740" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 0.0200 0.3080"/></geometry>
      <material name="TVStand_1_m1"><color rgba="0.6440 0.6440 0.6300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1900 0.2740" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 0.0200 0.3080"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.7890 -0.0090 0.2740" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.3820 0.3080"/></geometry>
      <material name="TVStand_1_m2"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.7890 -0.0090 0.2740" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.3820 0.3080"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.7890 -0.0090 0.2740" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.3820 0.3080"/></geometry>
      <material name="TVStand_1_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.7890 -0.0090 0.2740" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.3820 0.3080"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0090 0.1310" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 0.3820 0.0220"/></geometry>
      <material name="TVStand_1_m4"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0090 0.1310" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6000 0.3820 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.7400 -0.1400 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/TVStand_1_v5.obj" scale="1 1 1"/></geometry>
      <material name="TVStand_1_m5"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.7400 -0.1400 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0175" length="0.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.7400 0.1400 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/TVStand_1_v6.obj" scale="1 1 1"/></geometry>
      <material name="TVStand_1_m6"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.7400 0.1400 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0175" length="0.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.7400 -0.1400 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/TVStand_1_v7.obj" scale="1 1 1"/></geometry>
      <material name="TVStand_1_m7"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.7400 -0.1400 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0175" length="0.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.7400 0.1400 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/TVStand_1_v8.obj" scale="1 1 1"/></geometry>
      <material name="TVStand_1_m8"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.7400 0.1400 0.0600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0175" length="0.1200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.5187 0.1910 0.2850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5107 0.0180 0.2780"/></geometry>
      <material name="TVStand_1_m9"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.5187 0.2165 0.3580" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2334 0.0110 0.0110"/></geometry>
      <material name="TVStand_1_m10"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.6204 0.2055 0.3580" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="TVStand_1_m11"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4170 0.2055 0.3580" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="TVStand_1_m12"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1910 0.2850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5107 0.0180 0.2780"/></geometry>
      <material name="TVStand_1_m13"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2165 0.3580" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2334 0.0110 0.0110"/></geometry>
      <material name="TVStand_1_m14"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1017 0.2055 0.3580" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="TVStand_1_m15"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1017 0.2055 0.3580" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="TVStand_1_m16"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.5187 0.1910 0.2850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5107 0.0180 0.2780"/></geometry>
      <material name="TVStand_1_m17"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.5187 0.2165 0.3580" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2334 0.0110 0.0110"/></geometry>
      <material name="TVStand_1_m18"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4170 0.2055 0.3580" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="TVStand_1_m19"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.6204 0.2055 0.3580" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="TVStand_1_m20"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
  </link>
</robot>
