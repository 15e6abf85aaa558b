<?xml version="1.0"?>
<!-- scenebench scene train-051 (rooms-v0, seed 51, hash 3d876831358b1874) -->
<robot name="scene_train-051">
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
    <visual name="wall_004"><origin xyz="5.650389 1.489981 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.779962 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="5.650389 1.489981 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.779962 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="5.650389 6.889981 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.020038 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="5.650389 6.889981 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.020038 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="7.804801 2.223739 0.25" rpy="0 0 0"/><geometry><box size="0.452944 0.433571 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="7.804801 2.223739 0.25" rpy="0 0 0"/><geometry><box size="0.452944 0.433571 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="4.233392 4.919969 0.25" rpy="0 0 0"/><geometry><box size="0.783436 0.739595 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="4.233392 4.919969 0.25" rpy="0 0 0"/><geometry><box size="0.783436 0.739595 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="1.607311 7.440119 0.25" rpy="0 0 0"/><geometry><box size="0.845544 0.774583 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="1.607311 7.440119 0.25" rpy="0 0 0"/><geometry><box size="0.845544 0.774583 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="2.173756 4.122661 0.25" rpy="0 0 0"/><geometry><box size="0.541805 0.894844 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="2.173756 4.122661 0.25" rpy="0 0 0"/><geometry><box size="0.541805 0.894844 0.5"/></geometry></collision>
  </link>
</robot>
