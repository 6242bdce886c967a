<?xml version="1.0"?>
<!-- acrg-bench asset KitchenIsland_2; written by acrg-bench build-assets -->
<robot name="KitchenIsland_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0926 0.4685" rpy="0 0 0"/>
      <mass value="152.0000"/>
      <inertia ixx="20.5200" ixy="0" ixz="0" iyy="51.3000" iyz="0" izz="51.3000"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.1010 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.7400 0.6020 0.7600"/></geometry>
      <material name="KitchenIsland_2_m0"><color rgba="0.3040 0.3840 0.3040 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.1010 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.7400 0.6020 0.7600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0850 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6800 0.5100 0.1000"/></geometry>
      <material name="KitchenIsland_2_m1"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0850 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.6800 0.5100 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.8800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KitchenIsland_2_t2.obj" scale="1 1 1"/></geometry>
      <material name="KitchenIsland_2_m2"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.8800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.8000 0.9000 0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.6525 0.4110 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4270 0.0180 0.1503"/></geometry>
      <material name="KitchenIsland_2_m3"><color rgba="0.3800 0.4800 0.3800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.6525 0.4365 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1958 0.0110 0.0110"/></geometry>
      <material name="KitchenIsland_2_m4"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.7354 0.4255 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_2_m5"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.5696 0.4255 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_2_m6"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2175 0.4110 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4270 0.0180 0.1503"/></geometry>
      <material name="KitchenIsland_2_m7"><color rgba="0.3800 0.4800 0.3800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2175 0.4365 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1958 0.0110 0.0110"/></geometry>
      <material name="KitchenIsland_2_m8"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3004 0.4255 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_2_m9"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1346 0.4255 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_2_m10"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2175 0.4110 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4270 0.0180 0.1503"/></geometry>
      <material name="KitchenIsland_2_m11"><color rgba="0.3800 0.4800 0.3800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2175 0.4365 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1957 0.0110 0.0110"/></geometry>
      <material name="KitchenIsland_2_m12"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1346 0.4255 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_2_m13"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3004 0.4255 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_2_m14"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.6525 0.4110 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4270 0.0180 0.1503"/></geometry>
      <material name="KitchenIsland_2_m15"><color rgba="0.3800 0.4800 0.3800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.6525 0.4365 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1958 0.0110 0.0110"/></geometry>
      <material name="KitchenIsland_2_m16"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.5696 0.4255 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_2_m17"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.7354 0.4255 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_2_m18"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.6525 0.4110 0.4008" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4270 0.0180 0.5937"/></geometry>
      <material name="KitchenIsland_2_m19"><color rgba="0.3800 0.4800 0.3800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4800 0.4365 0.6017" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="KitchenIsland_2_m20"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4800 0.4255 0.5167" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_2_m21"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4800 0.4255 0.6867" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_2_m22"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2175 0.4110 0.4008" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4270 0.0180 0.5937"/></geometry>
      <material name="KitchenIsland_2_m23"><color rgba="0.3800 0.4800 0.3800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3900 0.4365 0.6017" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="KitchenIsland_2_m24"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3900 0.4255 0.5167" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_2_m25"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3900 0.4255 0.6867" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_2_m26"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2175 0.4110 0.4008" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4270 0.0180 0.5937"/></geometry>
      <material name="KitchenIsland_2_m27"><color rgba="0.3800 0.4800 0.3800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3900 0.4365 0.6017" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="KitchenIsland_2_m28"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3900 0.4255 0.5167" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_2_m29"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3900 0.4255 0.6867" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_2_m30"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.6525 0.4110 0.4008" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4270 0.0180 0.5937"/></geometry>
      <material name="KitchenIsland_2_m31"><color rgba="0.3800 0.4800 0.3800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4800 0.4365 0.6017" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="KitchenIsland_2_m32"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4800 0.4255 0.5167" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_2_m33"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4800 0.4255 0.6867" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_2_m34"><color rgba="0.7000 0.7200 0.7400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.6525 -0.2050 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3950 0.0100 0.6400"/></geometry>
      <material name="KitchenIsland_2_m35"><color rgba="0.3610 0.4560 0.3610 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2175 -0.2050 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3950 0.0100 0.6400"/></geometry>
      <material name="KitchenIsland_2_m36"><color rgba="0.3610 0.4560 0.3610 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2175 -0.2050 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3950 0.0100 0.6400"/></geometry>
      <material name="KitchenIsland_2_m37"><color rgba="0.3610 0.4560 0.3610 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.6525 -0.2050 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3950 0.0100 0.6400"/></geometry>
      <material name="KitchenIsland_2_m38"><color rgba="0.3610 0.4560 0.3610 1.0000"/></material>
    </visual>
  </link>
</robot>
