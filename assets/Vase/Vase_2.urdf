<?xml version="1.0"?>
<!-- acrg-bench asset Vase_2; written by acrg-bench build-assets -->
<robot name="Vase_2">
  <link name="base">
    <inertial>
      <origin xyz="-0.0111 -0.0032 0.0950" rpy="0 0 0"/>
      <mass value="1.4000"/>
      <inertia ixx="0.0342" ixy="0" ixz="0" iyy="0.0337" iyz="0" izz="0.0182"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_2_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Vase_2_m0"><color rgba="0.2200 0.4700 0.4900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Vase_2_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0589 -0.0032 0.2850" rpy="0.0000 0.4784 0.0000"/>
      <geometry><mesh filename="meshes/Vase_2_v1.obj" scale="1 1 1"/></geometry>
      <material name="Vase_2_m1"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0519 -0.0032 0.2715" rpy="0.3000 -0.5000 0.0000"/>
      <geometry><box size="0.0500 0.0220 0.0040"/></geometry>
      <material name="Vase_2_m2"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0827 -0.0032 0.3309" rpy="0.3000 -0.5000 0.4000"/>
      <geometry><box size="0.0500 0.0220 0.0040"/></geometry>
      <material name="Vase_2_m3"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1135 -0.0032 0.3903" rpy="0.3000 -0.5000 0.8000"/>
      <geometry><box size="0.0500 0.0220 0.0040"/></geometry>
      <material name="Vase_2_m4"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0105 0.0634 0.3050" rpy="0.0000 0.4242 1.2566"/>
      <geometry><mesh filename="meshes/Vase_2_v5.obj" scale="1 1 1"/></geometry>
      <material name="Vase_2_m5"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0084 0.0568 0.2895" rpy="0.3000 -0.5000 1.2566"/>
      <geometry><box size="0.0500 0.0220 0.0040"/></geometry>
      <material name="Vase_2_m6"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0179 0.0861 0.3577" rpy="0.3000 -0.5000 1.6566"/>
      <geometry><box size="0.0500 0.0220 0.0040"/></geometry>
      <material name="Vase_2_m7"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0274 0.1154 0.4259" rpy="0.3000 -0.5000 2.0566"/>
      <geometry><box size="0.0500 0.0220 0.0040"/></geometry>
      <material name="Vase_2_m8"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0677 0.0380 0.2850" rpy="0.0000 0.4784 2.5133"/>
      <geometry><mesh filename="meshes/Vase_2_v9.obj" scale="1 1 1"/></geometry>
      <material name="Vase_2_m9"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0621 0.0339 0.2715" rpy="0.3000 -0.5000 2.5133"/>
      <geometry><box size="0.0500 0.0220 0.0040"/></geometry>
      <material name="Vase_2_m10"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0870 0.0520 0.3309" rpy="0.3000 -0.5000 2.9133"/>
      <geometry><box size="0.0500 0.0220 0.0040"/></geometry>
      <material name="Vase_2_m11"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1119 0.0701 0.3903" rpy="0.3000 -0.5000 3.3133"/>
      <geometry><box size="0.0500 0.0220 0.0040"/></geometry>
      <material name="Vase_2_m12"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0677 -0.0443 0.3050" rpy="0.0000 0.4242 -2.5133"/>
      <geometry><mesh filename="meshes/Vase_2_v13.obj" scale="1 1 1"/></geometry>
      <material name="Vase_2_m13"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0621 -0.0402 0.2895" rpy="0.3000 -0.5000 3.7699"/>
      <geometry><box size="0.0500 0.0220 0.0040"/></geometry>
      <material name="Vase_2_m14"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0870 -0.0583 0.3577" rpy="0.3000 -0.5000 4.1699"/>
      <geometry><box size="0.0500 0.0220 0.0040"/></geometry>
      <material name="Vase_2_m15"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1119 -0.0764 0.4259" rpy="0.3000 -0.5000 4.5699"/>
      <geometry><box size="0.0500 0.0220 0.0040"/></geometry>
      <material name="Vase_2_m16"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0105 -0.0697 0.2850" rpy="0.0000 0.4784 -1.2566"/>
      <geometry><mesh filename="meshes/Vase_2_v17.obj" scale="1 1 1"/></geometry>
      <material name="Vase_2_m17"><color rgba="0.3300 0.2100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0084 -0.0631 0.2715" rpy="0.3000 -0.5000 5.0265"/>
      <geometry><box size="0.0500 0.0220 0.0040"/></geometry>
      <material name="Vase_2_m18"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0179 -0.0924 0.3309" rpy="0.3000 -0.5000 5.4265"/>
      <geometry><box size="0.0500 0.0220 0.0040"/></geometry>
      <material name="Vase_2_m19"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0274 -0.1217 0.3903" rpy="0.3000 -0.5000 5.8265"/>
      <geometry><box size="0.0500 0.0220 0.0040"/></geometry>
      <material name="Vase_2_m20"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
  </link>
</robot>
