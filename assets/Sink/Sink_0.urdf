<?xml version="1.0"?>
<!-- acrg-bench asset Sink_0; written by acrg-bench build-assets -->
<robot name="Sink_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0555 0.0737" rpy="0 0 0"/>
      <mass value="10.0000"/>
      <inertia ixx="0.5235" ixy="0" ixz="0" iyy="0.6363" iyz="0" izz="0.5362"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.4800 0.0200"/></geometry>
      <material name="Sink_0_m0"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.4800 0.0200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2300 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.0200 0.2000"/></geometry>
      <material name="Sink_0_m1"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.2300 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.0200 0.2000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2050 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.0700 0.2000"/></geometry>
      <material name="Sink_0_m2"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2050 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6000 0.0700 0.2000"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2900 0.0250 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3900 0.2000"/></geometry>
      <material name="Sink_0_m3"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2900 0.0250 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3900 0.2000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2900 0.0250 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3900 0.2000"/></geometry>
      <material name="Sink_0_m4"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2900 0.0250 0.1000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.3900 0.2000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2360 0.1970" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6240 0.0320 0.0060"/></geometry>
      <material name="Sink_0_m5"><color rgba="0.6624 0.6716 0.6900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2110 0.1970" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6240 0.0820 0.0060"/></geometry>
      <material name="Sink_0_m6"><color rgba="0.6624 0.6716 0.6900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2960 0.0250 0.1970" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0320 0.3900 0.0060"/></geometry>
      <material name="Sink_0_m7"><color rgba="0.6624 0.6716 0.6900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2960 0.0250 0.1970" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0320 0.3900 0.0060"/></geometry>
      <material name="Sink_0_m8"><color rgba="0.6624 0.6716 0.6900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0250 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_0_v9.obj" scale="1 1 1"/></geometry>
      <material name="Sink_0_m9"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0250 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_0_v10.obj" scale="1 1 1"/></geometry>
      <material name="Sink_0_m10"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2050 0.2100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_0_v11.obj" scale="1 1 1"/></geometry>
      <material name="Sink_0_m11"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2050 0.3600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_0_v12.obj" scale="1 1 1"/></geometry>
      <material name="Sink_0_m12"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1989 0.5240" rpy="0.0000 0.2500 1.5708"/>
      <geometry><mesh filename="meshes/Sink_0_v13.obj" scale="1 1 1"/></geometry>
      <material name="Sink_0_m13"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1759 0.5660" rpy="0.0000 0.7500 1.5708"/>
      <geometry><mesh filename="meshes/Sink_0_v14.obj" scale="1 1 1"/></geometry>
      <material name="Sink_0_m14"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1356 0.5919" rpy="0.0000 1.2500 1.5708"/>
      <geometry><mesh filename="meshes/Sink_0_v15.obj" scale="1 1 1"/></geometry>
      <material name="Sink_0_m15"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0877 0.5953" rpy="0.0000 1.7500 1.5708"/>
      <geometry><mesh filename="meshes/Sink_0_v16.obj" scale="1 1 1"/></geometry>
      <material name="Sink_0_m16"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0441 0.5754" rpy="0.0000 2.2500 1.5708"/>
      <geometry><mesh filename="meshes/Sink_0_v17.obj" scale="1 1 1"/></geometry>
      <material name="Sink_0_m17"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0149 0.5299" rpy="0.0000 2.8208 1.5708"/>
      <geometry><mesh filename="meshes/Sink_0_v18.obj" scale="1 1 1"/></geometry>
      <material name="Sink_0_m18"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0050 0.4800" rpy="0.0000 3.1416 0.0000"/>
      <geometry><mesh filename="meshes/Sink_0_v19.obj" scale="1 1 1"/></geometry>
      <material name="Sink_0_m19"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2050 0.5000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_0_v20.obj" scale="1 1 1"/></geometry>
      <material name="Sink_0_m20"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1928 0.5479" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_0_v21.obj" scale="1 1 1"/></geometry>
      <material name="Sink_0_m21"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1590 0.5841" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_0_v22.obj" scale="1 1 1"/></geometry>
      <material name="Sink_0_m22"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1121 0.5997" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_0_v23.obj" scale="1 1 1"/></geometry>
      <material name="Sink_0_m23"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0634 0.5909" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_0_v24.obj" scale="1 1 1"/></geometry>
      <material name="Sink_0_m24"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0249 0.5598" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_0_v25.obj" scale="1 1 1"/></geometry>
      <material name="Sink_0_m25"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0050 0.5000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sink_0_v26.obj" scale="1 1 1"/></geometry>
      <material name="Sink_0_m26"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 -0.2100 0.2600" rpy="0.0000 1.1970 -0.1974"/>
      <geometry><mesh filename="meshes/Sink_0_v27.obj" scale="1 1 1"/></geometry>
      <material name="Sink_0_m27"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
  </link>
</robot>
