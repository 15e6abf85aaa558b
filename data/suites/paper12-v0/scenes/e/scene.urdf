<?xml version="1.0"?>
<!-- scenebench scene e (corridors-v0, seed 1204, hash 3e63c9c8bbdcda68) -->
<robot name="scene_e">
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
    <visual name="box_004"><origin xyz="2.120943 3.911125 0.25" rpy="0 0 0"/><geometry><box size="3.004905 1.712961 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.120943 3.911125 0.25" rpy="0 0 0"/><geometry><box size="3.004905 1.712961 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.120943 7.372167 0.25" rpy="0 0 0"/><geometry><box size="3.004905 4.11248 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.120943 7.372167 0.25" rpy="0 0 0"/><geometry><box size="3.004905 4.11248 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="4.632377 2.170261 0.25" rpy="0 0 0"/><geometry><box size="1.086518 3.073355 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="4.632377 2.170261 0.25" rpy="0 0 0"/><geometry><box size="1.086518 3.073355 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="4.632377 5.72464 0.25" rpy="0 0 0"/><geometry><box size="1.086518 3.020134 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="4.632377 5.72464 0.25" rpy="0 0 0"/><geometry><box size="1.086518 3.020134 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.632377 8.551729 0.25" rpy="0 0 0"/><geometry><box size="1.086518 1.616167 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.632377 8.551729 0.25" rpy="0 0 0"/><geometry><box size="1.086518 1.616167 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="7.558466 1.072663 0.25" rpy="0 0 0"/><geometry><box size="3.696523 0.899163 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="7.558466 1.072663 0.25" rpy="0 0 0"/><geometry><box size="3.696523 0.899163 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="7.558466 3.164307 0.25" rpy="0 0 0"/><geometry><box size="3.696523 2.269082 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="7.558466 3.164307 0.25" rpy="0 0 0"/><geometry><box size="3.696523 2.269082 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="7.558466 7.097035 0.25" rpy="0 0 0"/><geometry><box size="3.696523 4.612009 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="7.558466 7.097035 0.25" rpy="0 0 0"/><geometry><box size="3.696523 4.612009 0.5"/></geometry></collision>
  </link>
</robot>
