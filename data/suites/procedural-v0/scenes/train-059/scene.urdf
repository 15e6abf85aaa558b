<?xml version="1.0"?>
<!-- scenebench scene train-059 (rooms-v0, seed 59, hash 5a8999dcf838d30e) -->
<robot name="scene_train-059">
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
    <visual name="wall_004"><origin xyz="5.128988 0.438525 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.677051 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="5.128988 0.438525 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.677051 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="5.128988 3.578184 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.802266 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="5.128988 3.578184 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.802266 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="5.128988 6.168236 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.377838 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="5.128988 6.168236 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.377838 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="5.128988 8.828578 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.142845 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="5.128988 8.828578 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.142845 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="0.547285 5.479317 0.25" rpy="0 0 0"/><geometry><box size="0.89457 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="0.547285 5.479317 0.25" rpy="0 0 0"/><geometry><box size="0.89457 0.1 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.511779 5.479317 0.25" rpy="0 0 0"/><geometry><box size="3.234418 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.511779 5.479317 0.25" rpy="0 0 0"/><geometry><box size="3.234418 0.1 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="5.50716 5.479317 0.25" rpy="0 0 0"/><geometry><box size="0.756343 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="5.50716 5.479317 0.25" rpy="0 0 0"/><geometry><box size="0.756343 0.1 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="8.342666 5.479317 0.25" rpy="0 0 0"/><geometry><box size="3.114669 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="8.342666 5.479317 0.25" rpy="0 0 0"/><geometry><box size="3.114669 0.1 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="2.482695 1.176153 0.25" rpy="0 0 0"/><geometry><box size="0.782172 0.36189 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="2.482695 1.176153 0.25" rpy="0 0 0"/><geometry><box size="0.782172 0.36189 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="6.528108 2.419985 0.25" rpy="0 0 0"/><geometry><box size="0.835515 0.770531 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="6.528108 2.419985 0.25" rpy="0 0 0"/><geometry><box size="0.835515 0.770531 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="1.948319 3.073625 0.25" rpy="0 0 0"/><geometry><box size="0.679089 0.545393 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="1.948319 3.073625 0.25" rpy="0 0 0"/><geometry><box size="0.679089 0.545393 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="7.715383 0.965079 0.25" rpy="0 0 0"/><geometry><box size="0.335822 0.582831 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="7.715383 0.965079 0.25" rpy="0 0 0"/><geometry><box size="0.335822 0.582831 0.5"/></geometry></collision>
  </link>
</robot>
