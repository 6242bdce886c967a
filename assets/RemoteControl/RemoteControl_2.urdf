<?xml version="1.0"?>
<!-- acrg-bench asset RemoteControl_2; written by acrg-bench build-assets -->
<robot name="RemoteControl_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0105" rpy="0 0 0"/>
      <mass value="0.1500"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0000" iyz="0" izz="0.0006"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0083" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0550 0.2100 0.0165"/></geometry>
      <material name="RemoteControl_2_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0083" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0550 0.2100 0.0165"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0192" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.2000 0.0055"/></geometry>
      <material name="RemoteControl_2_m1"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0192" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0450 0.2000 0.0055"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0138 0.0890 0.0230" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_2_v2.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_2_m2"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_2_nav_v.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_2_m3"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0470 0.0230" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_2_m4"><color rgba="0.4540 0.4540 0.4680 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0120 -0.0050 0.0230" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_2_v5.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_2_m5"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0120 -0.0170 0.0230" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_2_v6.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_2_m6"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0120 -0.0290 0.0230" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_2_v7.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_2_m7"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0120 -0.0410 0.0230" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_2_v8.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_2_m8"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0050 0.0230" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_2_v9.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_2_m9"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0170 0.0230" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_2_v10.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_2_m10"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0290 0.0230" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_2_v11.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_2_m11"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 -0.0410 0.0230" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_2_v12.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_2_m12"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0050 0.0230" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_2_v13.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_2_m13"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0170 0.0230" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_2_v14.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_2_m14"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0290 0.0230" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_2_v15.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_2_m15"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0120 -0.0410 0.0230" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/RemoteControl_2_v16.obj" scale="1 1 1"/></geometry>
      <material name="RemoteControl_2_m16"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0165 0.0170 0.0235" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0220 0.0030"/></geometry>
      <material name="RemoteControl_2_m17"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0165 0.0170 0.0235" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0080 0.0220 0.0030"/></geometry>
      <material name="RemoteControl_2_m18"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0150 -0.0800 0.0230" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0070 0.0040 0.0020"/></geometry>
      <material name="RemoteControl_2_m19"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0050 -0.0800 0.0230" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0070 0.0040 0.0020"/></geometry>
      <material name="RemoteControl_2_m20"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0050 -0.0800 0.0230" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0070 0.0040 0.0020"/></geometry>
      <material name="RemoteControl_2_m21"><color rgba="0.8000 0.6400 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0150 -0.0800 0.0230" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0070 0.0040 0.0020"/></geometry>
      <material name="RemoteControl_2_m22"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
  </link>
</robot>
