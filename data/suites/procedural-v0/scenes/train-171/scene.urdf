<?xml version="1.0"?>
<!-- scenebench scene train-171 (rooms-v0, seed 171, hash 254845001cb010f0) -->
<robot name="scene_train-171">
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
    <visual name="wall_004"><origin xyz="4.415667 3.387866 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.575731 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.415667 3.387866 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.575731 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.415667 8.787866 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.224269 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.415667 8.787866 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.224269 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="8.149947 5.480955 0.25" rpy="0 0 0"/><geometry><box size="0.625439 0.463032 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="8.149947 5.480955 0.25" rpy="0 0 0"/><geometry><box size="0.625439 0.463032 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="5.4287 3.107241 0.25" rpy="0 0 0"/><geometry><box size="0.4373 0.777348 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="5.4287 3.107241 0.25" rpy="0 0 0"/><geometry><box size="0.4373 0.777348 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="8.78326 2.164581 0.25" rpy="0 0 0"/><geometry><box size="0.401993 0.52595 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="8.78326 2.164581 0.25" rpy="0 0 0"/><geometry><box size="0.401993 0.52595 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="6.557047 7.074681 0.25" rpy="0 0 0"/><geometry><box size="0.448952 0.760868 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="6.557047 7.074681 0.25" rpy="0 0 0"/><geometry><box size="0.448952 0.760868 0.5"/></geometry></collision>
  </link>
</robot>
