<?xml version="1.0"?>
<!-- scenebench scene train-148 (corridors-v0, seed 148, hash 4d8409d773ca8044) -->
<robot name="scene_train-148">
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
    <visual name="box_004"><origin xyz="2.715046 2.224914 0.25" rpy="0 0 0"/><geometry><box size="3.375112 2.405428 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.715046 2.224914 0.25" rpy="0 0 0"/><geometry><box size="3.375112 2.405428 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.715046 7.61037 0.25" rpy="0 0 0"/><geometry><box size="3.375112 2.852364 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.715046 7.61037 0.25" rpy="0 0 0"/><geometry><box size="3.375112 2.852364 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="5.804963 4.417514 0.25" rpy="0 0 0"/><geometry><box size="0.984736 1.406166 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="5.804963 4.417514 0.25" rpy="0 0 0"/><geometry><box size="0.984736 1.406166 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="5.804963 7.458979 0.25" rpy="0 0 0"/><geometry><box size="0.984736 2.88761 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="5.804963 7.458979 0.25" rpy="0 0 0"/><geometry><box size="0.984736 2.88761 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="8.105483 1.76122 0.25" rpy="0 0 0"/><geometry><box size="1.720843 1.506836 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="8.105483 1.76122 0.25" rpy="0 0 0"/><geometry><box size="1.720843 1.506836 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.105483 8.153814 0.25" rpy="0 0 0"/><geometry><box size="1.720843 1.700188 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.105483 8.153814 0.25" rpy="0 0 0"/><geometry><box size="1.720843 1.700188 0.5"/></geometry></collision>
  </link>
</robot>
