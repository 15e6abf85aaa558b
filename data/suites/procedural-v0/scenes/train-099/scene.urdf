<?xml version="1.0"?>
<!-- scenebench scene train-099 (rooms-v0, seed 99, hash d3217abe4c18dbfe) -->
<robot name="scene_train-099">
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
    <visual name="wall_004"><origin xyz="5.008865 2.573385 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.94677 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="5.008865 2.573385 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.94677 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="5.008865 7.973385 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.85323 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="5.008865 7.973385 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.85323 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="6.126051 5.669178 0.25" rpy="0 0 0"/><geometry><box size="0.60715 0.883312 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="6.126051 5.669178 0.25" rpy="0 0 0"/><geometry><box size="0.60715 0.883312 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="3.132496 3.932581 0.25" rpy="0 0 0"/><geometry><box size="0.858265 0.447531 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="3.132496 3.932581 0.25" rpy="0 0 0"/><geometry><box size="0.858265 0.447531 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="3.026825 6.985393 0.25" rpy="0 0 0"/><geometry><box size="0.76479 0.32434 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="3.026825 6.985393 0.25" rpy="0 0 0"/><geometry><box size="0.76479 0.32434 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="2.570048 1.03289 0.25" rpy="0 0 0"/><geometry><box size="0.416208 0.34138 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="2.570048 1.03289 0.25" rpy="0 0 0"/><geometry><box size="0.416208 0.34138 0.5"/></geometry></collision>
  </link>
</robot>
