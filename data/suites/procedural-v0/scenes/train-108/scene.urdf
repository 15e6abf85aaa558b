<?xml version="1.0"?>
<!-- scenebench scene train-108 (corridors-v0, seed 108, hash 63e4cc4ab34e4b68) -->
<robot name="scene_train-108">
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
    <visual name="box_004"><origin xyz="2.448998 3.60368 0.25" rpy="0 0 0"/><geometry><box size="3.155599 5.594274 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.448998 3.60368 0.25" rpy="0 0 0"/><geometry><box size="3.155599 5.594274 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.448998 7.479586 0.25" rpy="0 0 0"/><geometry><box size="3.155599 0.735627 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.448998 7.479586 0.25" rpy="0 0 0"/><geometry><box size="3.155599 0.735627 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.448998 8.902475 0.25" rpy="0 0 0"/><geometry><box size="3.155599 0.746136 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.448998 8.902475 0.25" rpy="0 0 0"/><geometry><box size="3.155599 0.746136 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="5.089071 2.180972 0.25" rpy="0 0 0"/><geometry><box size="0.671637 2.813982 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="5.089071 2.180972 0.25" rpy="0 0 0"/><geometry><box size="0.671637 2.813982 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="5.089071 5.764206 0.25" rpy="0 0 0"/><geometry><box size="0.671637 2.851248 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="5.089071 5.764206 0.25" rpy="0 0 0"/><geometry><box size="0.671637 2.851248 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="5.089071 8.519988 0.25" rpy="0 0 0"/><geometry><box size="0.671637 1.20452 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="5.089071 8.519988 0.25" rpy="0 0 0"/><geometry><box size="0.671637 1.20452 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="7.639172 1.525634 0.25" rpy="0 0 0"/><geometry><box size="3.181403 1.276866 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="7.639172 1.525634 0.25" rpy="0 0 0"/><geometry><box size="3.181403 1.276866 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="7.639172 4.582367 0.25" rpy="0 0 0"/><geometry><box size="3.181403 3.493162 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="7.639172 4.582367 0.25" rpy="0 0 0"/><geometry><box size="3.181403 3.493162 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="7.639172 8.099894 0.25" rpy="0 0 0"/><geometry><box size="3.181403 2.297104 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="7.639172 8.099894 0.25" rpy="0 0 0"/><geometry><box size="3.181403 2.297104 0.5"/></geometry></collision>
  </link>
</robot>
