<?xml version="1.0"?>
<!-- scenebench scene test-028 (corridors-v0, seed 20028, hash 131245ac80e57881) -->
<robot name="scene_test-028">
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
    <visual name="box_004"><origin xyz="1.947501 1.516956 0.25" rpy="0 0 0"/><geometry><box size="2.022822 1.069966 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.947501 1.516956 0.25" rpy="0 0 0"/><geometry><box size="2.022822 1.069966 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.947501 7.974723 0.25" rpy="0 0 0"/><geometry><box size="2.022822 2.229279 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.947501 7.974723 0.25" rpy="0 0 0"/><geometry><box size="2.022822 2.229279 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="4.262953 1.310352 0.25" rpy="0 0 0"/><geometry><box size="0.743809 0.572151 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="4.262953 1.310352 0.25" rpy="0 0 0"/><geometry><box size="0.743809 0.572151 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="4.262953 4.634723 0.25" rpy="0 0 0"/><geometry><box size="0.743809 4.433509 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="4.262953 4.634723 0.25" rpy="0 0 0"/><geometry><box size="0.743809 4.433509 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.262953 8.32372 0.25" rpy="0 0 0"/><geometry><box size="0.743809 1.180435 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.262953 8.32372 0.25" rpy="0 0 0"/><geometry><box size="0.743809 1.180435 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="7.304863 1.71608 0.25" rpy="0 0 0"/><geometry><box size="3.4547 1.370281 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="7.304863 1.71608 0.25" rpy="0 0 0"/><geometry><box size="3.4547 1.370281 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="7.304863 4.615918 0.25" rpy="0 0 0"/><geometry><box size="3.4547 2.755334 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="7.304863 4.615918 0.25" rpy="0 0 0"/><geometry><box size="3.4547 2.755334 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="7.304863 7.862898 0.25" rpy="0 0 0"/><geometry><box size="3.4547 2.077971 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="7.304863 7.862898 0.25" rpy="0 0 0"/><geometry><box size="3.4547 2.077971 0.5"/></geometry></collision>
  </link>
</robot>
