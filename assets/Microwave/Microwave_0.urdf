<?xml version="1.0"?>
<!-- acrg-bench asset Microwave_0; written by acrg-bench build-assets -->
<robot name="Microwave_0">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0212 0.1549" rpy="0 0 0"/>
      <mass value="12.0000"/>
      <inertia ixx="0.2520" ixy="0" ixz="0" iyy="0.3400" iyz="0" izz="0.4120"/>
    </inertial>
    <visual>
      <origin xyz="-0.2100 -0.1512 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
      <material name="Microwave_0_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2100 -0.1512 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2100 0.1288 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
      <material name="Microwave_0_m1"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2100 0.1288 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2100 -0.1512 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
      <material name="Microwave_0_m2"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2100 -0.1512 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2100 0.1288 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
      <material name="Microwave_0_m3"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2100 0.1288 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0212 0.1550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5000 0.3600 0.2900"/></geometry>
      <material name="Microwave_0_m4"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0212 0.1550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5000 0.3600 0.2900"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0750 0.1688 0.1550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3440 0.0200 0.2780"/></geometry>
      <material name="Microwave_0_m5"><color rgba="0.9200 0.9200 0.9000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0900 0.1798 0.1550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2500 0.0030 0.2100"/></geometry>
      <material name="Microwave_0_m6"><color rgba="0.0500 0.0700 0.1100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0700 0.1887 0.1550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0180 0.0250 0.2100"/></geometry>
      <material name="Microwave_0_m7"><color rgba="0.7360 0.7360 0.7200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1750 0.1648 0.1550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1400 0.0120 0.2780"/></geometry>
      <material name="Microwave_0_m8"><color rgba="0.7820 0.7820 0.7650 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1750 0.1718 0.2550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1200 0.0030 0.0350"/></geometry>
      <material name="Microwave_0_m9"><color rgba="0.0500 0.0700 0.1100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1562 0.1735 0.2587" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_0_m10"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1562 0.1735 0.2513" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_0_m11"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1638 0.1735 0.2625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_0_m12"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1675 0.1735 0.2587" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_0_m13"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1638 0.1735 0.2475" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_0_m14"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1600 0.1735 0.2513" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_0_m15"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1638 0.1735 0.2550" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_0_m16"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1750 0.1735 0.2513" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0021"/></geometry>
      <material name="Microwave_0_m17"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1750 0.1735 0.2587" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0021"/></geometry>
      <material name="Microwave_0_m18"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1863 0.1735 0.2625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_0_m19"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1900 0.1735 0.2587" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_0_m20"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1900 0.1735 0.2513" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_0_m21"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1863 0.1735 0.2475" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_0_m22"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1825 0.1735 0.2513" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_0_m23"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1825 0.1735 0.2587" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_0_m24"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1975 0.1735 0.2625" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_0_m25"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2013 0.1735 0.2587" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_0_m26"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2013 0.1735 0.2513" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_0_m27"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1975 0.1735 0.2475" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_0_m28"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1938 0.1735 0.2513" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_0_m29"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1938 0.1735 0.2587" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_0_m30"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2100 0.1718 0.2000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_0_m31"><color rgba="0.5520 0.5520 0.5400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2100 0.1718 0.1700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_0_m32"><color rgba="0.5520 0.5520 0.5400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2100 0.1718 0.1400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_0_m33"><color rgba="0.5520 0.5520 0.5400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2100 0.1718 0.1100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_0_m34"><color rgba="0.5520 0.5520 0.5400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1750 0.1718 0.2000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_0_m35"><color rgba="0.5520 0.5520 0.5400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1750 0.1718 0.1700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_0_m36"><color rgba="0.5520 0.5520 0.5400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1750 0.1718 0.1400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_0_m37"><color rgba="0.5520 0.5520 0.5400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1750 0.1718 0.1100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_0_m38"><color rgba="0.5520 0.5520 0.5400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1400 0.1718 0.2000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_0_m39"><color rgba="0.5520 0.5520 0.5400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1400 0.1718 0.1700" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_0_m40"><color rgba="0.5520 0.5520 0.5400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1400 0.1718 0.1400" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_0_m41"><color rgba="0.5520 0.5520 0.5400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1400 0.1718 0.1100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_0_m42"><color rgba="0.5520 0.5520 0.5400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1750 0.1708 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1100 0.0040 0.0250"/></geometry>
      <material name="Microwave_0_m43"><color rgba="0.3600 0.5000 0.3600 1.0000"/></material>
    </visual>
  </link>
</robot>
