<?xml version="1.0"?>
<!-- scenebench scene dev-008 (open-v0, seed 10008, hash 181432c7b4979cea) -->
<robot name="scene_dev-008">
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
    <visual name="box_004"><origin xyz="2.082312 5.961075 0.25" rpy="0 0 1.434364"/><geometry><box size="0.672746 0.478561 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.082312 5.961075 0.25" rpy="0 0 1.434364"/><geometry><box size="0.672746 0.478561 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="6.607509 7.824031 0.25" rpy="0 0 2.026277"/><geometry><box size="0.315311 0.353789 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="6.607509 7.824031 0.25" rpy="0 0 2.026277"/><geometry><box size="0.315311 0.353789 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="6.332037 4.532747 0.25" rpy="0 0 1.699558"/><geometry><box size="0.594293 0.869551 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="6.332037 4.532747 0.25" rpy="0 0 1.699558"/><geometry><box size="0.594293 0.869551 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="8.318926 6.389152 0.25" rpy="0 0 2.745591"/><geometry><box size="0.696845 0.862815 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="8.318926 6.389152 0.25" rpy="0 0 2.745591"/><geometry><box size="0.696845 0.862815 0.5"/></geometry></collision>
  </link>
</robot>
