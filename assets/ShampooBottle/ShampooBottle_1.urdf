<?xml version="1.0"?>
<!-- acrg-bench asset ShampooBottle_1; written by acrg-bench build-assets -->
<robot name="ShampooBottle_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.1046" rpy="0 0 0"/>
      <mass value="0.4500"/>
      <inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0019" iyz="0" izz="0.0004"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ShampooBottle_1_cap_v.obj" scale="1 1 1"/></geometry>
      <material name="ShampooBottle_1_m0"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ShampooBottle_1_cap.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ShampooBottle_1_bottle_v.obj" scale="1 1 1"/></geometry>
      <material name="ShampooBottle_1_m1"><color rgba="0.8800 0.5000 0.1500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ShampooBottle_1_bottle.obj" scale="1 1 1"/></geometry>
    </collision>
  </link>
</robot>
