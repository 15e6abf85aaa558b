<?xml version="1.0"?>
<!-- scenebench scene dev-004 (corridors-v0, seed 10004, hash c01ae7a1e8fc4bf1) -->
<robot name="scene_dev-004">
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
    <visual name="box_004"><origin xyz="2.321255 2.03388 0.25" rpy="0 0 0"/><geometry><box size="2.506749 2.156067 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.321255 2.03388 0.25" rpy="0 0 0"/><geometry><box size="2.506749 2.156067 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.321255 4.741996 0.25" rpy="0 0 0"/><geometry><box size="2.506749 1.397105 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.321255 4.741996 0.25" rpy="0 0 0"/><geometry><box size="2.506749 1.397105 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.321255 7.65433 0.25" rpy="0 0 0"/><geometry><box size="2.506749 2.560827 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.321255 7.65433 0.25" rpy="0 0 0"/><geometry><box size="2.506749 2.560827 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="6.078076 2.354138 0.25" rpy="0 0 0"/><geometry><box size="3.286086 2.534624 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="6.078076 2.354138 0.25" rpy="0 0 0"/><geometry><box size="3.286086 2.534624 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="6.078076 8.475536 0.25" rpy="0 0 0"/><geometry><box size="3.286086 1.051587 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="6.078076 8.475536 0.25" rpy="0 0 0"/><geometry><box size="3.286086 1.051587 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.820198 1.865047 0.25" rpy="0 0 0"/><geometry><box size="0.414329 1.638599 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.820198 1.865047 0.25" rpy="0 0 0"/><geometry><box size="0.414329 1.638599 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.820198 4.605743 0.25" rpy="0 0 0"/><geometry><box size="0.414329 2.134114 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.820198 4.605743 0.25" rpy="0 0 0"/><geometry><box size="0.414329 2.134114 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="8.820198 7.84112 0.25" rpy="0 0 0"/><geometry><box size="0.414329 2.426783 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="8.820198 7.84112 0.25" rpy="0 0 0"/><geometry><box size="0.414329 2.426783 0.5"/></geometry></collision>
  </link>
</robot>
