<?xml version="1.0"?>
<!-- acrg-bench asset Chair_6; written by acrg-bench build-assets -->
<robot name="Chair_6">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.1223 0.5971" rpy="0 0 0"/>
      <mass value="11.0000"/>
      <inertia ixx="1.3596" ixy="0" ixz="0" iyy="1.2856" iyz="0" izz="0.9111"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.1775 0.0760" rpy="0.0000 0.0907 1.5708"/>
      <geometry><box size="0.3314 0.0360 0.0220"/></geometry>
      <material name="Chair_6_m0"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.1775 0.0760" rpy="0.0000 0.0907 1.5708"/>
      <geometry><box size="0.3314 0.0360 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.3425 0.0510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0280 0.0200 0.0200"/></geometry>
      <material name="Chair_6_m1"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.3425 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_6_v2.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m2"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.3425 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0240"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.3425 0.0250" rpy="0.0000 1.5708 1.5708"/>
      <geometry><mesh filename="meshes/Chair_6_v3.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m3"><color rgba="0.3560 0.3560 0.3630 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1569 0.0635 0.0760" rpy="0.0000 0.0907 2.8274"/>
      <geometry><box size="0.3314 0.0360 0.0220"/></geometry>
      <material name="Chair_6_m4"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1569 0.0635 0.0760" rpy="0.0000 0.0907 2.8274"/>
      <geometry><box size="0.3314 0.0360 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3138 0.1145 0.0510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0280 0.0200 0.0200"/></geometry>
      <material name="Chair_6_m5"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3138 0.1145 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_6_v6.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m6"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.3138 0.1145 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0240"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.3138 0.1145 0.0250" rpy="0.0000 1.5708 2.8274"/>
      <geometry><mesh filename="meshes/Chair_6_v7.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m7"><color rgba="0.3560 0.3560 0.3630 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0970 -0.1210 0.0760" rpy="0.0000 0.0907 -2.1991"/>
      <geometry><box size="0.3314 0.0360 0.0220"/></geometry>
      <material name="Chair_6_m8"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0970 -0.1210 0.0760" rpy="0.0000 0.0907 -2.1991"/>
      <geometry><box size="0.3314 0.0360 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1940 -0.2545 0.0510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0280 0.0200 0.0200"/></geometry>
      <material name="Chair_6_m9"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1940 -0.2545 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_6_v10.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m10"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1940 -0.2545 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0240"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1940 -0.2545 0.0250" rpy="0.0000 1.5708 4.0841"/>
      <geometry><mesh filename="meshes/Chair_6_v11.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m11"><color rgba="0.3560 0.3560 0.3630 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0970 -0.1210 0.0760" rpy="0.0000 0.0907 -0.9425"/>
      <geometry><box size="0.3314 0.0360 0.0220"/></geometry>
      <material name="Chair_6_m12"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0970 -0.1210 0.0760" rpy="0.0000 0.0907 -0.9425"/>
      <geometry><box size="0.3314 0.0360 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1940 -0.2545 0.0510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0280 0.0200 0.0200"/></geometry>
      <material name="Chair_6_m13"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1940 -0.2545 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_6_v14.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m14"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1940 -0.2545 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0240"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1940 -0.2545 0.0250" rpy="0.0000 1.5708 5.3407"/>
      <geometry><mesh filename="meshes/Chair_6_v15.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m15"><color rgba="0.3560 0.3560 0.3630 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1569 0.0635 0.0760" rpy="0.0000 0.0907 0.3142"/>
      <geometry><box size="0.3314 0.0360 0.0220"/></geometry>
      <material name="Chair_6_m16"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1569 0.0635 0.0760" rpy="0.0000 0.0907 0.3142"/>
      <geometry><box size="0.3314 0.0360 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3138 0.1145 0.0510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0280 0.0200 0.0200"/></geometry>
      <material name="Chair_6_m17"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3138 0.1145 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_6_v18.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m18"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.3138 0.1145 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0240"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.3138 0.1145 0.0250" rpy="0.0000 1.5708 6.5973"/>
      <geometry><mesh filename="meshes/Chair_6_v19.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m19"><color rgba="0.3560 0.3560 0.3630 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0125 0.0960" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_6_v20.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m20"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0125 0.0960" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0450" length="0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0125 0.2710" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_6_v21.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m21"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0125 0.2710" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0260" length="0.2800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0125 0.4110" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2400 0.2600 0.0400"/></geometry>
      <material name="Chair_6_m22"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0125 0.4560" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5200 0.5000 0.0600"/></geometry>
      <material name="Chair_6_m23"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0125 0.4560" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5200 0.5000 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0125 0.5060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5200 0.4200 0.0400"/></geometry>
      <material name="Chair_6_m24"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0125 0.5060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5200 0.4200 0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.1975 0.4860" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Chair_6_v25.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m25"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.1975 0.4860" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0400" length="0.5200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2225 0.4860" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Chair_6_v26.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m26"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.2225 0.4860" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0400" length="0.5200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2773 0.7178" rpy="0.1600 0.0000 0.0000"/>
      <geometry><box size="0.5000 0.1000 0.5000"/></geometry>
      <material name="Chair_6_m27"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2773 0.7178" rpy="0.1600 0.0000 0.0000"/>
      <geometry><box size="0.5000 0.1000 0.5000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2014 0.5510" rpy="0.1600 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.0120 0.0850"/></geometry>
      <material name="Chair_6_m28"><color rgba="0.6040 0.4544 0.3136 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2189 0.6610" rpy="0.1600 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.0120 0.0850"/></geometry>
      <material name="Chair_6_m29"><color rgba="0.6040 0.4544 0.3136 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2364 0.7710" rpy="0.1600 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.0120 0.0850"/></geometry>
      <material name="Chair_6_m30"><color rgba="0.6040 0.4544 0.3136 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2540 0.8810" rpy="0.1600 0.0000 0.0000"/>
      <geometry><box size="0.4400 0.0120 0.0850"/></geometry>
      <material name="Chair_6_m31"><color rgba="0.6040 0.4544 0.3136 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2945 0.9135" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3400 0.1000 0.0450"/></geometry>
      <material name="Chair_6_m32"><color rgba="0.4950 0.3420 0.1980 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2945 0.9135" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3400 0.1000 0.0450"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2945 0.9535" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3400 0.0300 0.0350"/></geometry>
      <material name="Chair_6_m33"><color rgba="0.4950 0.3420 0.1980 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2945 0.9535" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3400 0.0300 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.3095 0.9360" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Chair_6_v34.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m34"><color rgba="0.4950 0.3420 0.1980 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.3095 0.9360" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0350" length="0.3400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2795 0.9360" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Chair_6_v35.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m35"><color rgba="0.4950 0.3420 0.1980 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2795 0.9360" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0350" length="0.3400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2700 -0.0375 0.5810" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0350 0.1800"/></geometry>
      <material name="Chair_6_m36"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2700 -0.0275 0.6760" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0900 0.3400 0.0300"/></geometry>
      <material name="Chair_6_m37"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2700 -0.0275 0.6760" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0900 0.3400 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2700 -0.0275 0.7010" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0900 0.3000 0.0200"/></geometry>
      <material name="Chair_6_m38"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2700 -0.0275 0.7010" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0900 0.3000 0.0200"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2700 -0.1775 0.6910" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Chair_6_v39.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m39"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2700 -0.1775 0.6910" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0200" length="0.0900"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2700 0.1225 0.6910" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Chair_6_v40.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m40"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2700 0.1225 0.6910" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0200" length="0.0900"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2700 -0.0375 0.5810" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.0350 0.1800"/></geometry>
      <material name="Chair_6_m41"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2700 -0.0275 0.6760" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0900 0.3400 0.0300"/></geometry>
      <material name="Chair_6_m42"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2700 -0.0275 0.6760" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0900 0.3400 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2700 -0.0275 0.7010" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0900 0.3000 0.0200"/></geometry>
      <material name="Chair_6_m43"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2700 -0.0275 0.7010" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0900 0.3000 0.0200"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2700 -0.1775 0.6910" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Chair_6_v44.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m44"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2700 -0.1775 0.6910" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0200" length="0.0900"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2700 0.1225 0.6910" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Chair_6_v45.obj" scale="1 1 1"/></geometry>
      <material name="Chair_6_m45"><color rgba="0.5500 0.3800 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2700 0.1225 0.6910" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0200" length="0.0900"/></geometry>
    </collision>
  </link>
</robot>
