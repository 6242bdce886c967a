<?xml version="1.0"?>
<!-- acrg-bench asset RemoteControl_0; written by acrg-bench build-assets -->
<robot name="RemoteControl_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0095" rpy="0 0 0"/>
      <mass value="0.1500"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0000" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.1900 0.0150"/></geometry>
      <material name="RemoteControl_0_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.1900 0.0150"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.1800 0.0050"/></geometry>
      <material name="RemoteControl_0_m1"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0400 0.1800 0.0050"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0125 0.0790 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_0_v2.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_0_m2"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_0_nav_v.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_0_m3"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0370 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_0_v4.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_0_m4"><color rgba="0.6850 0.6920 0.6990 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0120 -0.0050 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_0_v5.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_0_m5"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0120 -0.0170 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_0_v6.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_0_m6"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0120 -0.0290 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_0_v7.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_0_m7"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0120 -0.0410 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_0_v8.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_0_m8"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0050 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_0_v9.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_0_m9"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0170 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_0_v10.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_0_m10"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0290 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_0_v11.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_0_m11"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0410 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_0_v12.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_0_m12"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0050 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_0_v13.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_0_m13"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0170 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_0_v14.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_0_m14"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0290 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_0_v15.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_0_m15"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0410 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_0_v16.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_0_m16"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0140 0.0070 0.0215" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0220 0.0030"/></geometry>
      <material name="RemoteControl_0_m17"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0140 0.0070 0.0215" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0220 0.0030"/></geometry>
      <material name="RemoteControl_0_m18"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0150 -0.0700 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0070 0.0040 0.0020"/></geometry>
      <material name="RemoteControl_0_m19"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0050 -0.0700 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0070 0.0040 0.0020"/></geometry>
      <material name="RemoteControl_0_m20"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0050 -0.0700 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0070 0.0040 0.0020"/></geometry>
      <material name="RemoteControl_0_m21"><color rgba="0.8000 0.6400 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0150 -0.0700 0.0210" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0070 0.0040 0.0020"/></geometry>
      <material name="RemoteControl_0_m22"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
  </link>
</robot>
