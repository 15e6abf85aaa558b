<?xml version="1.0"?>
<!-- scenebench scene train-192 (open-v0, seed 192, hash fa0b48fb5ef115c4) -->
<robot name="scene_train-192">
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
    <visual name="box_004"><origin xyz="5.524467 7.676977 0.25" rpy="0 0 2.59969"/><geometry><box size="0.519208 0.581392 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.524467 7.676977 0.25" rpy="0 0 2.59969"/><geometry><box size="0.519208 0.581392 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="5.339128 4.700288 0.25" rpy="0 0 1.484026"/><geometry><box size="0.331467 0.65063 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="5.339128 4.700288 0.25" rpy="0 0 1.484026"/><geometry><box size="0.331467 0.65063 0.5"/></geometry></collision>
  </link>
</robot>
