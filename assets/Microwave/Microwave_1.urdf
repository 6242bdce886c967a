<?xml version="1.0"?>
<!-- acrg-bench asset Microwave_1; written by acrg-bench build-assets -->
<robot name="Microwave_1">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0212 0.1599" rpy="0 0 0"/>
      <mass value="12.0000"/>
      <inertia ixx="0.2746" ixy="0" ixz="0" iyy="0.3665" iyz="0" izz="0.4489"/>
    </inertial>
    <visual>
      <origin xyz="-0.2200 -0.1613 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
      <material name="Microwave_1_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2200 -0.1613 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.2200 0.1388 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
      <material name="Microwave_1_m1"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.2200 0.1388 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2200 -0.1613 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
      <material name="Microwave_1_m2"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2200 -0.1613 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.2200 0.1388 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
      <material name="Microwave_1_m3"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.2200 0.1388 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0212 0.1600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5200 0.3800 0.3000"/></geometry>
      <material name="Microwave_1_m4"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0212 0.1600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.5200 0.3800 0.3000"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0780 0.1788 0.1600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3580 0.0200 0.2880"/></geometry>
      <material name="Microwave_1_m5"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0930 0.1898 0.1600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2640 0.0030 0.2200"/></geometry>
      <material name="Microwave_1_m6"><color rgba="0.0500 0.0700 0.1100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0740 0.1987 0.1600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0180 0.0250 0.2200"/></geometry>
      <material name="Microwave_1_m7"><color rgba="0.5760 0.5840 0.6000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1820 0.1748 0.1600" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1460 0.0120 0.2880"/></geometry>
      <material name="Microwave_1_m8"><color rgba="0.6320 0.6320 0.6360 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1820 0.1818 0.2650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1260 0.0030 0.0350"/></geometry>
      <material name="Microwave_1_m9"><color rgba="0.0500 0.0700 0.1100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1633 0.1835 0.2687" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_1_m10"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1633 0.1835 0.2613" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_1_m11"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1708 0.1835 0.2725" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_1_m12"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1745 0.1835 0.2687" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_1_m13"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1708 0.1835 0.2575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_1_m14"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1670 0.1835 0.2613" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_1_m15"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1708 0.1835 0.2650" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_1_m16"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1820 0.1835 0.2613" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0021"/></geometry>
      <material name="Microwave_1_m17"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1820 0.1835 0.2687" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0021"/></geometry>
      <material name="Microwave_1_m18"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1933 0.1835 0.2725" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_1_m19"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1970 0.1835 0.2687" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_1_m20"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1970 0.1835 0.2613" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_1_m21"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1933 0.1835 0.2575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_1_m22"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1895 0.1835 0.2613" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_1_m23"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1895 0.1835 0.2687" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_1_m24"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2045 0.1835 0.2725" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_1_m25"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2083 0.1835 0.2687" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_1_m26"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2083 0.1835 0.2613" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_1_m27"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2045 0.1835 0.2575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_1_m28"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2008 0.1835 0.2613" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_1_m29"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2008 0.1835 0.2687" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_1_m30"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2185 0.1818 0.2100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_1_m31"><color rgba="0.0480 0.0480 0.0540 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2185 0.1818 0.1800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_1_m32"><color rgba="0.0480 0.0480 0.0540 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2185 0.1818 0.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_1_m33"><color rgba="0.0480 0.0480 0.0540 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.2185 0.1818 0.1200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_1_m34"><color rgba="0.0480 0.0480 0.0540 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1820 0.1818 0.2100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_1_m35"><color rgba="0.0480 0.0480 0.0540 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1820 0.1818 0.1800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_1_m36"><color rgba="0.0480 0.0480 0.0540 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1820 0.1818 0.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_1_m37"><color rgba="0.0480 0.0480 0.0540 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1820 0.1818 0.1200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_1_m38"><color rgba="0.0480 0.0480 0.0540 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1455 0.1818 0.2100" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_1_m39"><color rgba="0.0480 0.0480 0.0540 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1455 0.1818 0.1800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_1_m40"><color rgba="0.0480 0.0480 0.0540 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1455 0.1818 0.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_1_m41"><color rgba="0.0480 0.0480 0.0540 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1455 0.1818 0.1200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_1_m42"><color rgba="0.0480 0.0480 0.0540 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1820 0.1808 0.0500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1160 0.0040 0.0250"/></geometry>
      <material name="Microwave_1_m43"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
  </link>
</robot>
