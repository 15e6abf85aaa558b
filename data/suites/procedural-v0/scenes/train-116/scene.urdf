<?xml version="1.0"?>
<!-- scenebench scene train-116 (corridors-v0, seed 116, hash 9b8e83817050b84a) -->
<robot name="scene_train-116">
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
    <visual name="box_004"><origin xyz="2.133004 2.319765 0.25" rpy="0 0 0"/><geometry><box size="3.131535 3.351505 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.133004 2.319765 0.25" rpy="0 0 0"/><geometry><box size="3.131535 3.351505 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.133004 5.229261 0.25" rpy="0 0 0"/><geometry><box size="3.131535 1.562886 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.133004 5.229261 0.25" rpy="0 0 0"/><geometry><box size="3.131535 1.562886 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.133004 7.010051 0.25" rpy="0 0 0"/><geometry><box size="3.131535 1.043388 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.133004 7.010051 0.25" rpy="0 0 0"/><geometry><box size="3.131535 1.043388 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="2.133004 8.731341 0.25" rpy="0 0 0"/><geometry><box size="3.131535 1.309637 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="2.133004 8.731341 0.25" rpy="0 0 0"/><geometry><box size="3.131535 1.309637 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.743165 0.988767 0.25" rpy="0 0 0"/><geometry><box size="1.013402 0.677965 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.743165 0.988767 0.25" rpy="0 0 0"/><geometry><box size="1.013402 0.677965 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="4.743165 5.442014 0.25" rpy="0 0 0"/><geometry><box size="1.013402 2.359663 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="4.743165 5.442014 0.25" rpy="0 0 0"/><geometry><box size="1.013402 2.359663 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="4.743165 8.240398 0.25" rpy="0 0 0"/><geometry><box size="1.013402 2.235408 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="4.743165 8.240398 0.25" rpy="0 0 0"/><geometry><box size="1.013402 2.235408 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="6.658932 1.532138 0.25" rpy="0 0 0"/><geometry><box size="1.726696 1.914137 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="6.658932 1.532138 0.25" rpy="0 0 0"/><geometry><box size="1.726696 1.914137 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="6.658932 5.624007 0.25" rpy="0 0 0"/><geometry><box size="1.726696 2.144256 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="6.658932 5.624007 0.25" rpy="0 0 0"/><geometry><box size="1.726696 2.144256 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="6.658932 8.268328 0.25" rpy="0 0 0"/><geometry><box size="1.726696 2.192528 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="6.658932 8.268328 0.25" rpy="0 0 0"/><geometry><box size="1.726696 2.192528 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="8.733299 1.558334 0.25" rpy="0 0 0"/><geometry><box size="1.331865 2.002162 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="8.733299 1.558334 0.25" rpy="0 0 0"/><geometry><box size="1.331865 2.002162 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="8.733299 3.756913 0.25" rpy="0 0 0"/><geometry><box size="1.331865 1.445843 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="8.733299 3.756913 0.25" rpy="0 0 0"/><geometry><box size="1.331865 1.445843 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="8.733299 6.286899 0.25" rpy="0 0 0"/><geometry><box size="1.331865 2.528304 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="8.733299 6.286899 0.25" rpy="0 0 0"/><geometry><box size="1.331865 2.528304 0.5"/></geometry></collision>
  </link>
</robot>
