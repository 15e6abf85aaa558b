<?xml version="1.0"?>
<!-- scenebench scene train-064 (open-v0, seed 64, hash 9c5bef4bbc5dbc46) -->
<robot name="scene_train-064">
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
    <visual name="box_004"><origin xyz="6.835234 5.640355 0.25" rpy="0 0 2.463879"/><geometry><box size="0.691284 0.653467 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="6.835234 5.640355 0.25" rpy="0 0 2.463879"/><geometry><box size="0.691284 0.653467 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="8.414221 2.455694 0.25" rpy="0 0 0.169603"/><geometry><box size="0.321373 0.639363 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="8.414221 2.455694 0.25" rpy="0 0 0.169603"/><geometry><box size="0.321373 0.639363 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="7.467714 8.408032 0.25" rpy="0 0 1.453319"/><geometry><box size="0.596513 0.456164 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="7.467714 8.408032 0.25" rpy="0 0 1.453319"/><geometry><box size="0.596513 0.456164 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="2.53903 2.833951 0.25" rpy="0 0 1.069067"/><geometry><box size="0.314549 0.948602 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="2.53903 2.833951 0.25" rpy="0 0 1.069067"/><geometry><box size="0.314549 0.948602 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.901279 7.510469 0.25" rpy="0 0 1.592775"/><geometry><box size="0.820491 0.864871 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.901279 7.510469 0.25" rpy="0 0 1.592775"/><geometry><box size="0.820491 0.864871 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="6.569751 2.568036 0.25" rpy="0 0 0.736913"/><geometry><box size="0.781148 0.5333 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="6.569751 2.568036 0.25" rpy="0 0 0.736913"/><geometry><box size="0.781148 0.5333 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="2.458102 5.383441 0.25" rpy="0 0 0.179875"/><geometry><box size="0.880743 0.602523 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="2.458102 5.383441 0.25" rpy="0 0 0.179875"/><geometry><box size="0.880743 0.602523 0.5"/></geometry></collision>
  </link>
</robot>
