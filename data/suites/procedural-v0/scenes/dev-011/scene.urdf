<?xml version="1.0"?>
<!-- scenebench scene dev-011 (rooms-v0, seed 10011, hash 9f2a4b9daca48b8a) -->
<robot name="scene_dev-011">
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
    <visual name="wall_004"><origin xyz="4.998808 0.82843 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.456859 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.998808 0.82843 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.456859 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.998808 3.997927 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.082136 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.998808 3.997927 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.082136 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="4.998808 5.97088 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.86377 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="4.998808 5.97088 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.86377 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="4.998808 8.601382 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.597235 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="4.998808 8.601382 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.597235 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="1.18124 5.538995 0.25" rpy="0 0 0"/><geometry><box size="2.162481 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="1.18124 5.538995 0.25" rpy="0 0 0"/><geometry><box size="2.162481 0.1 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="4.080644 5.538995 0.25" rpy="0 0 0"/><geometry><box size="1.836328 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="4.080644 5.538995 0.25" rpy="0 0 0"/><geometry><box size="1.836328 0.1 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="6.364499 5.538995 0.25" rpy="0 0 0"/><geometry><box size="2.731381 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="6.364499 5.538995 0.25" rpy="0 0 0"/><geometry><box size="2.731381 0.1 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="9.265095 5.538995 0.25" rpy="0 0 0"/><geometry><box size="1.269811 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="9.265095 5.538995 0.25" rpy="0 0 0"/><geometry><box size="1.269811 0.1 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="1.992332 7.582689 0.25" rpy="0 0 0"/><geometry><box size="0.865248 0.373019 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="1.992332 7.582689 0.25" rpy="0 0 0"/><geometry><box size="0.865248 0.373019 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="1.161716 2.371195 0.25" rpy="0 0 0"/><geometry><box size="0.685512 0.70071 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="1.161716 2.371195 0.25" rpy="0 0 0"/><geometry><box size="0.685512 0.70071 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="7.741873 8.510144 0.25" rpy="0 0 0"/><geometry><box size="0.869968 0.548214 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="7.741873 8.510144 0.25" rpy="0 0 0"/><geometry><box size="0.869968 0.548214 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="7.768333 2.491071 0.25" rpy="0 0 0"/><geometry><box size="0.539955 0.849101 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="7.768333 2.491071 0.25" rpy="0 0 0"/><geometry><box size="0.539955 0.849101 0.5"/></geometry></collision>
  </link>
</robot>
