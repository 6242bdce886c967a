<?xml version="1.0"?>
<!-- acrg-bench asset Vase_1; written by acrg-bench build-assets -->
<robot name="Vase_1">
  <link name="base">
    <inertial>
      <origin xyz="-0.0021 0.0021 0.1300" rpy="0 0 0"/>
      <mass value="1.1000"/>
      <inertia ixx="0.0248" ixy="0" ixz="0" iyy="0.0248" iyz="0" izz="0.0042"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_1_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m0"><color rgba="0.6200 0.7200 0.7600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_1_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0021 0.0021 0.1430" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_1_v1.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m1"><color rgba="0.6600 0.7800 0.8600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0021 0.0021 0.2500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_1_v2.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m2"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0021 0.0021 0.4700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_1_v3.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m3"><color rgba="0.7800 0.5300 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0021 0.0221 0.4820" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_1_v4.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m4"><color rgba="0.5460 0.3710 0.3710 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0267 0.0136 0.2300" rpy="0.0000 0.1265 0.3805"/>
      <geometry><mesh filename="meshes/Vase_1_v5.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m5"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0479 0.0221 0.4300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_1_v6.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m6"><color rgba="0.9300 0.8100 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0479 0.0421 0.4420" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_1_v7.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m7"><color rgba="0.6510 0.5670 0.1960 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0280 0.0165 0.2350" rpy="0.0000 0.1177 2.6345"/>
      <geometry><mesh filename="meshes/Vase_1_v8.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m8"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0471 0.0271 0.4400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_1_v9.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m9"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0471 0.0471 0.4520" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_1_v10.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m10"><color rgba="0.6440 0.6440 0.6300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0094 -0.0267 0.2400" rpy="0.0000 0.1199 -1.1903"/>
      <geometry><mesh filename="meshes/Vase_1_v11.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m11"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0179 -0.0479 0.4500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_1_v12.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m12"><color rgba="0.7800 0.5300 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0179 -0.0279 0.4620" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_1_v13.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m13"><color rgba="0.5460 0.3710 0.3710 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0193 -0.0180 0.2200" rpy="0.0000 0.1147 -2.2794"/>
      <geometry><mesh filename="meshes/Vase_1_v14.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m14"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0321 -0.0329 0.4100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_1_v15.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m15"><color rgba="0.6000 0.5600 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0321 -0.0129 0.4220" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_1_v16.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m16"><color rgba="0.4200 0.3920 0.5040 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0238 -0.0094 0.2150" rpy="0.0000 0.1262 -0.4182"/>
      <geometry><mesh filename="meshes/Vase_1_v17.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m17"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0429 -0.0179 0.4000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_1_v18.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m18"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0429 0.0021 0.4120" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_1_v19.obj" scale="1 1 1"/></geometry>
      <material name="Vase_1_m19"><color rgba="0.6440 0.6440 0.6300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0348 0.0177 0.2900" rpy="0.0000 0.5000 0.4000"/>
      <geometry><box size="0.0350 0.0040 0.1000"/></geometry>
      <material name="Vase_1_m20"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0177 0.0389 0.2900" rpy="0.0000 0.5000 1.9708"/>
      <geometry><box size="0.0350 0.0040 0.1000"/></geometry>
      <material name="Vase_1_m21"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0389 -0.0135 0.2900" rpy="0.0000 0.5000 3.5416"/>
      <geometry><box size="0.0350 0.0040 0.1000"/></geometry>
      <material name="Vase_1_m22"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0135 -0.0348 0.2900" rpy="0.0000 0.5000 5.1124"/>
      <geometry><box size="0.0350 0.0040 0.1000"/></geometry>
      <material name="Vase_1_m23"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
  </link>
</robot>
