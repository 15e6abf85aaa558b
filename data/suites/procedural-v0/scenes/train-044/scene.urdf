<?xml version="1.0"?>
<!-- scenebench scene train-044 (corridors-v0, seed 44, hash 0b980f41ad63758f) -->
<robot name="scene_train-044">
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
    <visual name="box_004"><origin xyz="1.867148 1.799487 0.25" rpy="0 0 0"/><geometry><box size="2.609783 2.313625 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.867148 1.799487 0.25" rpy="0 0 0"/><geometry><box size="2.609783 2.313625 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.867148 4.854962 0.25" rpy="0 0 0"/><geometry><box size="2.609783 2.754209 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.867148 4.854962 0.25" rpy="0 0 0"/><geometry><box size="2.609783 2.754209 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.867148 7.419577 0.25" rpy="0 0 0"/><geometry><box size="2.609783 1.471129 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.867148 7.419577 0.25" rpy="0 0 0"/><geometry><box size="2.609783 1.471129 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="1.867148 9.022403 0.25" rpy="0 0 0"/><geometry><box size="2.609783 0.675043 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="1.867148 9.022403 0.25" rpy="0 0 0"/><geometry><box size="2.609783 0.675043 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.19247 1.628529 0.25" rpy="0 0 0"/><geometry><box size="1.089239 2.099412 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.19247 1.628529 0.25" rpy="0 0 0"/><geometry><box size="1.089239 2.099412 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="4.19247 4.386786 0.25" rpy="0 0 0"/><geometry><box size="1.089239 2.48779 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="4.19247 4.386786 0.25" rpy="0 0 0"/><geometry><box size="1.089239 2.48779 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="4.19247 6.676613 0.25" rpy="0 0 0"/><geometry><box size="1.089239 1.037432 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="4.19247 6.676613 0.25" rpy="0 0 0"/><geometry><box size="1.089239 1.037432 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="4.19247 8.555951 0.25" rpy="0 0 0"/><geometry><box size="1.089239 1.730522 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="4.19247 8.555951 0.25" rpy="0 0 0"/><geometry><box size="1.089239 1.730522 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="5.967019 1.055209 0.25" rpy="0 0 0"/><geometry><box size="1.478704 0.865676 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="5.967019 1.055209 0.25" rpy="0 0 0"/><geometry><box size="1.478704 0.865676 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="5.967019 2.718434 0.25" rpy="0 0 0"/><geometry><box size="1.478704 1.474548 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="5.967019 2.718434 0.25" rpy="0 0 0"/><geometry><box size="1.478704 1.474548 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="5.967019 4.84234 0.25" rpy="0 0 0"/><geometry><box size="1.478704 1.808165 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="5.967019 4.84234 0.25" rpy="0 0 0"/><geometry><box size="1.478704 1.808165 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="5.967019 7.838898 0.25" rpy="0 0 0"/><geometry><box size="1.478704 3.145578 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="5.967019 7.838898 0.25" rpy="0 0 0"/><geometry><box size="1.478704 3.145578 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="8.343529 1.306744 0.25" rpy="0 0 0"/><geometry><box size="2.180479 1.41813 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="8.343529 1.306744 0.25" rpy="0 0 0"/><geometry><box size="2.180479 1.41813 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="8.343529 5.291461 0.25" rpy="0 0 0"/><geometry><box size="2.180479 1.85792 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="8.343529 5.291461 0.25" rpy="0 0 0"/><geometry><box size="2.180479 1.85792 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="8.343529 8.05035 0.25" rpy="0 0 0"/><geometry><box size="2.180479 2.736226 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="8.343529 8.05035 0.25" rpy="0 0 0"/><geometry><box size="2.180479 2.736226 0.5"/></geometry></collision>
  </link>
</robot>
