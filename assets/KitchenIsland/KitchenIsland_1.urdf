<?xml version="1.0"?>
<!-- acrg-bench asset KitchenIsland_1; written by acrg-bench build-assets -->
<robot name="KitchenIsland_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0697 0.4662" rpy="0 0 0"/>
      <mass value="140.0000"/>
      <inertia ixx="18.9000" ixy="0" ixz="0" iyy="35.7000" iyz="0" izz="35.7000"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0760 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4400 0.6520 0.7600"/></geometry>
      <material name="KitchenIsland_1_m0"><color rgba="0.7360 0.7360 0.7200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0760 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4400 0.6520 0.7600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0600 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.3800 0.5600 0.1000"/></geometry>
      <material name="KitchenIsland_1_m1"><color rgba="0.2400 0.2400 0.2600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0600 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.3800 0.5600 0.1000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.8800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KitchenIsland_1_t2.obj" scale="1 1 1"/></geometry>
      <material name="KitchenIsland_1_m2"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.8800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.5000 0.9000 0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.5400 0.4110 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3520 0.0180 0.1503"/></geometry>
      <material name="KitchenIsland_1_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.5400 0.4365 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1620 0.0110 0.0110"/></geometry>
      <material name="KitchenIsland_1_m4"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.6060 0.4255 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_1_m5"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4740 0.4255 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_1_m6"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1800 0.4110 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3520 0.0180 0.1503"/></geometry>
      <material name="KitchenIsland_1_m7"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1800 0.4365 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1620 0.0110 0.0110"/></geometry>
      <material name="KitchenIsland_1_m8"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2460 0.4255 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_1_m9"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1140 0.4255 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_1_m10"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1800 0.4110 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3520 0.0180 0.1503"/></geometry>
      <material name="KitchenIsland_1_m11"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1800 0.4365 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1620 0.0110 0.0110"/></geometry>
      <material name="KitchenIsland_1_m12"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1140 0.4255 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_1_m13"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2460 0.4255 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_1_m14"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.5400 0.4110 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3520 0.0180 0.1503"/></geometry>
      <material name="KitchenIsland_1_m15"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.5400 0.4365 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1620 0.0110 0.0110"/></geometry>
      <material name="KitchenIsland_1_m16"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4740 0.4255 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_1_m17"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.6060 0.4255 0.7808" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_1_m18"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.5400 0.4110 0.4008" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3520 0.0180 0.5937"/></geometry>
      <material name="KitchenIsland_1_m19"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4050 0.4365 0.6017" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="KitchenIsland_1_m20"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4050 0.4255 0.5167" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_1_m21"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4050 0.4255 0.6867" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_1_m22"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1800 0.4110 0.4008" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3520 0.0180 0.5937"/></geometry>
      <material name="KitchenIsland_1_m23"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3150 0.4365 0.6017" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="KitchenIsland_1_m24"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3150 0.4255 0.5167" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_1_m25"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3150 0.4255 0.6867" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_1_m26"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1800 0.4110 0.4008" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3520 0.0180 0.5937"/></geometry>
      <material name="KitchenIsland_1_m27"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3150 0.4365 0.6017" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="KitchenIsland_1_m28"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3150 0.4255 0.5167" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_1_m29"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3150 0.4255 0.6867" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_1_m30"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.5400 0.4110 0.4008" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3520 0.0180 0.5937"/></geometry>
      <material name="KitchenIsland_1_m31"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4050 0.4365 0.6017" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0110 0.0110 0.2000"/></geometry>
      <material name="KitchenIsland_1_m32"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4050 0.4255 0.5167" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_1_m33"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4050 0.4255 0.6867" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="KitchenIsland_1_m34"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4800 -0.2550 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.0100 0.6400"/></geometry>
      <material name="KitchenIsland_1_m35"><color rgba="0.8740 0.8740 0.8550 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2550 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.0100 0.6400"/></geometry>
      <material name="KitchenIsland_1_m36"><color rgba="0.8740 0.8740 0.8550 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4800 -0.2550 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.0100 0.6400"/></geometry>
      <material name="KitchenIsland_1_m37"><color rgba="0.8740 0.8740 0.8550 1.0000"/></material>
    </visual>
  </link>
</robot>
