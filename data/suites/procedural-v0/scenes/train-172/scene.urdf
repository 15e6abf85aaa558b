<?xml version="1.0"?>
<!-- scenebench scene train-172 (corridors-v0, seed 172, hash b8c2e1a0d3da14df) -->
<robot name="scene_train-172">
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
    <visual name="box_004"><origin xyz="2.310775 2.168658 0.25" rpy="0 0 0"/><geometry><box size="2.753458 2.531594 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.310775 2.168658 0.25" rpy="0 0 0"/><geometry><box size="2.753458 2.531594 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.310775 4.859044 0.25" rpy="0 0 0"/><geometry><box size="2.753458 1.091953 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.310775 4.859044 0.25" rpy="0 0 0"/><geometry><box size="2.753458 1.091953 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.310775 7.694731 0.25" rpy="0 0 0"/><geometry><box size="2.753458 2.691751 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.310775 7.694731 0.25" rpy="0 0 0"/><geometry><box size="2.753458 2.691751 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="5.493731 2.060034 0.25" rpy="0 0 0"/><geometry><box size="1.64322 2.048581 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="5.493731 2.060034 0.25" rpy="0 0 0"/><geometry><box size="1.64322 2.048581 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="5.493731 5.432511 0.25" rpy="0 0 0"/><geometry><box size="1.64322 3.035343 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="5.493731 5.432511 0.25" rpy="0 0 0"/><geometry><box size="1.64322 3.035343 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="5.493731 8.472257 0.25" rpy="0 0 0"/><geometry><box size="1.64322 1.09305 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="5.493731 8.472257 0.25" rpy="0 0 0"/><geometry><box size="1.64322 1.09305 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.135798 1.777299 0.25" rpy="0 0 0"/><geometry><box size="1.805821 1.519732 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.135798 1.777299 0.25" rpy="0 0 0"/><geometry><box size="1.805821 1.519732 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="8.135798 4.15192 0.25" rpy="0 0 0"/><geometry><box size="1.805821 1.511341 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="8.135798 4.15192 0.25" rpy="0 0 0"/><geometry><box size="1.805821 1.511341 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="8.135798 7.425088 0.25" rpy="0 0 0"/><geometry><box size="1.805821 3.259557 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="8.135798 7.425088 0.25" rpy="0 0 0"/><geometry><box size="1.805821 3.259557 0.5"/></geometry></collision>
  </link>
</robot>
