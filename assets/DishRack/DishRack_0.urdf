<?xml version="1.0"?>
<!-- acrg-bench asset DishRack_0; written by acrg-bench build-assets -->
<robot name="DishRack_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0060" rpy="0 0 0"/>
      <mass value="1.4000"/>
      <inertia ixx="0.0190" ixy="0" ixz="0" iyy="0.0298" iyz="0" izz="0.0356"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.3200 0.0120"/></geometry>
      <material name="DishRack_0_m0"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.3200 0.0120"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1600 0.0200" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v1.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m1"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.1600 0.1100" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v2.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m2"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1600 0.0200" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v3.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m3"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.1600 0.1100" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v4.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m4"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2200 -0.1600 0.0610" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v5.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m5"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2200 0.1600 0.0610" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v6.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m6"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2200 0.0000 0.1100" rpy="0.0000 1.5708 1.5708"/>
      <geometry><mesh filename="meshes/DishRack_0_v7.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m7"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2200 -0.1600 0.0610" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v8.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m8"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2200 0.1600 0.0610" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v9.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m9"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2200 0.0000 0.1100" rpy="0.0000 1.5708 1.5708"/>
      <geometry><mesh filename="meshes/DishRack_0_v10.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m10"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1600 -0.0800 0.0445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v11.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m11"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1600 0.0800 0.0445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v12.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m12"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1250 -0.0800 0.0445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v13.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m13"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1250 0.0800 0.0445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v14.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m14"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0900 -0.0800 0.0445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v15.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m15"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0900 0.0800 0.0445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v16.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m16"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0550 -0.0800 0.0445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v17.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m17"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0550 0.0800 0.0445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v18.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m18"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0200 -0.0800 0.0445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v19.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m19"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0200 0.0800 0.0445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v20.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m20"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0150 -0.0800 0.0445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v21.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m21"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0150 0.0800 0.0445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v22.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m22"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0500 -0.0800 0.0445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v23.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m23"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0500 0.0800 0.0445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v24.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m24"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0850 -0.0800 0.0445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v25.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m25"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0850 0.0800 0.0445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v26.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m26"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1200 -0.0800 0.0445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v27.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m27"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1200 0.0800 0.0445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v28.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m28"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_cutlery_v.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m29"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1600 0.1100 0.0950" rpy="0.0000 -0.0800 0.0000"/>
      <geometry><box size="0.0060 0.0030 0.1600"/></geometry>
      <material name="DishRack_0_m30"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1780 0.1160 0.0950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0060 0.0030 0.1600"/></geometry>
      <material name="DishRack_0_m31"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1700 0.1000 0.0950" rpy="0.0000 0.0800 0.0000"/>
      <geometry><box size="0.0060 0.0030 0.1600"/></geometry>
      <material name="DishRack_0_m32"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1250 0.0000 0.1230" rpy="0.0000 1.4508 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v33.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m33"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_plate1_v.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m34"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0550 0.0000 0.1280" rpy="0.0000 1.4508 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v35.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m35"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_plate2_v.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m36"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0150 0.0000 0.1180" rpy="0.0000 1.4508 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v37.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m37"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_plate3_v.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m38"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0850 0.0000 0.1180" rpy="0.0000 1.4508 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_v39.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m39"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/DishRack_0_plate4_v.obj" scale="1 1 1"/></geometry>
      <material name="DishRack_0_m40"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
  </link>
</robot>
