<?xml version="1.0"?>
<!-- scenebench scene test-027 (rooms-v0, seed 20027, hash 60334211d01b31db) -->
<robot name="scene_test-027">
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
    <visual name="wall_004"><origin xyz="4.940362 2.358378 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.516755 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.940362 2.358378 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.516755 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.940362 7.758378 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.283245 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.940362 7.758378 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.283245 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="3.958398 1.295956 0.25" rpy="0 0 0"/><geometry><box size="0.439879 0.37039 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="3.958398 1.295956 0.25" rpy="0 0 0"/><geometry><box size="0.439879 0.37039 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="2.820535 4.514313 0.25" rpy="0 0 0"/><geometry><box size="0.524544 0.428918 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="2.820535 4.514313 0.25" rpy="0 0 0"/><geometry><box size="0.524544 0.428918 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="1.782178 6.170933 0.25" rpy="0 0 0"/><geometry><box size="0.593838 0.484688 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="1.782178 6.170933 0.25" rpy="0 0 0"/><geometry><box size="0.593838 0.484688 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="2.656398 8.213922 0.25" rpy="0 0 0"/><geometry><box size="0.467355 0.58603 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="2.656398 8.213922 0.25" rpy="0 0 0"/><geometry><box size="0.467355 0.58603 0.5"/></geometry></collision>
  </link>
</robot>
