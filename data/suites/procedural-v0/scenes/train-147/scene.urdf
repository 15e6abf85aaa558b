<?xml version="1.0"?>
<!-- scenebench scene train-147 (rooms-v0, seed 147, hash 14ccf6bd94b2d772) -->
<robot name="scene_train-147">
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
    <visual name="wall_004"><origin xyz="5.719545 3.4849 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.7698 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="5.719545 3.4849 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.7698 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="5.719545 8.8849 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.0302 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="5.719545 8.8849 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.0302 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="7.698714 2.871006 0.25" rpy="0 0 0"/><geometry><box size="0.679816 0.630067 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="7.698714 2.871006 0.25" rpy="0 0 0"/><geometry><box size="0.679816 0.630067 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="2.871949 5.202612 0.25" rpy="0 0 0"/><geometry><box size="0.357234 0.823362 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="2.871949 5.202612 0.25" rpy="0 0 0"/><geometry><box size="0.357234 0.823362 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.313624 3.837288 0.25" rpy="0 0 0"/><geometry><box size="0.896687 0.899884 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.313624 3.837288 0.25" rpy="0 0 0"/><geometry><box size="0.896687 0.899884 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="7.974388 6.955485 0.25" rpy="0 0 0"/><geometry><box size="0.464616 0.794394 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="7.974388 6.955485 0.25" rpy="0 0 0"/><geometry><box size="0.464616 0.794394 0.5"/></geometry></collision>
  </link>
</robot>
