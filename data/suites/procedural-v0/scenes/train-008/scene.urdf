<?xml version="1.0"?>
<!-- scenebench scene train-008 (open-v0, seed 8, hash 1b493bf59a08f9f9) -->
<robot name="scene_train-008">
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
    <visual name="box_004"><origin xyz="1.999873 8.075511 0.25" rpy="0 0 0.580351"/><geometry><box size="0.468947 0.480002 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.999873 8.075511 0.25" rpy="0 0 0.580351"/><geometry><box size="0.468947 0.480002 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="6.021869 6.439209 0.25" rpy="0 0 1.856376"/><geometry><box size="0.596089 0.479144 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="6.021869 6.439209 0.25" rpy="0 0 1.856376"/><geometry><box size="0.596089 0.479144 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="6.143934 4.532212 0.25" rpy="0 0 1.235622"/><geometry><box size="0.427088 0.576268 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="6.143934 4.532212 0.25" rpy="0 0 1.235622"/><geometry><box size="0.427088 0.576268 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="4.509062 2.806362 0.25" rpy="0 0 0.977133"/><geometry><box size="0.651578 0.823056 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="4.509062 2.806362 0.25" rpy="0 0 0.977133"/><geometry><box size="0.651578 0.823056 0.5"/></geometry></collision>
  </link>
</robot>
