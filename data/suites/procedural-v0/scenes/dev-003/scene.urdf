<?xml version="1.0"?>
<!-- scenebench scene dev-003 (rooms-v0, seed 10003, hash 4a9f9fa589ab2a07) -->
<robot name="scene_dev-003">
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
    <visual name="wall_004"><origin xyz="5.276598 3.300122 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.400244 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="5.276598 3.300122 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.400244 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="5.276598 8.700122 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.399756 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="5.276598 8.700122 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.399756 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="4.151621 2.380894 0.25" rpy="0 0 0"/><geometry><box size="0.512368 0.430892 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="4.151621 2.380894 0.25" rpy="0 0 0"/><geometry><box size="0.512368 0.430892 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="6.226542 2.937571 0.25" rpy="0 0 0"/><geometry><box size="0.512848 0.406815 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="6.226542 2.937571 0.25" rpy="0 0 0"/><geometry><box size="0.512848 0.406815 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="2.190596 7.782654 0.25" rpy="0 0 0"/><geometry><box size="0.838292 0.409056 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="2.190596 7.782654 0.25" rpy="0 0 0"/><geometry><box size="0.838292 0.409056 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="1.929352 3.106515 0.25" rpy="0 0 0"/><geometry><box size="0.822736 0.367403 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="1.929352 3.106515 0.25" rpy="0 0 0"/><geometry><box size="0.822736 0.367403 0.5"/></geometry></collision>
  </link>
</robot>
