<?xml version="1.0"?>
<!-- scenebench scene dev-044 (corridors-v0, seed 10044, hash f3c0c1064268b202) -->
<robot name="scene_dev-044">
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
    <visual name="box_004"><origin xyz="2.275778 1.991823 0.25" rpy="0 0 0"/><geometry><box size="3.329766 2.713104 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.275778 1.991823 0.25" rpy="0 0 0"/><geometry><box size="3.329766 2.713104 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.275778 4.177587 0.25" rpy="0 0 0"/><geometry><box size="3.329766 0.624056 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.275778 4.177587 0.25" rpy="0 0 0"/><geometry><box size="3.329766 0.624056 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.275778 8.048631 0.25" rpy="0 0 0"/><geometry><box size="3.329766 2.762983 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.275778 8.048631 0.25" rpy="0 0 0"/><geometry><box size="3.329766 2.762983 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="5.250388 1.543661 0.25" rpy="0 0 0"/><geometry><box size="1.582857 1.961193 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="5.250388 1.543661 0.25" rpy="0 0 0"/><geometry><box size="1.582857 1.961193 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="5.250388 3.858864 0.25" rpy="0 0 0"/><geometry><box size="1.582857 1.588238 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="5.250388 3.858864 0.25" rpy="0 0 0"/><geometry><box size="1.582857 1.588238 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="5.250388 5.929901 0.25" rpy="0 0 0"/><geometry><box size="1.582857 1.642726 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="5.250388 5.929901 0.25" rpy="0 0 0"/><geometry><box size="1.582857 1.642726 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="5.250388 8.324312 0.25" rpy="0 0 0"/><geometry><box size="1.582857 2.138334 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="5.250388 8.324312 0.25" rpy="0 0 0"/><geometry><box size="1.582857 2.138334 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="6.928826 1.335244 0.25" rpy="0 0 0"/><geometry><box size="0.834418 1.431557 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="6.928826 1.335244 0.25" rpy="0 0 0"/><geometry><box size="0.834418 1.431557 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="6.928826 3.29263 0.25" rpy="0 0 0"/><geometry><box size="0.834418 1.505455 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="6.928826 3.29263 0.25" rpy="0 0 0"/><geometry><box size="0.834418 1.505455 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="6.928826 5.703409 0.25" rpy="0 0 0"/><geometry><box size="0.834418 2.270564 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="6.928826 5.703409 0.25" rpy="0 0 0"/><geometry><box size="0.834418 2.270564 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="6.928826 8.339878 0.25" rpy="0 0 0"/><geometry><box size="0.834418 2.06978 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="6.928826 8.339878 0.25" rpy="0 0 0"/><geometry><box size="0.834418 2.06978 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="8.625088 1.011078 0.25" rpy="0 0 0"/><geometry><box size="1.586536 0.823801 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="8.625088 1.011078 0.25" rpy="0 0 0"/><geometry><box size="1.586536 0.823801 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="8.625088 3.070432 0.25" rpy="0 0 0"/><geometry><box size="1.586536 2.240259 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="8.625088 3.070432 0.25" rpy="0 0 0"/><geometry><box size="1.586536 2.240259 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="8.625088 5.628158 0.25" rpy="0 0 0"/><geometry><box size="1.586536 1.795898 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="8.625088 5.628158 0.25" rpy="0 0 0"/><geometry><box size="1.586536 1.795898 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="8.625088 8.192958 0.25" rpy="0 0 0"/><geometry><box size="1.586536 2.358162 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="8.625088 8.192958 0.25" rpy="0 0 0"/><geometry><box size="1.586536 2.358162 0.5"/></geometry></collision>
  </link>
</robot>
