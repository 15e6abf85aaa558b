<?xml version="1.0"?>
<!-- scenebench scene train-076 (corridors-v0, seed 76, hash 14c3a56170b8237b) -->
<robot name="scene_train-076">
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
    <visual name="box_004"><origin xyz="2.067213 2.164702 0.25" rpy="0 0 0"/><geometry><box size="2.011893 2.453669 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.067213 2.164702 0.25" rpy="0 0 0"/><geometry><box size="2.011893 2.453669 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.067213 4.83738 0.25" rpy="0 0 0"/><geometry><box size="2.011893 1.269002 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.067213 4.83738 0.25" rpy="0 0 0"/><geometry><box size="2.011893 1.269002 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.067213 7.6906 0.25" rpy="0 0 0"/><geometry><box size="2.011893 2.707455 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.067213 7.6906 0.25" rpy="0 0 0"/><geometry><box size="2.011893 2.707455 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="4.892074 2.168158 0.25" rpy="0 0 0"/><geometry><box size="1.643622 2.174197 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="4.892074 2.168158 0.25" rpy="0 0 0"/><geometry><box size="1.643622 2.174197 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.892074 4.650443 0.25" rpy="0 0 0"/><geometry><box size="1.643622 1.049584 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.892074 4.650443 0.25" rpy="0 0 0"/><geometry><box size="1.643622 1.049584 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="4.892074 7.508679 0.25" rpy="0 0 0"/><geometry><box size="1.643622 2.995863 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="4.892074 7.508679 0.25" rpy="0 0 0"/><geometry><box size="1.643622 2.995863 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="7.803094 1.427443 0.25" rpy="0 0 0"/><geometry><box size="2.305457 1.022996 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="7.803094 1.427443 0.25" rpy="0 0 0"/><geometry><box size="2.305457 1.022996 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="7.803094 4.620988 0.25" rpy="0 0 0"/><geometry><box size="2.305457 3.50637 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="7.803094 4.620988 0.25" rpy="0 0 0"/><geometry><box size="2.305457 3.50637 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="7.803094 8.151975 0.25" rpy="0 0 0"/><geometry><box size="2.305457 1.847471 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="7.803094 8.151975 0.25" rpy="0 0 0"/><geometry><box size="2.305457 1.847471 0.5"/></geometry></collision>
  </link>
</robot>
