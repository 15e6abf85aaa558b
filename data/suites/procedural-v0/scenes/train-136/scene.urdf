<?xml version="1.0"?>
<!-- scenebench scene train-136 (open-v0, seed 136, hash 394ff7fb320e3a9d) -->
<robot name="scene_train-136">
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
    <visual name="box_004"><origin xyz="3.742506 8.292618 0.25" rpy="0 0 0.365935"/><geometry><box size="0.389209 0.349157 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="3.742506 8.292618 0.25" rpy="0 0 0.365935"/><geometry><box size="0.389209 0.349157 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.816556 8.030733 0.25" rpy="0 0 0.671921"/><geometry><box size="0.654319 0.961918 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.816556 8.030733 0.25" rpy="0 0 0.671921"/><geometry><box size="0.654319 0.961918 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="4.990782 5.880434 0.25" rpy="0 0 0.423076"/><geometry><box size="0.665189 0.407514 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="4.990782 5.880434 0.25" rpy="0 0 0.423076"/><geometry><box size="0.665189 0.407514 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="6.5088 1.828489 0.25" rpy="0 0 0.866836"/><geometry><box size="0.737905 0.801713 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="6.5088 1.828489 0.25" rpy="0 0 0.866836"/><geometry><box size="0.737905 0.801713 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="7.337118 5.939426 0.25" rpy="0 0 0.363682"/><geometry><box size="0.970919 0.964695 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="7.337118 5.939426 0.25" rpy="0 0 0.363682"/><geometry><box size="0.970919 0.964695 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="1.594061 1.77485 0.25" rpy="0 0 1.681012"/><geometry><box size="0.80925 0.697519 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="1.594061 1.77485 0.25" rpy="0 0 1.681012"/><geometry><box size="0.80925 0.697519 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="1.851759 4.052831 0.25" rpy="0 0 0.210857"/><geometry><box size="0.424206 0.908585 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="1.851759 4.052831 0.25" rpy="0 0 0.210857"/><geometry><box size="0.424206 0.908585 0.5"/></geometry></collision>
  </link>
</robot>
