<?xml version="1.0"?>
<!-- scenebench scene dev-036 (corridors-v0, seed 10036, hash 5148fbeae1d11b9b) -->
<robot name="scene_dev-036">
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
    <visual name="box_004"><origin xyz="1.824072 2.674132 0.25" rpy="0 0 0"/><geometry><box size="2.21495 3.736754 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.824072 2.674132 0.25" rpy="0 0 0"/><geometry><box size="2.21495 3.736754 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.824072 5.91141 0.25" rpy="0 0 0"/><geometry><box size="2.21495 1.470364 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.824072 5.91141 0.25" rpy="0 0 0"/><geometry><box size="2.21495 1.470364 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.824072 8.297929 0.25" rpy="0 0 0"/><geometry><box size="2.21495 1.979014 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.824072 8.297929 0.25" rpy="0 0 0"/><geometry><box size="2.21495 1.979014 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="4.538163 2.43586 0.25" rpy="0 0 0"/><geometry><box size="1.817093 3.207096 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="4.538163 2.43586 0.25" rpy="0 0 0"/><geometry><box size="1.817093 3.207096 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.538163 6.055189 0.25" rpy="0 0 0"/><geometry><box size="1.817093 2.524345 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.538163 6.055189 0.25" rpy="0 0 0"/><geometry><box size="1.817093 2.524345 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="4.538163 8.549523 0.25" rpy="0 0 0"/><geometry><box size="1.817093 1.135213 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="4.538163 8.549523 0.25" rpy="0 0 0"/><geometry><box size="1.817093 1.135213 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="7.635619 4.776037 0.25" rpy="0 0 0"/><geometry><box size="3.03432 5.084223 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="7.635619 4.776037 0.25" rpy="0 0 0"/><geometry><box size="3.03432 5.084223 0.5"/></geometry></collision>
  </link>
</robot>
