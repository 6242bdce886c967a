<?xml version="1.0"?>
<!-- acrg-bench asset Microwave_2; written by acrg-bench build-assets -->
<robot name="Microwave_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 -0.0212 0.1449" rpy="0 0 0"/>
      <mass value="12.0000"/>
      <inertia ixx="0.2247" ixy="0" ixz="0" iyy="0.2900" iyz="0" izz="0.3579"/>
    </inertial>
    <visual>
      <origin xyz="-0.1900 -0.1412 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
      <material name="Microwave_2_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1900 -0.1412 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.1900 0.1188 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
      <material name="Microwave_2_m1"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.1900 0.1188 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1900 -0.1412 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
      <material name="Microwave_2_m2"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1900 -0.1412 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1900 0.1188 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
      <material name="Microwave_2_m3"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.1900 0.1188 0.0050" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0300 0.0300 0.0100"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 -0.0212 0.1450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4600 0.3400 0.2700"/></geometry>
      <material name="Microwave_2_m4"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 -0.0212 0.1450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.4600 0.3400 0.2700"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0690 0.1588 0.1450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.3160 0.0200 0.2580"/></geometry>
      <material name="Microwave_2_m5"><color rgba="0.4500 0.4700 0.5000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0840 0.1698 0.1450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2220 0.0030 0.1900"/></geometry>
      <material name="Microwave_2_m6"><color rgba="0.0500 0.0700 0.1100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0620 0.1787 0.1450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0180 0.0250 0.1900"/></geometry>
      <material name="Microwave_2_m7"><color rgba="0.3600 0.3760 0.4000 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1610 0.1547 0.1450" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1280 0.0120 0.2580"/></geometry>
      <material name="Microwave_2_m8"><color rgba="0.6120 0.6205 0.6375 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1610 0.1618 0.2350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1080 0.0030 0.0350"/></geometry>
      <material name="Microwave_2_m9"><color rgba="0.0500 0.0700 0.1100 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1423 0.1635 0.2388" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_2_m10"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1423 0.1635 0.2313" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_2_m11"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1498 0.1635 0.2425" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_2_m12"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1535 0.1635 0.2388" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_2_m13"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1498 0.1635 0.2275" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_2_m14"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1460 0.1635 0.2313" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_2_m15"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1498 0.1635 0.2350" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_2_m16"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1610 0.1635 0.2313" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0021"/></geometry>
      <material name="Microwave_2_m17"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1610 0.1635 0.2388" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0021"/></geometry>
      <material name="Microwave_2_m18"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1723 0.1635 0.2425" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_2_m19"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1760 0.1635 0.2388" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_2_m20"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1760 0.1635 0.2313" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_2_m21"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1723 0.1635 0.2275" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_2_m22"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1685 0.1635 0.2313" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_2_m23"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1685 0.1635 0.2388" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_2_m24"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1835 0.1635 0.2425" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_2_m25"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1873 0.1635 0.2388" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_2_m26"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1873 0.1635 0.2313" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_2_m27"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1835 0.1635 0.2275" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0075 0.0010 0.0021"/></geometry>
      <material name="Microwave_2_m28"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1798 0.1635 0.2313" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_2_m29"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1798 0.1635 0.2388" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0021 0.0010 0.0075"/></geometry>
      <material name="Microwave_2_m30"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1930 0.1618 0.1800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_2_m31"><color rgba="0.4320 0.4380 0.4500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1930 0.1618 0.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_2_m32"><color rgba="0.4320 0.4380 0.4500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1930 0.1618 0.1200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_2_m33"><color rgba="0.4320 0.4380 0.4500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1930 0.1618 0.0900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_2_m34"><color rgba="0.4320 0.4380 0.4500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1610 0.1618 0.1800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_2_m35"><color rgba="0.4320 0.4380 0.4500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1610 0.1618 0.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_2_m36"><color rgba="0.4320 0.4380 0.4500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1610 0.1618 0.1200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_2_m37"><color rgba="0.4320 0.4380 0.4500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1610 0.1618 0.0900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_2_m38"><color rgba="0.4320 0.4380 0.4500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1290 0.1618 0.1800" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_2_m39"><color rgba="0.4320 0.4380 0.4500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1290 0.1618 0.1500" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_2_m40"><color rgba="0.4320 0.4380 0.4500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1290 0.1618 0.1200" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_2_m41"><color rgba="0.4320 0.4380 0.4500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1290 0.1618 0.0900" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0200 0.0040 0.0140"/></geometry>
      <material name="Microwave_2_m42"><color rgba="0.4320 0.4380 0.4500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1610 0.1668 0.0600" rpy="1.5708 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/Microwave_2_v43.obj" scale="1 1 1"/></geometry>
      <material name="Microwave_2_m43"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
  </link>
</robot>
