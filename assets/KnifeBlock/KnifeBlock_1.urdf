<?xml version="1.0"?>
<!-- acrg-bench asset KnifeBlock_1; written by acrg-bench build-assets -->
<robot name="KnifeBlock_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.1060" rpy="0 0 0"/>
      <mass value="1.8000"/>
      <inertia ixx="0.0191" ixy="0" ixz="0" iyy="0.0183" iyz="0" izz="0.0051"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1200 0.1400 0.0160"/></geometry>
      <material name="KnifeBlock_1_m0"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1200 0.1400 0.0160"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.1180" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1000 0.1000 0.2200"/></geometry>
      <material name="KnifeBlock_1_m1"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.1180" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1000 0.1000 0.2200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0300 0.0180 0.2285" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0280 0.0060 0.0020"/></geometry>
      <material name="KnifeBlock_1_m2"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0300 0.0180 0.2780" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0196 0.0170 0.1000"/></geometry>
      <material name="KnifeBlock_1_m3"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0300 0.0180 0.2340" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0206 0.0180 0.0080"/></geometry>
      <material name="KnifeBlock_1_m4"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0300 0.0180 0.2580" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_1_v5.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_1_m5"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0300 0.0180 0.2980" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_1_v6.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_1_m6"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0180 0.2285" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0060 0.0020"/></geometry>
      <material name="KnifeBlock_1_m7"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0180 0.2780" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0210 0.0170 0.1000"/></geometry>
      <material name="KnifeBlock_1_m8"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0180 0.2340" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.0180 0.0080"/></geometry>
      <material name="KnifeBlock_1_m9"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0180 0.2580" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_1_v10.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_1_m10"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0180 0.2980" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_1_v11.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_1_m11"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0300 0.0180 0.2285" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0260 0.0060 0.0020"/></geometry>
      <material name="KnifeBlock_1_m12"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0300 0.0180 0.2780" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0182 0.0170 0.1000"/></geometry>
      <material name="KnifeBlock_1_m13"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0300 0.0180 0.2340" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0192 0.0180 0.0080"/></geometry>
      <material name="KnifeBlock_1_m14"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0300 0.0180 0.2580" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_1_v15.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_1_m15"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0300 0.0180 0.2980" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_1_v16.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_1_m16"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0250 -0.0200 0.2285" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.0060 0.0020"/></geometry>
      <material name="KnifeBlock_1_m17"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0250 -0.0200 0.2705" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0154 0.0170 0.0850"/></geometry>
      <material name="KnifeBlock_1_m18"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0250 -0.0200 0.2340" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0164 0.0180 0.0080"/></geometry>
      <material name="KnifeBlock_1_m19"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0250 -0.0200 0.2535" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_1_v20.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_1_m20"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0250 -0.0200 0.2875" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_1_v21.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_1_m21"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0200 0.2285" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0240 0.0060 0.0020"/></geometry>
      <material name="KnifeBlock_1_m22"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0200 0.2705" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0168 0.0170 0.0850"/></geometry>
      <material name="KnifeBlock_1_m23"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0200 0.2340" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0178 0.0180 0.0080"/></geometry>
      <material name="KnifeBlock_1_m24"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0200 0.2535" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_1_v25.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_1_m25"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0200 0.2875" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_1_v26.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_1_m26"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
  </link>
</robot>
