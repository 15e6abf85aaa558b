<?xml version="1.0"?>
<!-- scenebench scene train-035 (rooms-v0, seed 35, hash 6cdc85e72d3f8e60) -->
<robot name="scene_train-035">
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
    <visual name="wall_004"><origin xyz="4.761786 1.854489 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.508978 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.761786 1.854489 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.508978 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.761786 4.723983 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.43001 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.761786 4.723983 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.43001 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="4.761786 6.772158 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.66634 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="4.761786 6.772158 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.66634 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="4.761786 9.702664 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.394672 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="4.761786 9.702664 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.394672 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="0.362686 4.938988 0.25" rpy="0 0 0"/><geometry><box size="0.525371 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="0.362686 4.938988 0.25" rpy="0 0 0"/><geometry><box size="0.525371 0.1 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.143579 4.938988 0.25" rpy="0 0 0"/><geometry><box size="3.236414 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.143579 4.938988 0.25" rpy="0 0 0"/><geometry><box size="3.236414 0.1 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="4.863498 4.938988 0.25" rpy="0 0 0"/><geometry><box size="0.203424 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="4.863498 4.938988 0.25" rpy="0 0 0"/><geometry><box size="0.203424 0.1 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="7.882605 4.938988 0.25" rpy="0 0 0"/><geometry><box size="4.03479 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="7.882605 4.938988 0.25" rpy="0 0 0"/><geometry><box size="4.03479 0.1 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="8.043452 8.962816 0.25" rpy="0 0 0"/><geometry><box size="0.571973 0.844996 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="8.043452 8.962816 0.25" rpy="0 0 0"/><geometry><box size="0.571973 0.844996 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="6.749828 1.66663 0.25" rpy="0 0 0"/><geometry><box size="0.64529 0.361053 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="6.749828 1.66663 0.25" rpy="0 0 0"/><geometry><box size="0.64529 0.361053 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="8.474362 2.649258 0.25" rpy="0 0 0"/><geometry><box size="0.545819 0.50032 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="8.474362 2.649258 0.25" rpy="0 0 0"/><geometry><box size="0.545819 0.50032 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="7.48038 3.512963 0.25" rpy="0 0 0"/><geometry><box size="0.719854 0.387016 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="7.48038 3.512963 0.25" rpy="0 0 0"/><geometry><box size="0.719854 0.387016 0.5"/></geometry></collision>
  </link>
</robot>
