<?xml version="1.0"?>
<!-- scenebench scene train-012 (corridors-v0, seed 12, hash e9c5d2b3c93a2a8d) -->
<robot name="scene_train-012">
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
    <visual name="box_004"><origin xyz="2.73599 1.394589 0.25" rpy="0 0 0"/><geometry><box size="3.971651 1.388047 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.73599 1.394589 0.25" rpy="0 0 0"/><geometry><box size="3.971651 1.388047 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.73599 4.584614 0.25" rpy="0 0 0"/><geometry><box size="3.971651 3.575419 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.73599 4.584614 0.25" rpy="0 0 0"/><geometry><box size="3.971651 3.575419 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.73599 8.121052 0.25" rpy="0 0 0"/><geometry><box size="3.971651 2.254715 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.73599 8.121052 0.25" rpy="0 0 0"/><geometry><box size="3.971651 2.254715 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="6.177847 2.187453 0.25" rpy="0 0 0"/><geometry><box size="1.33336 2.622805 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="6.177847 2.187453 0.25" rpy="0 0 0"/><geometry><box size="1.33336 2.622805 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="6.177847 4.853534 0.25" rpy="0 0 0"/><geometry><box size="1.33336 1.483616 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="6.177847 4.853534 0.25" rpy="0 0 0"/><geometry><box size="1.33336 1.483616 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="6.177847 7.776417 0.25" rpy="0 0 0"/><geometry><box size="1.33336 2.78747 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="6.177847 7.776417 0.25" rpy="0 0 0"/><geometry><box size="1.33336 2.78747 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.373266 1.747691 0.25" rpy="0 0 0"/><geometry><box size="1.781751 2.08729 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.373266 1.747691 0.25" rpy="0 0 0"/><geometry><box size="1.781751 2.08729 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="8.373266 4.926144 0.25" rpy="0 0 0"/><geometry><box size="1.781751 2.691377 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="8.373266 4.926144 0.25" rpy="0 0 0"/><geometry><box size="1.781751 2.691377 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="8.373266 8.039414 0.25" rpy="0 0 0"/><geometry><box size="1.781751 2.281127 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="8.373266 8.039414 0.25" rpy="0 0 0"/><geometry><box size="1.781751 2.281127 0.5"/></geometry></collision>
  </link>
</robot>
