<?xml version="1.0"?>
<!-- scenebench scene dev-027 (rooms-v0, seed 10027, hash b2a347b3567cce3f) -->
<robot name="scene_dev-027">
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
    <visual name="wall_004"><origin xyz="4.661806 0.379954 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.559909 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.661806 0.379954 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.559909 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.661806 5.779954 0.25" rpy="0 0 0"/><geometry><box size="0.1 8.240091 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.661806 5.779954 0.25" rpy="0 0 0"/><geometry><box size="0.1 8.240091 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="6.555955 5.411223 0.25" rpy="0 0 0"/><geometry><box size="0.815409 0.596426 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="6.555955 5.411223 0.25" rpy="0 0 0"/><geometry><box size="0.815409 0.596426 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="1.291791 4.001366 0.25" rpy="0 0 0"/><geometry><box size="0.714846 0.319341 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="1.291791 4.001366 0.25" rpy="0 0 0"/><geometry><box size="0.714846 0.319341 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="1.604591 7.071024 0.25" rpy="0 0 0"/><geometry><box size="0.590559 0.660225 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="1.604591 7.071024 0.25" rpy="0 0 0"/><geometry><box size="0.590559 0.660225 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.737916 1.528502 0.25" rpy="0 0 0"/><geometry><box size="0.311926 0.437604 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.737916 1.528502 0.25" rpy="0 0 0"/><geometry><box size="0.311926 0.437604 0.5"/></geometry></collision>
  </link>
</robot>
