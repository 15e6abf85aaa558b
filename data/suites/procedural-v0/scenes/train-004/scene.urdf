<?xml version="1.0"?>
<!-- scenebench scene train-004 (corridors-v0, seed 4, hash f264ee36365cae52) -->
<robot name="scene_train-004">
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
    <visual name="box_004"><origin xyz="1.856848 1.88124 0.25" rpy="0 0 0"/><geometry><box size="1.536473 1.601594 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.856848 1.88124 0.25" rpy="0 0 0"/><geometry><box size="1.536473 1.601594 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.856848 4.162446 0.25" rpy="0 0 0"/><geometry><box size="1.536473 1.169958 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.856848 4.162446 0.25" rpy="0 0 0"/><geometry><box size="1.536473 1.169958 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.856848 7.287868 0.25" rpy="0 0 0"/><geometry><box size="1.536473 3.308686 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.856848 7.287868 0.25" rpy="0 0 0"/><geometry><box size="1.536473 3.308686 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="5.020926 1.88752 0.25" rpy="0 0 0"/><geometry><box size="2.987152 1.921682 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="5.020926 1.88752 0.25" rpy="0 0 0"/><geometry><box size="2.987152 1.921682 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="5.020926 4.149002 0.25" rpy="0 0 0"/><geometry><box size="2.987152 0.802134 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="5.020926 4.149002 0.25" rpy="0 0 0"/><geometry><box size="2.987152 0.802134 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="5.020926 7.224374 0.25" rpy="0 0 0"/><geometry><box size="2.987152 3.551162 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="5.020926 7.224374 0.25" rpy="0 0 0"/><geometry><box size="2.987152 3.551162 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.296792 2.331127 0.25" rpy="0 0 0"/><geometry><box size="1.574083 2.665565 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.296792 2.331127 0.25" rpy="0 0 0"/><geometry><box size="1.574083 2.665565 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="8.296792 5.813749 0.25" rpy="0 0 0"/><geometry><box size="1.574083 2.429358 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="8.296792 5.813749 0.25" rpy="0 0 0"/><geometry><box size="1.574083 2.429358 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="8.296792 8.49012 0.25" rpy="0 0 0"/><geometry><box size="1.574083 1.132969 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="8.296792 8.49012 0.25" rpy="0 0 0"/><geometry><box size="1.574083 1.132969 0.5"/></geometry></collision>
  </link>
</robot>
