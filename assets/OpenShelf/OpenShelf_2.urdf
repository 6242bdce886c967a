<?xml version="1.0"?>
<!-- acrg-bench asset OpenShelf_2; written by acrg-bench build-assets -->
<robot name="OpenShelf_2">
  <link name="base">
    <inertial>
      <origin xyz="0.0000 0.0000 1.0047" rpy="0 0 0"/>
      <mass value="22.0000"/>
      <inertia ixx="5.7796" ixy="0" ixz="0" iyy="7.4479" iyz="0" izz="1.9983"/>
    </inertial>
    <visual>
      <origin xyz="-0.4400 -0.1000 0.8575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v0.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m0"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4400 -0.1000 0.8575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0130" length="1.7150"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4400 -0.1000 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v1.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m1"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4400 -0.1000 0.2790" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v2.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m2"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4400 -0.1000 0.3260" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v3.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m3"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4400 -0.1000 0.7557" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v4.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m4"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4400 -0.1000 0.8027" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v5.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m5"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4400 -0.1000 1.2323" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v6.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m6"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4400 -0.1000 1.2793" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v7.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m7"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4400 0.1000 0.8575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v8.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m8"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="-0.4400 0.1000 0.8575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0130" length="1.7150"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.4400 0.1000 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v9.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m9"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4400 0.1000 0.2790" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v10.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m10"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4400 0.1000 0.3260" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v11.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m11"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4400 0.1000 0.7557" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v12.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m12"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4400 0.1000 0.8027" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v13.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m13"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4400 0.1000 1.2323" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v14.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m14"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="-0.4400 0.1000 1.2793" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v15.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m15"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4400 -0.1000 0.8575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v16.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m16"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4400 -0.1000 0.8575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0130" length="1.7150"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4400 -0.1000 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v17.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m17"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4400 -0.1000 0.2790" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v18.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m18"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4400 -0.1000 0.3260" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v19.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m19"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4400 -0.1000 0.7557" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v20.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m20"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4400 -0.1000 0.8027" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v21.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m21"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4400 -0.1000 1.2323" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v22.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m22"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4400 -0.1000 1.2793" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v23.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m23"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4400 0.1000 0.8575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v24.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m24"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.4400 0.1000 0.8575" rpy="0.0000 0.0000 0.0000"/>
      <geometry><cylinder radius="0.0130" length="1.7150"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.4400 0.1000 0.0040" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v25.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m25"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4400 0.1000 0.2790" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v26.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m26"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4400 0.1000 0.3260" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v27.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m27"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4400 0.1000 0.7557" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v28.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m28"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4400 0.1000 0.8027" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v29.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m29"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4400 0.1000 1.2323" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v30.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m30"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.4400 0.1000 1.2793" rpy="0.0000 0.0000 0.0000"/>
      <geometry><mesh filename="meshes/OpenShelf_2_v31.obj" scale="1 1 1"/></geometry>
      <material name="OpenShelf_2_m31"><color rgba="0.1100 0.1100 0.1200 1.0000"/></material>
    </visual>
    <visual>
      <origin xyz="0.0000 0.0000 0.3025" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.3000 0.0350"/></geometry>
      <material name="OpenShelf_2_m32"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.3025" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.3000 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 0.7792" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.3000 0.0350"/></geometry>
      <material name="OpenShelf_2_m33"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 0.7792" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.3000 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 1.2558" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.3000 0.0350"/></geometry>
      <material name="OpenShelf_2_m34"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 1.2558" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.3000 0.0350"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0000 0.0000 1.7325" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.3000 0.0350"/></geometry>
      <material name="OpenShelf_2_m35"><color rgba="0.4000 0.2600 0.1600 1.0000"/></material>
    </visual>
    <collision>
      <origin xyz="0.0000 0.0000 1.7325" rpy="0.0000 0.0000 0.0000"/>
      <geometry><box size="1.0000 0.3000 0.0350"/></geometry>
    </collision>
  </link>
</robot>
