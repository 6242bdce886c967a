<?xml version="1.0"?>
<!-- acrg-bench asset HousePlant_4; written by acrg-bench build-assets -->
<robot name="HousePlant_4">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 0.2100" rpy="0 0 0"/>
      <mass value="12.0000"/>
      <inertia ixx="3.0212" ixy="0" ixz="0" iyy="3.0427" iyz="0" izz="0.8772"/>
    </inertial>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_4_pot.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_4_m0"><color rgba="0.8000 0.7900 0.7600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_4_pot.obj" scale="1 1 1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.3975" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_4_v1.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_4_m1"><color rgba="0.2500 0.1800 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.7950" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_4_v2.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_4_m2"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0600 0.0000 1.1200" rpy="0.0000 0.3000 0.0000"/>
      <geometry><mesh filename="meshes/HousePlant_4_v3.obj" scale="1 1 1"/></geometry>
      <material name="HousePlant_4_m3"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.2000 0.0034 0.6515" rpy="0.1182 -0.6846 0.0171"/>
      <geometry><box size="0.3200 0.2000 0.0080"/></geometry>
      <material name="HousePlant_4_m4"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1367 0.1441 0.7091" rpy="-0.1354 -0.5776 2.3297"/>
      <geometry><box size="0.3155 0.1972 0.0080"/></geometry>
      <material name="HousePlant_4_m5"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0063 -0.1971 0.7235" rpy="0.1877 -0.7355 4.7444"/>
      <geometry><box size="0.3110 0.1944 0.0080"/></geometry>
      <material name="HousePlant_4_m6"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0994 0.1687 0.7688" rpy="0.1017 -0.7097 7.3217"/>
      <geometry><box size="0.3066 0.1916 0.0080"/></geometry>
      <material name="HousePlant_4_m7"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1903 -0.0396 0.7974" rpy="-0.1169 -0.5160 9.6301"/>
      <geometry><box size="0.3021 0.1888 0.0080"/></geometry>
      <material name="HousePlant_4_m8"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1639 -0.1019 0.8272" rpy="-0.0880 -0.4023 12.0104"/>
      <geometry><box size="0.2976 0.1860 0.0080"/></geometry>
      <material name="HousePlant_4_m9"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0189 0.1907 0.8698" rpy="0.1792 -0.7013 14.2359"/>
      <geometry><box size="0.2931 0.1832 0.0080"/></geometry>
      <material name="HousePlant_4_m10"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0786 -0.1732 0.9022" rpy="-0.1201 -0.7133 16.8525"/>
      <geometry><box size="0.2886 0.1804 0.0080"/></geometry>
      <material name="HousePlant_4_m11"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1745 0.0720 0.9659" rpy="0.1424 -0.5490 19.2411"/>
      <geometry><box size="0.2842 0.1776 0.0080"/></geometry>
      <material name="HousePlant_4_m12"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1619 0.0943 0.9677" rpy="-0.0014 -0.6160 21.4636"/>
      <geometry><box size="0.2797 0.1748 0.0080"/></geometry>
      <material name="HousePlant_4_m13"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0965 -0.1590 1.0292" rpy="0.0894 -0.4706 24.1077"/>
      <geometry><box size="0.2752 0.1720 0.0080"/></geometry>
      <material name="HousePlant_4_m14"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0704 0.1706 1.0605" rpy="0.0258 -0.4765 26.3122"/>
      <geometry><box size="0.2707 0.1692 0.0080"/></geometry>
      <material name="HousePlant_4_m15"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1676 -0.0741 1.0897" rpy="-0.0821 -0.7045 28.6906"/>
      <geometry><box size="0.2662 0.1664 0.0080"/></geometry>
      <material name="HousePlant_4_m16"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1810 -0.0173 1.1379" rpy="0.1676 -0.6990 31.3208"/>
      <geometry><box size="0.2618 0.1636 0.0080"/></geometry>
      <material name="HousePlant_4_m17"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1044 0.1471 1.1639" rpy="0.0863 -0.4818 33.6040"/>
      <geometry><box size="0.2573 0.1608 0.0080"/></geometry>
      <material name="HousePlant_4_m18"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0261 -0.1771 1.1858" rpy="-0.1357 -0.3531 35.9818"/>
      <geometry><box size="0.2528 0.1580 0.0080"/></geometry>
      <material name="HousePlant_4_m19"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1521 0.0918 1.2186" rpy="-0.1162 -0.6721 38.2421"/>
      <geometry><box size="0.2483 0.1552 0.0080"/></geometry>
      <material name="HousePlant_4_m20"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1750 -0.0209 1.2705" rpy="-0.0922 -0.3900 40.9594"/>
      <geometry><box size="0.2438 0.1524 0.0080"/></geometry>
      <material name="HousePlant_4_m21"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1038 -0.1406 1.3080" rpy="0.0436 -0.5581 43.0474"/>
      <geometry><box size="0.2394 0.1496 0.0080"/></geometry>
      <material name="HousePlant_4_m22"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0055 0.1733 1.3575" rpy="0.1072 -0.3956 45.5851"/>
      <geometry><box size="0.2349 0.1468 0.0080"/></geometry>
      <material name="HousePlant_4_m23"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1259 -0.1172 1.3895" rpy="0.0559 -0.6552 47.8732"/>
      <geometry><box size="0.2304 0.1440 0.0080"/></geometry>
      <material name="HousePlant_4_m24"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1683 0.0277 1.4102" rpy="0.1578 -0.4154 50.4287"/>
      <geometry><box size="0.2259 0.1412 0.0080"/></geometry>
      <material name="HousePlant_4_m25"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1524 0.0735 1.4347" rpy="0.0972 -0.7042 52.9576"/>
      <geometry><box size="0.2214 0.1384 0.0080"/></geometry>
      <material name="HousePlant_4_m26"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0305 -0.1650 1.4863" rpy="0.1252 -0.7180 55.1608"/>
      <geometry><box size="0.2170 0.1356 0.0080"/></geometry>
      <material name="HousePlant_4_m27"><color rgba="0.1900 0.3700 0.1900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0672 0.1522 1.5114" rpy="0.1077 -0.5878 57.7038"/>
      <geometry><box size="0.2125 0.1328 0.0080"/></geometry>
      <material name="HousePlant_4_m28"><color rgba="0.2400 0.4500 0.2200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.1453 -0.0782 1.5429" rpy="0.0761 -0.6169 60.1841"/>
      <geometry><box size="0.2080 0.1300 0.0080"/></geometry>
      <material name="HousePlant_4_m29"><color rgba="0.3200 0.5400 0.2700 1.0000"/></material>
    </visual>
  </link>
</robot>
