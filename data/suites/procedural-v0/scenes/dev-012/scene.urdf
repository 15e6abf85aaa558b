<?xml version="1.0"?>
<!-- scenebench scene dev-012 (corridors-v0, seed 10012, hash 9a351970556f0d88) -->
<robot name="scene_dev-012">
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
    <visual name="box_004"><origin xyz="1.304873 2.348787 0.25" rpy="0 0 0"/><geometry><box size="1.173093 3.153323 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.304873 2.348787 0.25" rpy="0 0 0"/><geometry><box size="1.173093 3.153323 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.304873 5.820526 0.25" rpy="0 0 0"/><geometry><box size="1.173093 2.318801 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.304873 5.820526 0.25" rpy="0 0 0"/><geometry><box size="1.173093 2.318801 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.304873 8.39599 0.25" rpy="0 0 0"/><geometry><box size="1.173093 1.594459 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.304873 8.39599 0.25" rpy="0 0 0"/><geometry><box size="1.173093 1.594459 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="3.381243 1.237167 0.25" rpy="0 0 0"/><geometry><box size="1.699816 0.764989 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="3.381243 1.237167 0.25" rpy="0 0 0"/><geometry><box size="1.699816 0.764989 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="3.381243 4.30346 0.25" rpy="0 0 0"/><geometry><box size="1.699816 4.01559 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="3.381243 4.30346 0.25" rpy="0 0 0"/><geometry><box size="1.699816 4.01559 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="3.381243 8.088993 0.25" rpy="0 0 0"/><geometry><box size="1.699816 2.113264 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="3.381243 8.088993 0.25" rpy="0 0 0"/><geometry><box size="1.699816 2.113264 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="7.140395 1.389044 0.25" rpy="0 0 0"/><geometry><box size="4.277916 1.030809 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="7.140395 1.389044 0.25" rpy="0 0 0"/><geometry><box size="4.277916 1.030809 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="7.140395 3.860412 0.25" rpy="0 0 0"/><geometry><box size="4.277916 2.633014 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="7.140395 3.860412 0.25" rpy="0 0 0"/><geometry><box size="4.277916 2.633014 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="7.140395 7.467113 0.25" rpy="0 0 0"/><geometry><box size="4.277916 3.363519 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="7.140395 7.467113 0.25" rpy="0 0 0"/><geometry><box size="4.277916 3.363519 0.5"/></geometry></collision>
  </link>
</robot>
