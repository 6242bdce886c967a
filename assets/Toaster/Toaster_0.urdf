<?xml version="1.0"?>
<!-- acrg-bench asset Toaster_0; written by acrg-bench build-assets -->
<robot name="Toaster_0">
  <link name="base">
    <inertial>
      <origin xyz="-0.0113 -0.0042 0.1021" rpy="0 0 0"/>
      <mass value="1.5000"/>
      <inertia ixx="0.0085" ixy="0" ixz="0" iyy="0.0159" iyz="0" izz="0.0152"/>
    </inertial>
    <visual>
      <origin xyz="-0.0113 -0.0042 0.0075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2780 0.1680 0.0150"/></geometry>
      <material name="Toaster_0_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0113 -0.0042 0.0075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2780 0.1680 0.0150"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0113 -0.0042 0.0850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2700 0.1600 0.1400"/></geometry>
      <material name="Toaster_0_m1"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0113 -0.0042 0.0850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2700 0.1600 0.1400"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0113 -0.0042 0.1725" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2700 0.0900 0.0350"/></geometry>
      <material name="Toaster_0_m2"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0113 -0.0042 0.1725" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2700 0.0900 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0113 -0.0492 0.1550" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Toaster_0_v3.obj" scale="1 1 1"/></geometry>
      <material name="Toaster_0_m3"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0113 -0.0492 0.1550" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0350" length="0.2700"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0113 0.0408 0.1550" rpy="0.0000 1.5708 0.0000"/>
      <geometry><mesh filename="meshes/Toaster_0_v4.obj" scale="1 1 1"/></geometry>
      <material name="Toaster_0_m4"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0113 0.0408 0.1550" rpy="0.0000 1.5708 0.0000"/>
      <geometry><cylinder radius="0.0350" length="0.2700"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0113 -0.0362 0.1905" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1674 0.0220 0.0020"/></geometry>
      <material name="Toaster_0_m5"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0113 -0.0362 0.1900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1782 0.0300 0.0010"/></geometry>
      <material name="Toaster_0_m6"><color rgba="0.5760 0.5840 0.6000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0113 0.0278 0.1905" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1674 0.0220 0.0020"/></geometry>
      <material name="Toaster_0_m7"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0113 0.0278 0.1900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1782 0.0300 0.0010"/></geometry>
      <material name="Toaster_0_m8"><color rgba="0.5760 0.5840 0.6000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1258 -0.0042 0.1045" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.0120 0.1045"/></geometry>
      <material name="Toaster_0_m9"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1378 -0.0042 0.1178" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0250 0.0300 0.0140"/></geometry>
      <material name="Toaster_0_m10"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0923 0.0808 0.0665" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Toaster_0_v11.obj" scale="1 1 1"/></geometry>
      <material name="Toaster_0_m11"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0923 0.0867 0.0725" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.0030 0.0100"/></geometry>
      <material name="Toaster_0_m12"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
  </link>
</robot>
