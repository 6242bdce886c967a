<?xml version="1.0"?>
<!-- acrg-bench asset ToothbrushCup_2; written by acrg-bench build-assets -->
<robot name="ToothbrushCup_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.0550" rpy="0 0 0"/>
      <mass value="0.5000"/>
      <inertia ixx="0.0034" ixy="0" ixz="0" iyy="0.0036" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToothbrushCup_2_holder_v.obj" scale="1 1 1"/></geometry>
      <material name="ToothbrushCup_2_m0"><color rgba="0.2000 0.2000 0.2200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToothbrushCup_2_holder.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0250 0.0000 0.1110" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToothbrushCup_2_v1.obj" scale="1 1 1"/></geometry>
      <material name="ToothbrushCup_2_m1"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0250 -0.0057 0.1848" rpy="0.0000 -1.5108 -1.5700"/>
      <geometry><box size="0.1900 0.0120 0.0070"/></geometry>
      <material name="ToothbrushCup_2_m2"><color rgba="0.2200 0.4700 0.4900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0194 -0.0124 0.2597" rpy="0.0000 0.0600 -1.5700"/>
      <geometry><box size="0.0100 0.0110 0.0250"/></geometry>
      <material name="ToothbrushCup_2_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.1110" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToothbrushCup_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="ToothbrushCup_2_m4"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0057 0.0000 0.1848" rpy="0.0000 -1.5108 0.0000"/>
      <geometry><box size="0.1900 0.0120 0.0070"/></geometry>
      <material name="ToothbrushCup_2_m5"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0124 0.0056 0.2597" rpy="0.0000 0.0600 0.0000"/>
      <geometry><box size="0.0100 0.0110 0.0250"/></geometry>
      <material name="ToothbrushCup_2_m6"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0250 0.0000 0.1110" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/ToothbrushCup_2_v7.obj" scale="1 1 1"/></geometry>
      <material name="ToothbrushCup_2_m7"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0250 0.0057 0.1848" rpy="0.0000 -1.5108 1.5700"/>
      <geometry><box size="0.1900 0.0120 0.0070"/></geometry>
      <material name="ToothbrushCup_2_m8"><color rgba="0.8800 0.5000 0.1500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0194 0.0124 0.2597" rpy="0.0000 0.0600 1.5700"/>
      <geometry><box size="0.0100 0.0110 0.0250"/></geometry>
      <material name="ToothbrushCup_2_m9"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
  </link>
</robot>
