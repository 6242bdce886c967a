<?xml version="1.0"?>
<!-- acrg-bench asset CoffeeTable_0; written by acrg-bench build-assets -->
<robot name="CoffeeTable_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.3013" rpy="0 0 0"/>
      <mass value="20.0000"/>
      <inertia ixx="0.7982" ixy="0" ixz="0" iyy="1.9607" iyz="0" izz="2.1708"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.4025" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CoffeeTable_0_t0.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeTable_0_m0"><color rgba="0.7200 0.5400 0.3400 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.4025" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.5500 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4500 -0.2250 0.1925" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0500 0.3850"/></geometry>
      <material name="CoffeeTable_0_m1"><color rgba="0.6120 0.4590 0.2890 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4500 -0.2250 0.1925" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0500 0.3850"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4500 0.2250 0.1925" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0500 0.3850"/></geometry>
      <material name="CoffeeTable_0_m2"><color rgba="0.6120 0.4590 0.2890 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4500 0.2250 0.1925" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0500 0.3850"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4500 -0.2250 0.1925" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0500 0.3850"/></geometry>
      <material name="CoffeeTable_0_m3"><color rgba="0.6120 0.4590 0.2890 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4500 -0.2250 0.1925" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0500 0.3850"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4500 0.2250 0.1925" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0500 0.3850"/></geometry>
      <material name="CoffeeTable_0_m4"><color rgba="0.6120 0.4590 0.2890 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4500 0.2250 0.1925" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0500 0.0500 0.3850"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.1100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CoffeeTable_0_t5.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeTable_0_m5"><color rgba="0.6624 0.4968 0.3128 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.1100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.8500 0.4700 0.0200"/></geometry>
    </collision>
  </link>
</robot>
