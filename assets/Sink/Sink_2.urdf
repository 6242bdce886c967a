<?xml version="1.0"?>
<!-- acrg-bench asset Sink_2; written by acrg-bench build-assets -->
<robot name="Sink_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0540 0.0837" rpy="0 0 0"/>
      <mass value="10.0000"/>
      <inertia ixx="0.5278" ixy="0" ixz="0" iyy="0.6072" iyz="0" izz="0.4698"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5500 0.4600 0.0200"/></geometry>
      <material name="Sink_2_m0"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5500 0.4600 0.0200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2200 0.1100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5500 0.0200 0.2200"/></geometry>
      <material name="Sink_2_m1"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.2200 0.1100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5500 0.0200 0.2200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1950 0.1100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5500 0.0700 0.2200"/></geometry>
      <material name="Sink_2_m2"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1950 0.1100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5500 0.0700 0.2200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2650 0.0250 0.1100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3700 0.2200"/></geometry>
      <material name="Sink_2_m3"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2650 0.0250 0.1100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3700 0.2200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2650 0.0250 0.1100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3700 0.2200"/></geometry>
      <material name="Sink_2_m4"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2650 0.0250 0.1100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3700 0.2200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2260 0.2170" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5740 0.0320 0.0060"/></geometry>
      <material name="Sink_2_m5"><color rgba="0.2024 0.2024 0.2208 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2010 0.2170" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5740 0.0820 0.0060"/></geometry>
      <material name="Sink_2_m6"><color rgba="0.2024 0.2024 0.2208 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2710 0.0250 0.2170" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0320 0.3700 0.0060"/></geometry>
      <material name="Sink_2_m7"><color rgba="0.2024 0.2024 0.2208 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2710 0.0250 0.2170" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0320 0.3700 0.0060"/></geometry>
      <material name="Sink_2_m8"><color rgba="0.2024 0.2024 0.2208 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0250 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_2_v9.obj" scale="1 1 1"/></geometry>
      <material name="Sink_2_m9"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0250 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_2_v10.obj" scale="1 1 1"/></geometry>
      <material name="Sink_2_m10"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1950 0.2300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_2_v11.obj" scale="1 1 1"/></geometry>
      <material name="Sink_2_m11"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1950 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_2_v12.obj" scale="1 1 1"/></geometry>
      <material name="Sink_2_m12"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1889 0.5440" rpy="0.0000 0.2500 1.5708"/>
      <geometry><mesh filename="meshes/Sink_2_v13.obj" scale="1 1 1"/></geometry>
      <material name="Sink_2_m13"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1659 0.5860" rpy="0.0000 0.7500 1.5708"/>
      <geometry><mesh filename="meshes/Sink_2_v14.obj" scale="1 1 1"/></geometry>
      <material name="Sink_2_m14"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1256 0.6119" rpy="0.0000 1.2500 1.5708"/>
      <geometry><mesh filename="meshes/Sink_2_v15.obj" scale="1 1 1"/></geometry>
      <material name="Sink_2_m15"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0777 0.6153" rpy="0.0000 1.7500 1.5708"/>
      <geometry><mesh filename="meshes/Sink_2_v16.obj" scale="1 1 1"/></geometry>
      <material name="Sink_2_m16"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0341 0.5954" rpy="0.0000 2.2500 1.5708"/>
      <geometry><mesh filename="meshes/Sink_2_v17.obj" scale="1 1 1"/></geometry>
      <material name="Sink_2_m17"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0049 0.5499" rpy="0.0000 2.8208 1.5708"/>
      <geometry><mesh filename="meshes/Sink_2_v18.obj" scale="1 1 1"/></geometry>
      <material name="Sink_2_m18"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0050 0.5000" rpy="0.0000 3.1416 0.0000"/>
      <geometry><mesh filename="meshes/Sink_2_v19.obj" scale="1 1 1"/></geometry>
      <material name="Sink_2_m19"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1950 0.5200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_2_v20.obj" scale="1 1 1"/></geometry>
      <material name="Sink_2_m20"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1828 0.5679" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_2_v21.obj" scale="1 1 1"/></geometry>
      <material name="Sink_2_m21"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1490 0.6041" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_2_v22.obj" scale="1 1 1"/></geometry>
      <material name="Sink_2_m22"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1021 0.6197" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_2_v23.obj" scale="1 1 1"/></geometry>
      <material name="Sink_2_m23"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0534 0.6109" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_2_v24.obj" scale="1 1 1"/></geometry>
      <material name="Sink_2_m24"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0149 0.5798" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_2_v25.obj" scale="1 1 1"/></geometry>
      <material name="Sink_2_m25"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0050 0.5200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_2_v26.obj" scale="1 1 1"/></geometry>
      <material name="Sink_2_m26"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 -0.2000 0.2800" rpy="0.0000 1.1970 -0.1974"/>
      <geometry><mesh filename="meshes/Sink_2_v27.obj" scale="1 1 1"/></geometry>
      <material name="Sink_2_m27"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
  </link>
</robot>
