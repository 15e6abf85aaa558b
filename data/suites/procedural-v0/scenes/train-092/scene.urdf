<?xml version="1.0"?>
<!-- scenebench scene train-092 (corridors-v0, seed 92, hash e905890250333345) -->
<robot name="scene_train-092">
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
    <visual name="box_004"><origin xyz="1.749289 1.669732 0.25" rpy="0 0 0"/><geometry><box size="2.278406 2.154417 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.749289 1.669732 0.25" rpy="0 0 0"/><geometry><box size="2.278406 2.154417 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.749289 3.955906 0.25" rpy="0 0 0"/><geometry><box size="2.278406 1.425914 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.749289 3.955906 0.25" rpy="0 0 0"/><geometry><box size="2.278406 1.425914 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.749289 6.011046 0.25" rpy="0 0 0"/><geometry><box size="2.278406 1.647852 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.749289 6.011046 0.25" rpy="0 0 0"/><geometry><box size="2.278406 1.647852 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="1.749289 8.38237 0.25" rpy="0 0 0"/><geometry><box size="2.278406 2.129698 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="1.749289 8.38237 0.25" rpy="0 0 0"/><geometry><box size="2.278406 2.129698 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.006298 1.964817 0.25" rpy="0 0 0"/><geometry><box size="1.320441 2.640094 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.006298 1.964817 0.25" rpy="0 0 0"/><geometry><box size="1.320441 2.640094 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="4.006298 5.923405 0.25" rpy="0 0 0"/><geometry><box size="1.320441 1.030021 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="4.006298 5.923405 0.25" rpy="0 0 0"/><geometry><box size="1.320441 1.030021 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="5.754268 1.691589 0.25" rpy="0 0 0"/><geometry><box size="1.205437 2.172854 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="5.754268 1.691589 0.25" rpy="0 0 0"/><geometry><box size="1.205437 2.172854 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="5.754268 4.471447 0.25" rpy="0 0 0"/><geometry><box size="1.205437 2.434699 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="5.754268 4.471447 0.25" rpy="0 0 0"/><geometry><box size="1.205437 2.434699 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="5.754268 7.101073 0.25" rpy="0 0 0"/><geometry><box size="1.205437 1.864432 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="5.754268 7.101073 0.25" rpy="0 0 0"/><geometry><box size="1.205437 1.864432 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="5.754268 8.933182 0.25" rpy="0 0 0"/><geometry><box size="1.205437 0.888491 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="5.754268 8.933182 0.25" rpy="0 0 0"/><geometry><box size="1.205437 0.888491 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="8.143275 1.379927 0.25" rpy="0 0 0"/><geometry><box size="2.605854 1.460423 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="8.143275 1.379927 0.25" rpy="0 0 0"/><geometry><box size="2.605854 1.460423 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="8.143275 4.920299 0.25" rpy="0 0 0"/><geometry><box size="2.605854 1.899723 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="8.143275 4.920299 0.25" rpy="0 0 0"/><geometry><box size="2.605854 1.899723 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="8.143275 7.890561 0.25" rpy="0 0 0"/><geometry><box size="2.605854 3.069455 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="8.143275 7.890561 0.25" rpy="0 0 0"/><geometry><box size="2.605854 3.069455 0.5"/></geometry></collision>
  </link>
</robot>
