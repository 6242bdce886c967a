<?xml version="1.0"?>
<!-- acrg-bench asset Sofa_2; written by acrg-bench build-assets -->
<robot name="Sofa_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.1041 0.3597" rpy="0 0 0"/>
      <mass value="60.0000"/>
      <inertia ixx="8.5625" ixy="0" ixz="0" iyy="30.5000" iyz="0" izz="30.9625"/>
    </inertial>
    <visual>
      <origin xyz="-1.0800 -0.4050 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0600"/></geometry>
      <material name="Sofa_2_m0"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-1.0800 -0.4050 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="-1.0800 0.4050 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0600"/></geometry>
      <material name="Sofa_2_m1"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-1.0800 0.4050 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="1.0800 -0.4050 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0600"/></geometry>
      <material name="Sofa_2_m2"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="1.0800 -0.4050 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="1.0800 0.4050 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0600"/></geometry>
      <material name="Sofa_2_m3"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="1.0800 0.4050 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.0450 0.0600"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0100 0.1850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_2_t4.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_2_m4"><color rgba="0.3230 0.4080 0.3230 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0100 0.1850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.8600 0.9300 0.2500"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.3950 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_2_t5.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_2_m5"><color rgba="0.3230 0.4080 0.3230 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.3950 0.4800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="2.3000 0.1600 0.8400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-1.0400 0.0000 0.2900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_2_t6.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_2_m6"><color rgba="0.3230 0.4080 0.3230 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-1.0400 0.0000 0.2900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2200 0.9500 0.4600"/></geometry>
    </collision>
    <visual>
      <origin xyz="-1.0400 0.0000 0.5200" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_2_t7.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_2_m7"><color rgba="0.3230 0.4080 0.3230 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-1.0400 0.0000 0.5200" rpy="1.5708 0.0000 0.0000"/>
      <geometry><cylinder radius="0.1100" length="0.9500"/></geometry>
    </collision>
    <visual>
      <origin xyz="1.0400 0.0000 0.2900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_2_t8.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_2_m8"><color rgba="0.3230 0.4080 0.3230 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="1.0400 0.0000 0.2900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2200 0.9500 0.4600"/></geometry>
    </collision>
    <visual>
      <origin xyz="1.0400 0.0000 0.5200" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_2_t9.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_2_m9"><color rgba="0.3230 0.4080 0.3230 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="1.0400 0.0000 0.5200" rpy="1.5708 0.0000 0.0000"/>
      <geometry><cylinder radius="0.1100" length="0.9500"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.6200 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_2_t10.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_2_m10"><color rgba="0.4104 0.5184 0.4104 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.6200 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6120 0.7900 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.6200 -0.2300 0.6500" rpy="0.0800 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_2_t11.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_2_m11"><color rgba="0.4104 0.5184 0.4104 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.6200 -0.2300 0.6500" rpy="0.0800 0.0000 0.0000"/>
      <geometry><box size="0.6120 0.1700 0.4000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_2_t12.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_2_m12"><color rgba="0.4104 0.5184 0.4104 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6120 0.7900 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.2300 0.6500" rpy="0.0800 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_2_t13.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_2_m13"><color rgba="0.4104 0.5184 0.4104 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.2300 0.6500" rpy="0.0800 0.0000 0.0000"/>
      <geometry><box size="0.6120 0.1700 0.4000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.6200 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_2_t14.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_2_m14"><color rgba="0.4104 0.5184 0.4104 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.6200 0.0800 0.3800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.6120 0.7900 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.6200 -0.2300 0.6500" rpy="0.0800 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Sofa_2_t15.obj" scale="1 1 1"/></geometry>
      <material name="Sofa_2_m15"><color rgba="0.4104 0.5184 0.4104 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.6200 -0.2300 0.6500" rpy="0.0800 0.0000 0.0000"/>
      <geometry><box size="0.6120 0.1700 0.4000"/></geometry>
    </collision>
  </link>
</robot>
