<?xml version="1.0"?>
<!-- acrg-bench asset FloorLamp_2; written by acrg-bench build-assets -->
<robot name="FloorLamp_2">
  <link name="base">
    <inertial>
      <origin xyz="-0.4333 0.0000 0.1317" rpy="0 0 0"/>
      <mass value="5.0000"/>
      <inertia ixx="1.4989" ixy="0" ixz="0" iyy="2.0189" iyz="0" izz="0.6533"/>
    </inertial>
    <visual>
      <origin xyz="-0.4333 0.0000 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3200 0.3200 0.0500"/></geometry>
      <material name="FloorLamp_2_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4333 0.0000 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3200 0.3200 0.0500"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4333 0.0000 0.6750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_2_v1.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_2_m1"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4333 0.0000 0.6750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0160" length="1.2500"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4197 0.0000 1.3943" rpy="0.0000 0.1437 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_2_v2.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_2_m2"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3668 0.0000 1.5715" rpy="0.0000 0.4426 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_2_v3.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_2_m3"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2673 0.0000 1.7157" rpy="0.0000 0.7751 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_2_m4"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1335 0.0000 1.8095" rpy="0.0000 1.1560 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_2_v5.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_2_m5"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0186 0.0000 1.8416" rpy="0.0000 1.5759 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_2_v6.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_2_m6"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1704 0.0000 1.8080" rpy="0.0000 1.9953 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_2_v7.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_2_m7"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3036 0.0000 1.7128" rpy="0.0000 2.3750 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_2_v8.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_2_m8"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4060 0.0000 1.4886" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_2_v9.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_2_m9"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3275 0.0000 1.6543" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_2_v10.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_2_m10"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2072 0.0000 1.7771" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_2_v11.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_2_m11"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0598 0.0000 1.8420" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_2_v12.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_2_m12"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0969 0.0000 1.8412" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_2_v13.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_2_m13"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2439 0.0000 1.7748" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_2_v14.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_2_m14"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3783 0.0000 1.6108" rpy="0.0000 2.7828 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_2_v15.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_2_m15"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_2_shade.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_2_m16"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3933 0.0000 1.4748" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/FloorLamp_2_v17.obj" scale="1 1 1"/></geometry>
      <material name="FloorLamp_2_m17"><color rgba="1.0000 0.9300 0.7000 1.0000"/></material>
    </visual>
  </link>
</robot>
