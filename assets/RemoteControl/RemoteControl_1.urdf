<?xml version="1.0"?>
<!-- acrg-bench asset RemoteControl_1; written by acrg-bench build-assets -->
<robot name="RemoteControl_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0085" rpy="0 0 0"/>
      <mass value="0.1500"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0000" iyz="0" izz="0.0004"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0067" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.1700 0.0135"/></geometry>
      <material name="RemoteControl_1_m0"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0067" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.1700 0.0135"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0158" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.1600 0.0045"/></geometry>
      <material name="RemoteControl_1_m1"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0158" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0350 0.1600 0.0045"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0112 0.0690 0.0190" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_1_v2.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_1_m2"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_1_nav_v.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_1_m3"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0270 0.0190" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_1_v4.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_1_m4"><color rgba="0.3560 0.3560 0.3630 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0120 -0.0050 0.0190" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_1_v5.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_1_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0120 -0.0170 0.0190" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_1_v6.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_1_m6"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0120 -0.0290 0.0190" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_1_v7.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_1_m7"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0120 -0.0410 0.0190" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_1_v8.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_1_m8"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0050 0.0190" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_1_v9.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_1_m9"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0170 0.0190" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_1_v10.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_1_m10"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0290 0.0190" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_1_v11.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_1_m11"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0410 0.0190" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_1_v12.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_1_m12"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0050 0.0190" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_1_v13.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_1_m13"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0170 0.0190" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_1_v14.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_1_m14"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0290 0.0190" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_1_v15.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_1_m15"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0410 0.0190" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_1_v16.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_1_m16"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0115 -0.0030 0.0195" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0220 0.0030"/></geometry>
      <material name="RemoteControl_1_m17"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0115 -0.0030 0.0195" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0220 0.0030"/></geometry>
      <material name="RemoteControl_1_m18"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
  </link>
</robot>
