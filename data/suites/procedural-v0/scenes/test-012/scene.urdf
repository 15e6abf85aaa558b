<?xml version="1.0"?>
<!-- scenebench scene test-012 (corridors-v0, seed 20012, hash 253d516031ffdd02) -->
<robot name="scene_test-012">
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
    <visual name="box_004"><origin xyz="1.852255 2.461672 0.25" rpy="0 0 0"/><geometry><box size="2.29216 3.227352 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.852255 2.461672 0.25" rpy="0 0 0"/><geometry><box size="2.29216 3.227352 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.852255 5.691598 0.25" rpy="0 0 0"/><geometry><box size="2.29216 1.933532 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.852255 5.691598 0.25" rpy="0 0 0"/><geometry><box size="2.29216 1.933532 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.852255 8.314426 0.25" rpy="0 0 0"/><geometry><box size="2.29216 1.962537 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.852255 8.314426 0.25" rpy="0 0 0"/><geometry><box size="2.29216 1.962537 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="4.573543 1.258396 0.25" rpy="0 0 0"/><geometry><box size="1.812894 0.939961 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="4.573543 1.258396 0.25" rpy="0 0 0"/><geometry><box size="1.812894 0.939961 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.573543 3.544041 0.25" rpy="0 0 0"/><geometry><box size="1.812894 2.243396 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.573543 3.544041 0.25" rpy="0 0 0"/><geometry><box size="1.812894 2.243396 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="4.573543 7.279356 0.25" rpy="0 0 0"/><geometry><box size="1.812894 3.745652 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="4.573543 7.279356 0.25" rpy="0 0 0"/><geometry><box size="1.812894 3.745652 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="7.64107 1.840934 0.25" rpy="0 0 0"/><geometry><box size="2.928492 2.244403 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="7.64107 1.840934 0.25" rpy="0 0 0"/><geometry><box size="2.928492 2.244403 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="7.64107 4.419129 0.25" rpy="0 0 0"/><geometry><box size="2.928492 1.67818 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="7.64107 4.419129 0.25" rpy="0 0 0"/><geometry><box size="2.928492 1.67818 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="7.64107 7.524864 0.25" rpy="0 0 0"/><geometry><box size="2.928492 3.189605 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="7.64107 7.524864 0.25" rpy="0 0 0"/><geometry><box size="2.928492 3.189605 0.5"/></geometry></collision>
  </link>
</robot>
