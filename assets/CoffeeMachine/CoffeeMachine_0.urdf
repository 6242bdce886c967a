<?xml version="1.0"?>
<!-- acrg-bench asset CoffeeMachine_0; written by acrg-bench build-assets -->
<robot name="CoffeeMachine_0">
  <link name="base">
    <inertial>
      <origin xyz="-0.0175 -0.0514 0.2041" rpy="0 0 0"/>
      <mass value="3.0000"/>
      <inertia ixx="0.0634" ixy="0" ixz="0" iyy="0.0550" iyz="0" izz="0.0462"/>
    </inertial>
    <visual>
      <origin xyz="-0.0175 -0.0053 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2400 0.3200 0.0350"/></geometry>
      <material name="CoffeeMachine_0_m0"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0175 -0.0053 0.0175" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2400 0.3200 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0175 -0.0953 0.2075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2400 0.1400 0.3450"/></geometry>
      <material name="CoffeeMachine_0_m1"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0175 -0.0953 0.2075" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2400 0.1400 0.3450"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0175 0.0597 0.3375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2400 0.1700 0.0850"/></geometry>
      <material name="CoffeeMachine_0_m2"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.0175 0.0597 0.3375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2400 0.1700 0.0850"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.0175 0.1447 0.3375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.2300 0.0040 0.0200"/></geometry>
      <material name="CoffeeMachine_0_m3"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0175 0.0647 0.0410" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1920 0.1500 0.0120"/></geometry>
      <material name="CoffeeMachine_0_m4"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0175 0.0047 0.0480" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1824 0.0060 0.0020"/></geometry>
      <material name="CoffeeMachine_0_m5"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0175 0.0347 0.0480" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1824 0.0060 0.0020"/></geometry>
      <material name="CoffeeMachine_0_m6"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0175 0.0647 0.0480" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1824 0.0060 0.0020"/></geometry>
      <material name="CoffeeMachine_0_m7"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0175 0.0947 0.0480" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1824 0.0060 0.0020"/></geometry>
      <material name="CoffeeMachine_0_m8"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0175 0.1247 0.0480" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.1824 0.0060 0.0020"/></geometry>
      <material name="CoffeeMachine_0_m9"><color rgba="0.5500 0.5600 0.5700 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CoffeeMachine_0_carafe_v.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeMachine_0_m10"><color rgba="0.6200 0.7200 0.7600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0175 0.0697 0.1670" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CoffeeMachine_0_v11.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeMachine_0_m11"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0175 0.1447 0.1250" rpy="0.0000 1.2120 1.5708"/>
      <geometry><box size="0.0854 0.0180 0.0120"/></geometry>
      <material name="CoffeeMachine_0_m12"><color rgba="0.0800 0.0800 0.0900 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/CoffeeMachine_0_basket_v.obj" scale="1 1 1"/></geometry>
      <material name="CoffeeMachine_0_m13"><color rgba="0.2200 0.2200 0.2400 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.1075 -0.0953 0.1850" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0600 0.0200 0.2000"/></geometry>
      <material name="CoffeeMachine_0_m14"><color rgba="0.6200 0.7200 0.7600 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0775 0.1467 0.3375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0160 0.0040 0.0112"/></geometry>
      <material name="CoffeeMachine_0_m15"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0475 0.1467 0.3375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0160 0.0040 0.0112"/></geometry>
      <material name="CoffeeMachine_0_m16"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0425 0.1467 0.3375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0160 0.0040 0.0112"/></geometry>
      <material name="CoffeeMachine_0_m17"><color rgba="0.7200 0.7300 0.7500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0083 0.1457 0.3445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0070 0.0010 0.0020"/></geometry>
      <material name="CoffeeMachine_0_m18"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0048 0.1457 0.3410" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.0010 0.0070"/></geometry>
      <material name="CoffeeMachine_0_m19"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0048 0.1457 0.3340" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.0010 0.0070"/></geometry>
      <material name="CoffeeMachine_0_m20"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0083 0.1457 0.3305" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0070 0.0010 0.0020"/></geometry>
      <material name="CoffeeMachine_0_m21"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0118 0.1457 0.3340" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.0010 0.0070"/></geometry>
      <material name="CoffeeMachine_0_m22"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0118 0.1457 0.3410" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.0010 0.0070"/></geometry>
      <material name="CoffeeMachine_0_m23"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0083 0.1457 0.3375" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0070 0.0010 0.0020"/></geometry>
      <material name="CoffeeMachine_0_m24"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0023 0.1457 0.3340" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.0010 0.0020"/></geometry>
      <material name="CoffeeMachine_0_m25"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0023 0.1457 0.3410" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.0010 0.0020"/></geometry>
      <material name="CoffeeMachine_0_m26"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0128 0.1457 0.3445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0070 0.0010 0.0020"/></geometry>
      <material name="CoffeeMachine_0_m27"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0163 0.1457 0.3410" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.0010 0.0070"/></geometry>
      <material name="CoffeeMachine_0_m28"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0163 0.1457 0.3340" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.0010 0.0070"/></geometry>
      <material name="CoffeeMachine_0_m29"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0128 0.1457 0.3305" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0070 0.0010 0.0020"/></geometry>
      <material name="CoffeeMachine_0_m30"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0093 0.1457 0.3340" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.0010 0.0070"/></geometry>
      <material name="CoffeeMachine_0_m31"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0093 0.1457 0.3410" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.0010 0.0070"/></geometry>
      <material name="CoffeeMachine_0_m32"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0232 0.1457 0.3445" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0070 0.0010 0.0020"/></geometry>
      <material name="CoffeeMachine_0_m33"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0268 0.1457 0.3410" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.0010 0.0070"/></geometry>
      <material name="CoffeeMachine_0_m34"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0268 0.1457 0.3340" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.0010 0.0070"/></geometry>
      <material name="CoffeeMachine_0_m35"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0232 0.1457 0.3305" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0070 0.0010 0.0020"/></geometry>
      <material name="CoffeeMachine_0_m36"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0198 0.1457 0.3340" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.0010 0.0070"/></geometry>
      <material name="CoffeeMachine_0_m37"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.0198 0.1457 0.3410" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="0.0020 0.0010 0.0070"/></geometry>
      <material name="CoffeeMachine_0_m38"><color rgba="0.3500 0.9500 0.5500 1.0000"/></material>
    </visual>
  </link>
</robot>
