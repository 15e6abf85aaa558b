<?xml version="1.0"?>
<!-- scenebench scene train-104 (open-v0, seed 104, hash c57d8d634f280988) -->
<robot name="scene_train-104">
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
    <visual name="box_004"><origin xyz="6.420327 8.177212 0.25" rpy="0 0 1.297131"/><geometry><box size="0.827722 0.814632 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="6.420327 8.177212 0.25" rpy="0 0 1.297131"/><geometry><box size="0.827722 0.814632 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="8.188186 2.247306 0.25" rpy="0 0 2.374644"/><geometry><box size="0.346398 0.676808 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="8.188186 2.247306 0.25" rpy="0 0 2.374644"/><geometry><box size="0.346398 0.676808 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="7.923636 5.589542 0.25" rpy="0 0 0.833619"/><geometry><box size="0.638751 0.556282 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="7.923636 5.589542 0.25" rpy="0 0 0.833619"/><geometry><box size="0.638751 0.556282 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="3.00964 6.938449 0.25" rpy="0 0 1.188891"/><geometry><box size="0.908656 0.835565 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="3.00964 6.938449 0.25" rpy="0 0 1.188891"/><geometry><box size="0.908656 0.835565 0.5"/></geometry></collision>
  </link>
</robot>
