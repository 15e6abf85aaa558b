<?xml version="1.0"?>
<!-- scenebench scene test-008 (open-v0, seed 20008, hash 58198c82dcc06472) -->
<robot name="scene_test-008">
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
    <visual name="box_004"><origin xyz="4.105876 4.81561 0.25" rpy="0 0 2.510708"/><geometry><box size="0.946966 0.766844 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="4.105876 4.81561 0.25" rpy="0 0 2.510708"/><geometry><box size="0.946966 0.766844 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="3.462489 8.042941 0.25" rpy="0 0 2.221023"/><geometry><box size="0.697636 0.476129 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="3.462489 8.042941 0.25" rpy="0 0 2.221023"/><geometry><box size="0.697636 0.476129 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="7.881138 7.524966 0.25" rpy="0 0 1.630041"/><geometry><box size="0.39354 0.410302 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="7.881138 7.524966 0.25" rpy="0 0 1.630041"/><geometry><box size="0.39354 0.410302 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="7.50272 4.425474 0.25" rpy="0 0 2.352975"/><geometry><box size="0.728268 0.757467 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="7.50272 4.425474 0.25" rpy="0 0 2.352975"/><geometry><box size="0.728268 0.757467 0.5"/></geometry></collision>
  </link>
</robot>
