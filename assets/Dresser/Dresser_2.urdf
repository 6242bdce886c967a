<?xml version="1.0"?>
<!-- acrg-bench asset Dresser_2; written by acrg-bench build-assets -->
<robot name="Dresser_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0085 0.4897" rpy="0 0 0"/>
      <mass value="50.0000"/>
      <inertia ixx="3.8020" ixy="0" ixz="0" iyy="10.8333" iyz="0" izz="9.3020"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.7850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Dresser_2_t0.obj" scale="1 1 1"/></geometry>
      <material name="Dresser_2_m0"><color rgba="0.8300 0.6900 0.4900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.7850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4000 0.5000 0.0300"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0090 0.4750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Dresser_2_t1.obj" scale="1 1 1"/></geometry>
      <material name="Dresser_2_m1"><color rgba="0.6640 0.5520 0.3920 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0090 0.4750" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.4000 0.4820 0.5900"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.6500 -0.2000 0.0900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Dresser_2_v2.obj" scale="1 1 1"/></geometry>
      <material name="Dresser_2_m2"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.6500 -0.2000 0.0900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0200" length="0.1800"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.6500 0.2000 0.0900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Dresser_2_v3.obj" scale="1 1 1"/></geometry>
      <material name="Dresser_2_m3"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.6500 0.2000 0.0900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0200" length="0.1800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.6500 -0.2000 0.0900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Dresser_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="Dresser_2_m4"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.6500 -0.2000 0.0900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0200" length="0.1800"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.6500 0.2000 0.0900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Dresser_2_v5.obj" scale="1 1 1"/></geometry>
      <material name="Dresser_2_m5"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.6500 0.2000 0.0900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0200" length="0.1800"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4600 0.2410 0.6213" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Dresser_2_t6.obj" scale="1 1 1"/></geometry>
      <material name="Dresser_2_m6"><color rgba="0.8300 0.6900 0.4900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4600 0.2665 0.6950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2070 0.0110 0.0110"/></geometry>
      <material name="Dresser_2_m7"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.5485 0.2555 0.6950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_2_m8"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3715 0.2555 0.6950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_2_m9"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2410 0.6213" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Dresser_2_t10.obj" scale="1 1 1"/></geometry>
      <material name="Dresser_2_m10"><color rgba="0.8300 0.6900 0.4900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2665 0.6950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2070 0.0110 0.0110"/></geometry>
      <material name="Dresser_2_m11"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0885 0.2555 0.6950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_2_m12"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0885 0.2555 0.6950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_2_m13"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4600 0.2410 0.6213" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Dresser_2_t14.obj" scale="1 1 1"/></geometry>
      <material name="Dresser_2_m14"><color rgba="0.8300 0.6900 0.4900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4600 0.2665 0.6950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2070 0.0110 0.0110"/></geometry>
      <material name="Dresser_2_m15"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3715 0.2555 0.6950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_2_m16"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.5485 0.2555 0.6950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_2_m17"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4600 0.2410 0.3338" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Dresser_2_t18.obj" scale="1 1 1"/></geometry>
      <material name="Dresser_2_m18"><color rgba="0.8300 0.6900 0.4900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4600 0.2665 0.4075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2070 0.0110 0.0110"/></geometry>
      <material name="Dresser_2_m19"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.5485 0.2555 0.4075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_2_m20"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.3715 0.2555 0.4075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_2_m21"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2410 0.3338" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Dresser_2_t22.obj" scale="1 1 1"/></geometry>
      <material name="Dresser_2_m22"><color rgba="0.8300 0.6900 0.4900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.2665 0.4075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2070 0.0110 0.0110"/></geometry>
      <material name="Dresser_2_m23"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0885 0.2555 0.4075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_2_m24"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0885 0.2555 0.4075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_2_m25"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4600 0.2410 0.3338" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Dresser_2_t26.obj" scale="1 1 1"/></geometry>
      <material name="Dresser_2_m26"><color rgba="0.8300 0.6900 0.4900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4600 0.2665 0.4075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2070 0.0110 0.0110"/></geometry>
      <material name="Dresser_2_m27"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.3715 0.2555 0.4075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_2_m28"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.5485 0.2555 0.4075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0110 0.0080"/></geometry>
      <material name="Dresser_2_m29"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
  </link>
</robot>
