<?xml version="1.0"?>
<!-- scenebench scene c (rooms-v0, seed 1202, hash e7ecab0ff94404a2) -->
<robot name="scene_c">
  <material name="wall"><color rgba="0.55 0.55 0.6 1"/></material>
  <material name="box"><color rgba="0.8 0.55 0.3 1"/></material>
  <material name="cylinder"><color rgba="0.3 0.55 0.8 1"/></material>
  <material name="post"><color rgba="0.85 0.2 0.2 1"/></material>
  <material name="polygon"><color rgba="0.4 0.7 0.4 1"/></material>
  <link name="obstacles">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
    <visual name="wall_000"><origin xyz="5 0.05 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_000"><origin xyz="5 0.05 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry></collision>
    <visual name="wall_001"><origin xyz="5 9.95 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_001"><origin xyz="5 9.95 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry></collision>
    <visual name="wall_002"><origin xyz="0.05 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_002"><origin xyz="0.05 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry></collision>
    <visual name="wall_003"><origin xyz="9.95 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_003"><origin xyz="9.95 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry></collision>
    <visual name="wall_004"><origin xyz="4.332815 0.30386 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.40772 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.332815 0.30386 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.40772 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.332815 3.08946 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.36348 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.332815 3.08946 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.36348 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="4.332815 5.277573 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.012747 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="4.332815 5.277573 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.012747 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="4.332815 8.291973 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.216054 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="4.332815 8.291973 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.216054 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="1.472534 4.7712 0.25" rpy="0 0 0"/><geometry><box size="2.745069 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="1.472534 4.7712 0.25" rpy="0 0 0"/><geometry><box size="2.745069 0.1 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="4.038942 4.7712 0.25" rpy="0 0 0"/><geometry><box size="0.587747 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="4.038942 4.7712 0.25" rpy="0 0 0"/><geometry><box size="0.587747 0.1 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="5.150884 4.7712 0.25" rpy="0 0 0"/><geometry><box size="1.636138 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="5.150884 4.7712 0.25" rpy="0 0 0"/><geometry><box size="1.636138 0.1 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="8.384477 4.7712 0.25" rpy="0 0 0"/><geometry><box size="3.031047 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="8.384477 4.7712 0.25" rpy="0 0 0"/><geometry><box size="3.031047 0.1 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="8.945425 8.192929 0.25" rpy="0 0 0"/><geometry><box size="0.330171 0.456111 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="8.945425 8.192929 0.25" rpy="0 0 0"/><geometry><box size="0.330171 0.456111 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="3.222176 2.861416 0.25" rpy="0 0 0"/><geometry><box size="0.366096 0.379931 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="3.222176 2.861416 0.25" rpy="0 0 0"/><geometry><box size="0.366096 0.379931 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="8.327886 6.88528 0.25" rpy="0 0 0"/><geometry><box size="0.33512 0.32338 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="8.327886 6.88528 0.25" rpy="0 0 0"/><geometry><box size="0.33512 0.32338 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="8.119981 5.814768 0.25" rpy="0 0 0"/><geometry><box size="0.456904 0.647727 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="8.119981 5.814768 0.25" rpy="0 0 0"/><geometry><box size="0.456904 0.647727 0.5"/></geometry></collision>
  </link>
</robot>
