<?xml version="1.0"?>
<!-- scenebench scene dev-032 (open-v0, seed 10032, hash cd2df6e16612d3b3) -->
<robot name="scene_dev-032">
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
    <visual name="box_004"><origin xyz="2.066538 6.773949 0.25" rpy="0 0 0.367067"/><geometry><box size="0.885583 0.561199 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.066538 6.773949 0.25" rpy="0 0 0.367067"/><geometry><box size="0.885583 0.561199 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="6.093022 2.983296 0.25" rpy="0 0 2.58267"/><geometry><box size="0.647442 0.871765 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="6.093022 2.983296 0.25" rpy="0 0 2.58267"/><geometry><box size="0.647442 0.871765 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.450027 4.018435 0.25" rpy="0 0 2.528923"/><geometry><box size="0.542362 0.852088 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.450027 4.018435 0.25" rpy="0 0 2.528923"/><geometry><box size="0.542362 0.852088 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="7.269515 5.750555 0.25" rpy="0 0 2.86017"/><geometry><box size="0.366216 0.591057 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="7.269515 5.750555 0.25" rpy="0 0 2.86017"/><geometry><box size="0.366216 0.591057 0.5"/></geometry></collision>
  </link>
</robot>
