<?xml version="1.0"?>
<!-- scenebench scene train-100 (corridors-v0, seed 100, hash ffd5ea467f921be3) -->
<robot name="scene_train-100">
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
    <visual name="box_004"><origin xyz="1.592421 1.669896 0.25" rpy="0 0 0"/><geometry><box size="1.05085 1.147201 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.592421 1.669896 0.25" rpy="0 0 0"/><geometry><box size="1.05085 1.147201 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.592421 3.966573 0.25" rpy="0 0 0"/><geometry><box size="1.05085 1.732256 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.592421 3.966573 0.25" rpy="0 0 0"/><geometry><box size="1.05085 1.732256 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.592421 7.371174 0.25" rpy="0 0 0"/><geometry><box size="1.05085 3.225237 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.592421 7.371174 0.25" rpy="0 0 0"/><geometry><box size="1.05085 3.225237 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="4.323139 2.003155 0.25" rpy="0 0 0"/><geometry><box size="2.571964 2.077541 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="4.323139 2.003155 0.25" rpy="0 0 0"/><geometry><box size="2.571964 2.077541 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.323139 8.289518 0.25" rpy="0 0 0"/><geometry><box size="2.571964 1.344391 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.323139 8.289518 0.25" rpy="0 0 0"/><geometry><box size="2.571964 1.344391 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="7.779152 5.058538 0.25" rpy="0 0 0"/><geometry><box size="2.624516 1.846009 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="7.779152 5.058538 0.25" rpy="0 0 0"/><geometry><box size="2.624516 1.846009 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="7.779152 7.972702 0.25" rpy="0 0 0"/><geometry><box size="2.624516 2.163698 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="7.779152 7.972702 0.25" rpy="0 0 0"/><geometry><box size="2.624516 2.163698 0.5"/></geometry></collision>
  </link>
</robot>
