<?xml version="1.0"?>
<!-- scenebench scene train-060 (corridors-v0, seed 60, hash 7e8468bb86b541a2) -->
<robot name="scene_train-060">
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
    <visual name="box_004"><origin xyz="1.29982 2.553502 0.25" rpy="0 0 0"/><geometry><box size="1.069927 3.435386 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.29982 2.553502 0.25" rpy="0 0 0"/><geometry><box size="1.069927 3.435386 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.29982 5.458569 0.25" rpy="0 0 0"/><geometry><box size="1.069927 1.166499 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.29982 5.458569 0.25" rpy="0 0 0"/><geometry><box size="1.069927 1.166499 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="4.430882 2.19966 0.25" rpy="0 0 0"/><geometry><box size="3.981337 2.780806 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="4.430882 2.19966 0.25" rpy="0 0 0"/><geometry><box size="3.981337 2.780806 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="4.430882 5.92214 0.25" rpy="0 0 0"/><geometry><box size="3.981337 3.064452 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="4.430882 5.92214 0.25" rpy="0 0 0"/><geometry><box size="3.981337 3.064452 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.430882 8.670174 0.25" rpy="0 0 0"/><geometry><box size="3.981337 0.866355 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.430882 8.670174 0.25" rpy="0 0 0"/><geometry><box size="3.981337 0.866355 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.067198 1.811633 0.25" rpy="0 0 0"/><geometry><box size="2.069407 2.192677 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.067198 1.811633 0.25" rpy="0 0 0"/><geometry><box size="2.069407 2.192677 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.067198 5.509058 0.25" rpy="0 0 0"/><geometry><box size="2.069407 3.801774 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.067198 5.509058 0.25" rpy="0 0 0"/><geometry><box size="2.069407 3.801774 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="8.067198 8.609505 0.25" rpy="0 0 0"/><geometry><box size="2.069407 1.18361 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="8.067198 8.609505 0.25" rpy="0 0 0"/><geometry><box size="2.069407 1.18361 0.5"/></geometry></collision>
  </link>
</robot>
