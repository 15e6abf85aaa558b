<?xml version="1.0"?>
<!-- scenebench scene train-003 (rooms-v0, seed 3, hash 9f793bc889634164) -->
<robot name="scene_train-003">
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
    <visual name="wall_004"><origin xyz="4.390904 1.194604 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.189208 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.390904 1.194604 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.189208 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.390904 6.594604 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.610792 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.390904 6.594604 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.610792 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.022461 4.344644 0.25" rpy="0 0 0"/><geometry><box size="0.780765 0.649297 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.022461 4.344644 0.25" rpy="0 0 0"/><geometry><box size="0.780765 0.649297 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="7.298856 1.213986 0.25" rpy="0 0 0"/><geometry><box size="0.587431 0.395843 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="7.298856 1.213986 0.25" rpy="0 0 0"/><geometry><box size="0.587431 0.395843 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="2.885171 6.455763 0.25" rpy="0 0 0"/><geometry><box size="0.742703 0.87376 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="2.885171 6.455763 0.25" rpy="0 0 0"/><geometry><box size="0.742703 0.87376 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.838768 5.834597 0.25" rpy="0 0 0"/><geometry><box size="0.479041 0.488392 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.838768 5.834597 0.25" rpy="0 0 0"/><geometry><box size="0.479041 0.488392 0.5"/></geometry></collision>
  </link>
</robot>
