<?xml version="1.0"?>
<!-- scenebench scene train-155 (rooms-v0, seed 155, hash 70742a43004eb71d) -->
<robot name="scene_train-155">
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
    <visual name="wall_004"><origin xyz="4.722875 0.939345 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.678691 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.722875 0.939345 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.678691 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.722875 4.082327 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.807272 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.722875 4.082327 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.807272 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="4.722875 6.587965 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.204004 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="4.722875 6.587965 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.204004 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="4.722875 9.244983 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.310033 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="4.722875 9.244983 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.310033 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="0.610758 5.485963 0.25" rpy="0 0 0"/><geometry><box size="1.021516 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="0.610758 5.485963 0.25" rpy="0 0 0"/><geometry><box size="1.021516 0.1 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.372196 5.485963 0.25" rpy="0 0 0"/><geometry><box size="2.701359 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.372196 5.485963 0.25" rpy="0 0 0"/><geometry><box size="2.701359 0.1 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="6.227365 5.485963 0.25" rpy="0 0 0"/><geometry><box size="3.008979 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="6.227365 5.485963 0.25" rpy="0 0 0"/><geometry><box size="3.008979 0.1 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="9.265927 5.485963 0.25" rpy="0 0 0"/><geometry><box size="1.268146 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="9.265927 5.485963 0.25" rpy="0 0 0"/><geometry><box size="1.268146 0.1 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="3.532587 3.275205 0.25" rpy="0 0 0"/><geometry><box size="0.42662 0.819141 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="3.532587 3.275205 0.25" rpy="0 0 0"/><geometry><box size="0.42662 0.819141 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="0.897519 1.781992 0.25" rpy="0 0 0"/><geometry><box size="0.545135 0.766518 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="0.897519 1.781992 0.25" rpy="0 0 0"/><geometry><box size="0.545135 0.766518 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="8.181859 4.619788 0.25" rpy="0 0 0"/><geometry><box size="0.723642 0.637146 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="8.181859 4.619788 0.25" rpy="0 0 0"/><geometry><box size="0.723642 0.637146 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="3.322796 1.964845 0.25" rpy="0 0 0"/><geometry><box size="0.487201 0.436334 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="3.322796 1.964845 0.25" rpy="0 0 0"/><geometry><box size="0.487201 0.436334 0.5"/></geometry></collision>
  </link>
</robot>
