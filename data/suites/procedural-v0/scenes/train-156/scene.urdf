<?xml version="1.0"?>
<!-- scenebench scene train-156 (corridors-v0, seed 156, hash ca8cb3ca5d95d4cb) -->
<robot name="scene_train-156">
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
    <visual name="box_004"><origin xyz="1.535061 5.108921 0.25" rpy="0 0 0"/><geometry><box size="1.614635 2.138069 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.535061 5.108921 0.25" rpy="0 0 0"/><geometry><box size="1.614635 2.138069 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.535061 7.964269 0.25" rpy="0 0 0"/><geometry><box size="1.614635 2.322288 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.535061 7.964269 0.25" rpy="0 0 0"/><geometry><box size="1.614635 2.322288 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="4.08721 2.001197 0.25" rpy="0 0 0"/><geometry><box size="2.287878 2.334888 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="4.08721 2.001197 0.25" rpy="0 0 0"/><geometry><box size="2.287878 2.334888 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="4.08721 5.07479 0.25" rpy="0 0 0"/><geometry><box size="2.287878 2.262928 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="4.08721 5.07479 0.25" rpy="0 0 0"/><geometry><box size="2.287878 2.262928 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.08721 8.076419 0.25" rpy="0 0 0"/><geometry><box size="2.287878 2.184624 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.08721 8.076419 0.25" rpy="0 0 0"/><geometry><box size="2.287878 2.184624 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="7.567973 4.375794 0.25" rpy="0 0 0"/><geometry><box size="3.434731 1.480324 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="7.567973 4.375794 0.25" rpy="0 0 0"/><geometry><box size="3.434731 1.480324 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="7.567973 7.555138 0.25" rpy="0 0 0"/><geometry><box size="3.434731 3.381832 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="7.567973 7.555138 0.25" rpy="0 0 0"/><geometry><box size="3.434731 3.381832 0.5"/></geometry></collision>
  </link>
</robot>
