<?xml version="1.0"?>
<!-- scenebench scene train-084 (corridors-v0, seed 84, hash 0b7888447345c713) -->
<robot name="scene_train-084">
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
    <visual name="box_004"><origin xyz="2.375045 1.215769 0.25" rpy="0 0 0"/><geometry><box size="3.057251 0.945147 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.375045 1.215769 0.25" rpy="0 0 0"/><geometry><box size="3.057251 0.945147 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.375045 3.040425 0.25" rpy="0 0 0"/><geometry><box size="3.057251 1.350781 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.375045 3.040425 0.25" rpy="0 0 0"/><geometry><box size="3.057251 1.350781 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.375045 6.818739 0.25" rpy="0 0 0"/><geometry><box size="3.057251 4.839522 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.375045 6.818739 0.25" rpy="0 0 0"/><geometry><box size="3.057251 4.839522 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="5.530424 2.637398 0.25" rpy="0 0 0"/><geometry><box size="1.693424 3.772473 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="5.530424 2.637398 0.25" rpy="0 0 0"/><geometry><box size="1.693424 3.772473 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="5.530424 6.533223 0.25" rpy="0 0 0"/><geometry><box size="1.693424 2.52599 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="5.530424 6.533223 0.25" rpy="0 0 0"/><geometry><box size="1.693424 2.52599 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="5.530424 8.85704 0.25" rpy="0 0 0"/><geometry><box size="1.693424 0.79717 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="5.530424 8.85704 0.25" rpy="0 0 0"/><geometry><box size="1.693424 0.79717 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.125103 1.961842 0.25" rpy="0 0 0"/><geometry><box size="1.99622 2.336973 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.125103 1.961842 0.25" rpy="0 0 0"/><geometry><box size="1.99622 2.336973 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="8.125103 5.331374 0.25" rpy="0 0 0"/><geometry><box size="1.99622 3.073479 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="8.125103 5.331374 0.25" rpy="0 0 0"/><geometry><box size="1.99622 3.073479 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="8.125103 8.344529 0.25" rpy="0 0 0"/><geometry><box size="1.99622 1.512082 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="8.125103 8.344529 0.25" rpy="0 0 0"/><geometry><box size="1.99622 1.512082 0.5"/></geometry></collision>
  </link>
</robot>
