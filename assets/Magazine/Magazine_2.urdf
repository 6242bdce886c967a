<?xml version="1.0"?>
<!-- acrg-bench asset Magazine_2; written by acrg-bench build-assets -->
<robot name="Magazine_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0007 0.0000 0.0129" rpy="0 0 0"/>
      <mass value="1.5000"/>
      <inertia ixx="0.0071" ixy="0" ixz="0" iyy="0.0041" iyz="0" izz="0.0110"/>
    </inertial>
    <visual>
      <origin xyz="0.0007 0.0000 0.0025" rpy="0.0000 0.0000 -0.0300"/>
      <geometry><box size="0.1700 0.2300 0.0040"/></geometry>
      <material name="Magazine_2_m0"><color rgba="0.9600 0.9600 0.9300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0007 0.0000 0.0025" rpy="0.0000 0.0000 -0.0300"/>
      <geometry><box size="0.1700 0.2300 0.0040"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0007 0.0000 0.0049" rpy="0.0000 0.0000 -0.0300"/>
      <geometry><box size="0.1710 0.2310 0.0008"/></geometry>
      <material name="Magazine_2_m1"><color rgba="0.1500 0.1900 0.3100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0002 -0.0184 0.0056" rpy="0.0000 0.0000 -0.0300"/>
      <geometry><box size="0.1360 0.1265 0.0006"/></geometry>
      <material name="Magazine_2_m2"><color rgba="0.7600 0.7000 0.6000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0032 0.0828 0.0056" rpy="0.0000 0.0000 -0.0300"/>
      <geometry><box size="0.1360 0.0276 0.0006"/></geometry>
      <material name="Magazine_2_m3"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0842 0.0025 0.0025" rpy="0.0000 0.0000 -0.0300"/>
      <geometry><box size="0.0040 0.2310 0.0050"/></geometry>
      <material name="Magazine_2_m4"><color rgba="0.1500 0.1900 0.3100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0007 0.0000 0.0077" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1700 0.2300 0.0040"/></geometry>
      <material name="Magazine_2_m5"><color rgba="0.9600 0.9600 0.9300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0007 0.0000 0.0077" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1700 0.2300 0.0040"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0007 0.0000 0.0101" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1710 0.2310 0.0008"/></geometry>
      <material name="Magazine_2_m6"><color rgba="0.8000 0.6400 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0007 -0.0184 0.0108" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1360 0.1265 0.0006"/></geometry>
      <material name="Magazine_2_m7"><color rgba="0.2600 0.3600 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0007 0.0828 0.0108" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1360 0.0276 0.0006"/></geometry>
      <material name="Magazine_2_m8"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0843 0.0000 0.0077" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.2310 0.0050"/></geometry>
      <material name="Magazine_2_m9"><color rgba="0.8000 0.6400 0.2800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0007 0.0000 0.0129" rpy="0.0000 0.0000 0.0300"/>
      <geometry><box size="0.1700 0.2300 0.0040"/></geometry>
      <material name="Magazine_2_m10"><color rgba="0.9600 0.9600 0.9300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0007 0.0000 0.0129" rpy="0.0000 0.0000 0.0300"/>
      <geometry><box size="0.1700 0.2300 0.0040"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0007 0.0000 0.0153" rpy="0.0000 0.0000 0.0300"/>
      <geometry><box size="0.1710 0.2310 0.0008"/></geometry>
      <material name="Magazine_2_m11"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0013 -0.0184 0.0160" rpy="0.0000 0.0000 0.0300"/>
      <geometry><box size="0.1360 0.1265 0.0006"/></geometry>
      <material name="Magazine_2_m12"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0017 0.0828 0.0160" rpy="0.0000 0.0000 0.0300"/>
      <geometry><box size="0.1360 0.0276 0.0006"/></geometry>
      <material name="Magazine_2_m13"><color rgba="0.6400 0.2000 0.1800 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0842 -0.0025 0.0129" rpy="0.0000 0.0000 0.0300"/>
      <geometry><box size="0.0040 0.2310 0.0050"/></geometry>
      <material name="Magazine_2_m14"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0007 0.0000 0.0181" rpy="0.0000 0.0000 -0.0300"/>
      <geometry><box size="0.1700 0.2300 0.0040"/></geometry>
      <material name="Magazine_2_m15"><color rgba="0.9600 0.9600 0.9300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0007 0.0000 0.0181" rpy="0.0000 0.0000 -0.0300"/>
      <geometry><box size="0.1700 0.2300 0.0040"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0007 0.0000 0.0205" rpy="0.0000 0.0000 -0.0300"/>
      <geometry><box size="0.1710 0.2310 0.0008"/></geometry>
      <material name="Magazine_2_m16"><color rgba="0.7800 0.5300 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0002 -0.0184 0.0212" rpy="0.0000 0.0000 -0.0300"/>
      <geometry><box size="0.1360 0.1265 0.0006"/></geometry>
      <material name="Magazine_2_m17"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0032 0.0828 0.0212" rpy="0.0000 0.0000 -0.0300"/>
      <geometry><box size="0.1360 0.0276 0.0006"/></geometry>
      <material name="Magazine_2_m18"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0842 0.0025 0.0181" rpy="0.0000 0.0000 -0.0300"/>
      <geometry><box size="0.0040 0.2310 0.0050"/></geometry>
      <material name="Magazine_2_m19"><color rgba="0.7800 0.5300 0.5300 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0007 0.0000 0.0233" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1700 0.2300 0.0040"/></geometry>
      <material name="Magazine_2_m20"><color rgba="0.9600 0.9600 0.9300 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0007 0.0000 0.0233" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1700 0.2300 0.0040"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0007 0.0000 0.0257" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1710 0.2310 0.0008"/></geometry>
      <material name="Magazine_2_m21"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0007 -0.0184 0.0264" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1360 0.1265 0.0006"/></geometry>
      <material name="Magazine_2_m22"><color rgba="0.8800 0.5000 0.1500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0007 0.0828 0.0264" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1360 0.0276 0.0006"/></geometry>
      <material name="Magazine_2_m23"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0843 0.0000 0.0233" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0040 0.2310 0.0050"/></geometry>
      <material name="Magazine_2_m24"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
  </link>
</robot>
