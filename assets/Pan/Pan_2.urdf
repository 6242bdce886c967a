<?xml version="1.0"?>
<!-- acrg-bench asset Pan_2; written by acrg-bench build-assets -->
<robot name="Pan_2">
  <link name="base">
    <inertial>
      <origin xyz="-0.0728 0.0000 0.0200" rpy="0 0 0"/>
      <mass value="1.0000"/>
      <inertia ixx="0.0050" ixy="0" ixz="0" iyy="0.0175" iyz="0" izz="0.0221"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_2_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Pan_2_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_2_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0728 0.0000 0.0046" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_2_v1.obj" scale="1 1 1"/></geometry>
      <material name="Pan_2_m1"><color rgba="0.2180 0.2180 0.2265 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0672 0.0000 0.0330" rpy="0.0000 -0.1651 0.0000"/>
      <geometry><box size="0.0608 0.0180 0.0080"/></geometry>
      <material name="Pan_2_m2"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0352 -0.0060 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_2_v3.obj" scale="1 1 1"/></geometry>
      <material name="Pan_2_m3"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0352 0.0060 0.0300" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="Pan_2_m4"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1597 0.0000 0.0415" rpy="0.0000 -0.0666 0.0000"/>
      <geometry><box size="0.1353 0.0260 0.0160"/></geometry>
      <material name="Pan_2_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pan_2_hole_v.obj" scale="1 1 1"/></geometry>
      <material name="Pan_2_m6"><color rgba="0.0400 0.0400 0.0450 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2053 0.0000 0.0340" rpy="0.0000 0.0000 3.1416"/>
      <geometry><box size="0.0450 0.0400 0.0100"/></geometry>
      <material name="Pan_2_m7"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
  </link>
</robot>
