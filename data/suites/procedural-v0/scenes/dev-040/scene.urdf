<?xml version="1.0"?>
<!-- scenebench scene dev-040 (open-v0, seed 10040, hash 38cb1f8e06aa54ff) -->
<robot name="scene_dev-040">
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
    <visual name="box_004"><origin xyz="2.222764 4.014176 0.25" rpy="0 0 0.386049"/><geometry><box size="0.851909 0.775092 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.222764 4.014176 0.25" rpy="0 0 0.386049"/><geometry><box size="0.851909 0.775092 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="8.305546 8.197617 0.25" rpy="0 0 0.533997"/><geometry><box size="0.62961 0.659022 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="8.305546 8.197617 0.25" rpy="0 0 0.533997"/><geometry><box size="0.62961 0.659022 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="4.718278 7.631029 0.25" rpy="0 0 2.888567"/><geometry><box size="0.987933 0.633141 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="4.718278 7.631029 0.25" rpy="0 0 2.888567"/><geometry><box size="0.987933 0.633141 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="7.463676 4.353426 0.25" rpy="0 0 0.857329"/><geometry><box size="0.508629 0.782552 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="7.463676 4.353426 0.25" rpy="0 0 0.857329"/><geometry><box size="0.508629 0.782552 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.851929 3.884359 0.25" rpy="0 0 0.652718"/><geometry><box size="0.511217 0.749071 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.851929 3.884359 0.25" rpy="0 0 0.652718"/><geometry><box size="0.511217 0.749071 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="2.686461 7.372128 0.25" rpy="0 0 1.473334"/><geometry><box size="0.329831 0.534696 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="2.686461 7.372128 0.25" rpy="0 0 1.473334"/><geometry><box size="0.329831 0.534696 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="6.620261 6.953623 0.25" rpy="0 0 0.835665"/><geometry><box size="0.91487 0.60462 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="6.620261 6.953623 0.25" rpy="0 0 0.835665"/><geometry><box size="0.91487 0.60462 0.5"/></geometry></collision>
  </link>
</robot>
