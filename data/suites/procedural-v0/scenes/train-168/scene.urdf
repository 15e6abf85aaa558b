<?xml version="1.0"?>
<!-- scenebench scene train-168 (open-v0, seed 168, hash 42e2e13b625e7ab5) -->
<robot name="scene_train-168">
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
    <visual name="box_004"><origin xyz="8.004388 5.999843 0.25" rpy="0 0 2.567307"/><geometry><box size="0.489157 0.327174 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="8.004388 5.999843 0.25" rpy="0 0 2.567307"/><geometry><box size="0.489157 0.327174 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.547463 2.453795 0.25" rpy="0 0 3.019121"/><geometry><box size="0.331437 0.879694 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.547463 2.453795 0.25" rpy="0 0 3.019121"/><geometry><box size="0.331437 0.879694 0.5"/></geometry></collision>
  </link>
</robot>
