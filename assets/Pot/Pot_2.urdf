<?xml version="1.0"?>
<!-- acrg-bench asset Pot_2; written by acrg-bench build-assets -->
<robot name="Pot_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0550" rpy="0 0 0"/>
      <mass value="1.5000"/>
      <inertia ixx="0.0093" ixy="0" ixz="0" iyy="0.0127" iyz="0" izz="0.0149"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_2_body_v.obj" scale="1 1 1"/></geometry>
      <material name="Pot_2_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_2_body.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_2_rim_v.obj" scale="1 1 1"/></geometry>
      <material name="Pot_2_m1"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_2_lid_v.obj" scale="1 1 1"/></geometry>
      <material name="Pot_2_m2"><color rgba="0.6200 0.7200 0.7600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_2_lidrim_v.obj" scale="1 1 1"/></geometry>
      <material name="Pot_2_m3"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.1480" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="Pot_2_m4"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.1620" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Pot_2_v5.obj" scale="1 1 1"/></geometry>
      <material name="Pot_2_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1125 0.0000 0.0875" rpy="0.0000 -0.1107 3.1416"/>
      <geometry><box size="0.0453 0.0600 0.0140"/></geometry>
      <material name="Pot_2_m6"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1125 0.0000 0.0875" rpy="0.0000 -0.1107 0.0000"/>
      <geometry><box size="0.0453 0.0600 0.0140"/></geometry>
      <material name="Pot_2_m7"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
  </link>
</robot>
