<?xml version="1.0"?>
<!-- acrg-bench asset WallShelf_0; written by acrg-bench build-assets -->
<robot name="WallShelf_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0003 0.0200" rpy="0 0 0"/>
      <mass value="3.7040"/>
      <inertia ixx="0.0155" ixy="0" ixz="0" iyy="0.1980" iyz="0" izz="0.2126"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 -0.0003 0.0200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.2200 0.0400"/></geometry>
      <material name="WallShelf_0_m0"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0003 0.0200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8000 0.2200 0.0400"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.1098 0.0200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.7960 0.0010 0.0320"/></geometry>
      <material name="WallShelf_0_m1"><color rgba="0.6120 0.4590 0.2890 1.0000"/></material>
    </visual>
  </link>
</robot>
