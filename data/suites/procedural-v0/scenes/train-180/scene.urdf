<?xml version="1.0"?>
<!-- scenebench scene train-180 (corridors-v0, seed 180, hash 558b9a5d2c72b5f3) -->
<robot name="scene_train-180">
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
    <visual name="box_004"><origin xyz="1.815995 1.907269 0.25" rpy="0 0 0"/><geometry><box size="2.001568 2.175731 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.815995 1.907269 0.25" rpy="0 0 0"/><geometry><box size="2.001568 2.175731 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.815995 4.005629 0.25" rpy="0 0 0"/><geometry><box size="2.001568 0.691211 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.815995 4.005629 0.25" rpy="0 0 0"/><geometry><box size="2.001568 0.691211 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="5.424636 2.331712 0.25" rpy="0 0 0"/><geometry><box size="3.748471 3.235792 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="5.424636 2.331712 0.25" rpy="0 0 0"/><geometry><box size="3.748471 3.235792 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="5.424636 5.682767 0.25" rpy="0 0 0"/><geometry><box size="3.748471 1.936401 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="5.424636 5.682767 0.25" rpy="0 0 0"/><geometry><box size="3.748471 1.936401 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="5.424636 8.298699 0.25" rpy="0 0 0"/><geometry><box size="3.748471 1.708547 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="5.424636 8.298699 0.25" rpy="0 0 0"/><geometry><box size="3.748471 1.708547 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.633984 2.071387 0.25" rpy="0 0 0"/><geometry><box size="1.248917 2.549298 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.633984 2.071387 0.25" rpy="0 0 0"/><geometry><box size="1.248917 2.549298 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.633984 4.918224 0.25" rpy="0 0 0"/><geometry><box size="1.248917 1.85949 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.633984 4.918224 0.25" rpy="0 0 0"/><geometry><box size="1.248917 1.85949 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="8.633984 7.840249 0.25" rpy="0 0 0"/><geometry><box size="1.248917 2.768596 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="8.633984 7.840249 0.25" rpy="0 0 0"/><geometry><box size="1.248917 2.768596 0.5"/></geometry></collision>
  </link>
</robot>
