<?xml version="1.0"?>
<!-- scenebench scene test-036 (corridors-v0, seed 20036, hash 7fe7bc3a81b3b6af) -->
<robot name="scene_test-036">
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
    <visual name="box_004"><origin xyz="2.358953 2.032152 0.25" rpy="0 0 0"/><geometry><box size="3.025794 2.573042 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.358953 2.032152 0.25" rpy="0 0 0"/><geometry><box size="3.025794 2.573042 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.358953 5.548091 0.25" rpy="0 0 0"/><geometry><box size="3.025794 2.982835 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.358953 5.548091 0.25" rpy="0 0 0"/><geometry><box size="3.025794 2.982835 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.358953 8.431442 0.25" rpy="0 0 0"/><geometry><box size="3.025794 1.539005 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.358953 8.431442 0.25" rpy="0 0 0"/><geometry><box size="3.025794 1.539005 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="5.805859 1.976542 0.25" rpy="0 0 0"/><geometry><box size="2.282175 2.204908 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="5.805859 1.976542 0.25" rpy="0 0 0"/><geometry><box size="2.282175 2.204908 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="5.805859 4.591525 0.25" rpy="0 0 0"/><geometry><box size="2.282175 1.661089 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="5.805859 4.591525 0.25" rpy="0 0 0"/><geometry><box size="2.282175 1.661089 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="5.805859 7.686299 0.25" rpy="0 0 0"/><geometry><box size="2.282175 2.980194 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="5.805859 7.686299 0.25" rpy="0 0 0"/><geometry><box size="2.282175 2.980194 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.435898 1.762903 0.25" rpy="0 0 0"/><geometry><box size="1.583108 1.751171 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.435898 1.762903 0.25" rpy="0 0 0"/><geometry><box size="1.583108 1.751171 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="8.435898 4.512318 0.25" rpy="0 0 0"/><geometry><box size="1.583108 2.343065 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="8.435898 4.512318 0.25" rpy="0 0 0"/><geometry><box size="1.583108 2.343065 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="8.435898 7.792855 0.25" rpy="0 0 0"/><geometry><box size="1.583108 2.63787 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="8.435898 7.792855 0.25" rpy="0 0 0"/><geometry><box size="1.583108 2.63787 0.5"/></geometry></collision>
  </link>
</robot>
