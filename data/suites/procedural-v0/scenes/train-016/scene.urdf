<?xml version="1.0"?>
<!-- scenebench scene train-016 (open-v0, seed 16, hash 6008c64b897ee63b) -->
<robot name="scene_train-016">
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
    <visual name="box_004"><origin xyz="3.51118 6.190789 0.25" rpy="0 0 0.295542"/><geometry><box size="0.696842 0.601521 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="3.51118 6.190789 0.25" rpy="0 0 0.295542"/><geometry><box size="0.696842 0.601521 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="3.970124 2.824353 0.25" rpy="0 0 0.513927"/><geometry><box size="0.989489 0.764307 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="3.970124 2.824353 0.25" rpy="0 0 0.513927"/><geometry><box size="0.989489 0.764307 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="6.757283 5.802168 0.25" rpy="0 0 1.299361"/><geometry><box size="0.569319 0.838591 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="6.757283 5.802168 0.25" rpy="0 0 1.299361"/><geometry><box size="0.569319 0.838591 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="7.958941 1.559528 0.25" rpy="0 0 2.117358"/><geometry><box size="0.353566 0.810919 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="7.958941 1.559528 0.25" rpy="0 0 2.117358"/><geometry><box size="0.353566 0.810919 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="1.509534 2.072874 0.25" rpy="0 0 2.103739"/><geometry><box size="0.545899 0.523353 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="1.509534 2.072874 0.25" rpy="0 0 2.103739"/><geometry><box size="0.545899 0.523353 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="5.03042 7.648745 0.25" rpy="0 0 1.92993"/><geometry><box size="0.437769 0.622173 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="5.03042 7.648745 0.25" rpy="0 0 1.92993"/><geometry><box size="0.437769 0.622173 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="7.51381 3.556393 0.25" rpy="0 0 0.505462"/><geometry><box size="0.969121 0.362064 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="7.51381 3.556393 0.25" rpy="0 0 0.505462"/><geometry><box size="0.969121 0.362064 0.5"/></geometry></collision>
  </link>
</robot>
