<?xml version="1.0"?>
<!-- acrg-bench asset Chair_4; written by acrg-bench build-assets -->
<robot name="Chair_4">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0462 0.4793" rpy="0 0 0"/>
      <mass value="11.0000"/>
      <inertia ixx="1.2191" ixy="0" ixz="0" iyy="1.2247" iyz="0" izz="0.7398"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.1374 0.0735" rpy="0.0000 0.0805 1.5708"/>
      <geometry><box size="0.3110 0.0360 0.0220"/></geometry>
      <material name="Chair_4_m0"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.1374 0.0735" rpy="0.0000 0.0805 1.5708"/>
      <geometry><box size="0.3110 0.0360 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2924 0.0510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0280 0.0200 0.0200"/></geometry>
      <material name="Chair_4_m1"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2924 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_4_v2.obj" scale="1 1 1"/></geometry>
      <material name="Chair_4_m2"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.2924 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0240"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2924 0.0250" rpy="0.0000 1.5708 1.5708"/>
      <geometry><mesh filename="meshes/Chair_4_v3.obj" scale="1 1 1"/></geometry>
      <material name="Chair_4_m3"><color rgba="0.4540 0.4540 0.4680 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1474 0.0303 0.0735" rpy="0.0000 0.0805 2.8274"/>
      <geometry><box size="0.3110 0.0360 0.0220"/></geometry>
      <material name="Chair_4_m4"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1474 0.0303 0.0735" rpy="0.0000 0.0805 2.8274"/>
      <geometry><box size="0.3110 0.0360 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2948 0.0782 0.0510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0280 0.0200 0.0200"/></geometry>
      <material name="Chair_4_m5"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2948 0.0782 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_4_v6.obj" scale="1 1 1"/></geometry>
      <material name="Chair_4_m6"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2948 0.0782 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0240"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2948 0.0782 0.0250" rpy="0.0000 1.5708 2.8274"/>
      <geometry><mesh filename="meshes/Chair_4_v7.obj" scale="1 1 1"/></geometry>
      <material name="Chair_4_m7"><color rgba="0.4540 0.4540 0.4680 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0911 -0.1430 0.0735" rpy="0.0000 0.0805 -2.1991"/>
      <geometry><box size="0.3110 0.0360 0.0220"/></geometry>
      <material name="Chair_4_m8"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0911 -0.1430 0.0735" rpy="0.0000 0.0805 -2.1991"/>
      <geometry><box size="0.3110 0.0360 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1822 -0.2684 0.0510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0280 0.0200 0.0200"/></geometry>
      <material name="Chair_4_m9"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1822 -0.2684 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_4_v10.obj" scale="1 1 1"/></geometry>
      <material name="Chair_4_m10"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1822 -0.2684 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0240"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1822 -0.2684 0.0250" rpy="0.0000 1.5708 4.0841"/>
      <geometry><mesh filename="meshes/Chair_4_v11.obj" scale="1 1 1"/></geometry>
      <material name="Chair_4_m11"><color rgba="0.4540 0.4540 0.4680 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0911 -0.1430 0.0735" rpy="0.0000 0.0805 -0.9425"/>
      <geometry><box size="0.3110 0.0360 0.0220"/></geometry>
      <material name="Chair_4_m12"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0911 -0.1430 0.0735" rpy="0.0000 0.0805 -0.9425"/>
      <geometry><box size="0.3110 0.0360 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1822 -0.2684 0.0510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0280 0.0200 0.0200"/></geometry>
      <material name="Chair_4_m13"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1822 -0.2684 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_4_v14.obj" scale="1 1 1"/></geometry>
      <material name="Chair_4_m14"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1822 -0.2684 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0240"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1822 -0.2684 0.0250" rpy="0.0000 1.5708 5.3407"/>
      <geometry><mesh filename="meshes/Chair_4_v15.obj" scale="1 1 1"/></geometry>
      <material name="Chair_4_m15"><color rgba="0.4540 0.4540 0.4680 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1474 0.0303 0.0735" rpy="0.0000 0.0805 0.3142"/>
      <geometry><box size="0.3110 0.0360 0.0220"/></geometry>
      <material name="Chair_4_m16"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1474 0.0303 0.0735" rpy="0.0000 0.0805 0.3142"/>
      <geometry><box size="0.3110 0.0360 0.0220"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2948 0.0782 0.0510" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0280 0.0200 0.0200"/></geometry>
      <material name="Chair_4_m17"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2948 0.0782 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_4_v18.obj" scale="1 1 1"/></geometry>
      <material name="Chair_4_m18"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2948 0.0782 0.0250" rpy="0.0000 0.0000 0.0000"/>
      <geometry><sphere radius="0.0240"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2948 0.0782 0.0250" rpy="0.0000 1.5708 6.5973"/>
      <geometry><mesh filename="meshes/Chair_4_v19.obj" scale="1 1 1"/></geometry>
      <material name="Chair_4_m19"><color rgba="0.4540 0.4540 0.4680 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0176 0.0910" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_4_v20.obj" scale="1 1 1"/></geometry>
      <material name="Chair_4_m20"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0176 0.0910" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0400" length="0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0176 0.2710" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Chair_4_v21.obj" scale="1 1 1"/></geometry>
      <material name="Chair_4_m21"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0176 0.2710" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0240" length="0.3000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0176 0.4210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2200 0.2400 0.0400"/></geometry>
      <material name="Chair_4_m22"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0076 0.4635" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4900 0.4700 0.0450"/></geometry>
      <material name="Chair_4_m23"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0076 0.4635" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4900 0.4700 0.0450"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0076 0.4985" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4900 0.4200 0.0250"/></geometry>
      <material name="Chair_4_m24"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0076 0.4985" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4900 0.4200 0.0250"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2176 0.4860" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Chair_4_v25.obj" scale="1 1 1"/></geometry>
      <material name="Chair_4_m25"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2176 0.4860" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0250" length="0.4900"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.2024 0.4860" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Chair_4_v26.obj" scale="1 1 1"/></geometry>
      <material name="Chair_4_m26"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.2024 0.4860" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0250" length="0.4900"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2175 -0.2690 0.7238" rpy="0.0000 -1.4304 -1.4913"/>
      <geometry><box size="0.4500 0.0300 0.0300"/></geometry>
      <material name="Chair_4_m27"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2175 -0.2690 0.7238" rpy="0.0000 -1.4304 -1.4913"/>
      <geometry><box size="0.4500 0.0300 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2350 -0.0676 0.6010" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.2000"/></geometry>
      <material name="Chair_4_m28"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2350 -0.0476 0.7060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.2500 0.0300"/></geometry>
      <material name="Chair_4_m29"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2175 -0.2690 0.7238" rpy="0.0000 -1.4304 -1.6503"/>
      <geometry><box size="0.4500 0.0300 0.0300"/></geometry>
      <material name="Chair_4_m30"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2175 -0.2690 0.7238" rpy="0.0000 -1.4304 -1.6503"/>
      <geometry><box size="0.4500 0.0300 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2350 -0.0676 0.6010" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.2000"/></geometry>
      <material name="Chair_4_m31"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2350 -0.0476 0.7060" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0700 0.2500 0.0300"/></geometry>
      <material name="Chair_4_m32"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.3004 0.9466" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4600 0.0300 0.0350"/></geometry>
      <material name="Chair_4_m33"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.3004 0.9466" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4600 0.0300 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2683 0.7287" rpy="0.1400 0.0000 0.0000"/>
      <geometry><box size="0.4100 0.0120 0.4000"/></geometry>
      <material name="Chair_4_m34"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2683 0.7287" rpy="0.1400 0.0000 0.0000"/>
      <geometry><box size="0.4100 0.0120 0.4000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2716 0.6010" rpy="0.1400 0.0000 0.0000"/>
      <geometry><box size="0.4200 0.0200 0.0600"/></geometry>
      <material name="Chair_4_m35"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.2176 0.4710" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0600 0.1000"/></geometry>
      <material name="Chair_4_m36"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
  </link>
</robot>
