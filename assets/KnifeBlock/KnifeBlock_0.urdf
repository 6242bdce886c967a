<?xml version="1.0"?>
<!-- acrg-bench asset KnifeBlock_0; written by acrg-bench build-assets -->
<robot name="KnifeBlock_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.1107" rpy="0 0 0"/>
      <mass value="1.8000"/>
      <inertia ixx="0.0235" ixy="0" ixz="0" iyy="0.0200" iyz="0" izz="0.0086"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1300 0.2006 0.0160"/></geometry>
      <material name="KnifeBlock_0_m0"><color rgba="0.6080 0.4800 0.3360 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1300 0.2006 0.0160"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.1306" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.1100 0.0850 0.2300"/></geometry>
      <material name="KnifeBlock_0_m1"><color rgba="0.7600 0.6000 0.4200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.1306" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.1100 0.0850 0.2300"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0300 -0.0238 0.2450" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.0280 0.0060 0.0020"/></geometry>
      <material name="KnifeBlock_0_m2"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0300 -0.0413 0.2914" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.0196 0.0170 0.1000"/></geometry>
      <material name="KnifeBlock_0_m3"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0300 -0.0258 0.2502" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.0206 0.0180 0.0080"/></geometry>
      <material name="KnifeBlock_0_m4"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0300 -0.0342 0.2726" rpy="1.9308 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_0_v5.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_0_m5"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0300 -0.0483 0.3101" rpy="1.9308 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_0_v6.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_0_m6"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0238 0.2450" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0060 0.0020"/></geometry>
      <material name="KnifeBlock_0_m7"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0413 0.2914" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.0210 0.0170 0.1000"/></geometry>
      <material name="KnifeBlock_0_m8"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0258 0.2502" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.0180 0.0080"/></geometry>
      <material name="KnifeBlock_0_m9"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0342 0.2726" rpy="1.9308 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_0_v10.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_0_m10"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0483 0.3101" rpy="1.9308 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_0_v11.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_0_m11"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0300 -0.0238 0.2450" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.0260 0.0060 0.0020"/></geometry>
      <material name="KnifeBlock_0_m12"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0300 -0.0413 0.2914" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.0182 0.0170 0.1000"/></geometry>
      <material name="KnifeBlock_0_m13"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0300 -0.0258 0.2502" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.0192 0.0180 0.0080"/></geometry>
      <material name="KnifeBlock_0_m14"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0300 -0.0342 0.2726" rpy="1.9308 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_0_v15.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_0_m15"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0300 -0.0483 0.3101" rpy="1.9308 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_0_v16.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_0_m16"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0250 -0.0594 0.2317" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.0220 0.0060 0.0020"/></geometry>
      <material name="KnifeBlock_0_m17"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0250 -0.0742 0.2710" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.0154 0.0170 0.0850"/></geometry>
      <material name="KnifeBlock_0_m18"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0250 -0.0613 0.2368" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.0164 0.0180 0.0080"/></geometry>
      <material name="KnifeBlock_0_m19"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0250 -0.0682 0.2550" rpy="1.9308 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_0_v20.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_0_m20"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0250 -0.0802 0.2869" rpy="1.9308 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_0_v21.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_0_m21"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0594 0.2317" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.0240 0.0060 0.0020"/></geometry>
      <material name="KnifeBlock_0_m22"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0742 0.2710" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.0168 0.0170 0.0850"/></geometry>
      <material name="KnifeBlock_0_m23"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0613 0.2368" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.0178 0.0180 0.0080"/></geometry>
      <material name="KnifeBlock_0_m24"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0682 0.2550" rpy="1.9308 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_0_v25.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_0_m25"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0802 0.2869" rpy="1.9308 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_0_v26.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_0_m26"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0380 -0.0613 0.2309" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.0180 0.0060 0.0020"/></geometry>
      <material name="KnifeBlock_0_m27"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0380 -0.0761 0.2703" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.0126 0.0170 0.0850"/></geometry>
      <material name="KnifeBlock_0_m28"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0380 -0.0632 0.2361" rpy="0.3600 0.0000 0.0000"/>
      <geometry><box size="0.0136 0.0180 0.0080"/></geometry>
      <material name="KnifeBlock_0_m29"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0380 -0.0701 0.2543" rpy="1.9308 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_0_v30.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_0_m30"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0380 -0.0821 0.2862" rpy="1.9308 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/KnifeBlock_0_v31.obj" scale="1 1 1"/></geometry>
      <material name="KnifeBlock_0_m31"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
  </link>
</robot>
