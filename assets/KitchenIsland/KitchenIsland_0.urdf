<?xml version="1.0"?>
<!-- acrg-bench asset KitchenIsland_0; written by acrg-bench build-assets -->
<robot name="KitchenIsland_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0100 0.4610" rpy="0 0 0"/>
      <mass value="128.0000"/>
      <inertia ixx="15.4667" ixy="0" ixz="0" iyy="24.0000" iyz="0" izz="22.1867"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0090 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1400 0.7220 0.7600"/></geometry>
      <material name="KitchenIsland_0_m0"><color rgba="0.2320 0.3040 0.4240 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0090 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.1400 0.7220 0.7600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0250 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0800 0.6300 0.1000"/></geometry>
      <material name="KitchenIsland_0_m1"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0250 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0800 0.6300 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.8800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KitchenIsland_0_t2.obj" scale="1 1 1"/></geometry>
      <material name="KitchenIsland_0_m2"><color rgba="0.8000 0.7900 0.7600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.8800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.2000 0.8000 0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2850 0.3610 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5620 0.0180 0.1503"/></geometry>
      <material name="KitchenIsland_0_m3"><color rgba="0.2900 0.3800 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2850 0.3865 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2565 0.0110 0.0110"/></geometry>
      <material name="KitchenIsland_0_m4"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3982 0.3755 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_0_m5"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1717 0.3755 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_0_m6"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2850 0.3610 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5620 0.0180 0.1503"/></geometry>
      <material name="KitchenIsland_0_m7"><color rgba="0.2900 0.3800 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2850 0.3865 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2565 0.0110 0.0110"/></geometry>
      <material name="KitchenIsland_0_m8"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1717 0.3755 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_0_m9"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3982 0.3755 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_0_m10"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2850 0.3610 0.4008" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5620 0.0180 0.5937"/></geometry>
      <material name="KitchenIsland_0_m11"><color rgba="0.2900 0.3800 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.3865 0.6017" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="KitchenIsland_0_m12"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.3755 0.5167" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_0_m13"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0450 0.3755 0.6867" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_0_m14"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2850 0.3610 0.4008" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5620 0.0180 0.5937"/></geometry>
      <material name="KitchenIsland_0_m15"><color rgba="0.2900 0.3800 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.3865 0.6017" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="KitchenIsland_0_m16"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.3755 0.5167" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_0_m17"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0450 0.3755 0.6867" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_0_m18"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2850 -0.3750 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5300 0.0100 0.6400"/></geometry>
      <material name="KitchenIsland_0_m19"><color rgba="0.2755 0.3610 0.5035 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2850 -0.3750 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5300 0.0100 0.6400"/></geometry>
      <material name="KitchenIsland_0_m20"><color rgba="0.2755 0.3610 0.5035 1.0000"/></material>
    </visual>
  </link>
</robot>
