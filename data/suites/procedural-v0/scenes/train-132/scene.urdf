<?xml version="1.0"?>
<!-- scenebench scene train-132 (corridors-v0, seed 132, hash 80caf4e751719bd8) -->
<robot name="scene_train-132">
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
    <visual name="box_004"><origin xyz="2.368946 1.476254 0.25" rpy="0 0 0"/><geometry><box size="3.280851 1.157788 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.368946 1.476254 0.25" rpy="0 0 0"/><geometry><box size="3.280851 1.157788 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.368946 4.861229 0.25" rpy="0 0 0"/><geometry><box size="3.280851 4.025279 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.368946 4.861229 0.25" rpy="0 0 0"/><geometry><box size="3.280851 4.025279 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.368946 8.308923 0.25" rpy="0 0 0"/><geometry><box size="3.280851 1.587445 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.368946 8.308923 0.25" rpy="0 0 0"/><geometry><box size="3.280851 1.587445 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="6.081663 1.87743 0.25" rpy="0 0 0"/><geometry><box size="2.622718 2.033626 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="6.081663 1.87743 0.25" rpy="0 0 0"/><geometry><box size="2.622718 2.033626 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="6.081663 5.305027 0.25" rpy="0 0 0"/><geometry><box size="2.622718 3.306375 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="6.081663 5.305027 0.25" rpy="0 0 0"/><geometry><box size="2.622718 3.306375 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.632792 2.710489 0.25" rpy="0 0 0"/><geometry><box size="0.981467 3.849372 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.632792 2.710489 0.25" rpy="0 0 0"/><geometry><box size="0.981467 3.849372 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.632792 8.793951 0.25" rpy="0 0 0"/><geometry><box size="0.981467 0.715329 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.632792 8.793951 0.25" rpy="0 0 0"/><geometry><box size="0.981467 0.715329 0.5"/></geometry></collision>
  </link>
</robot>
