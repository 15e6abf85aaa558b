<?xml version="1.0"?>
<!-- scenebench scene train-083 (rooms-v0, seed 83, hash d58e6358be251de4) -->
<robot name="scene_train-083">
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
    <visual name="wall_004"><origin xyz="4.730129 1.121801 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.043601 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.730129 1.121801 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.043601 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.730129 3.687085 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.286968 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.730129 3.687085 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.286968 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="4.730129 5.086954 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.512769 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="4.730129 5.086954 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.512769 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="4.730129 8.321669 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.156662 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="4.730129 8.321669 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.156662 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="0.7707 4.330569 0.25" rpy="0 0 0"/><geometry><box size="1.3414 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="0.7707 4.330569 0.25" rpy="0 0 0"/><geometry><box size="1.3414 0.1 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.535765 4.330569 0.25" rpy="0 0 0"/><geometry><box size="2.388729 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.535765 4.330569 0.25" rpy="0 0 0"/><geometry><box size="2.388729 0.1 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="5.309107 4.330569 0.25" rpy="0 0 0"/><geometry><box size="1.157956 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="5.309107 4.330569 0.25" rpy="0 0 0"/><geometry><box size="1.157956 0.1 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="8.344042 4.330569 0.25" rpy="0 0 0"/><geometry><box size="3.111915 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="8.344042 4.330569 0.25" rpy="0 0 0"/><geometry><box size="3.111915 0.1 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="3.743027 5.939006 0.25" rpy="0 0 0"/><geometry><box size="0.832792 0.544175 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="3.743027 5.939006 0.25" rpy="0 0 0"/><geometry><box size="0.832792 0.544175 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="6.114241 8.805615 0.25" rpy="0 0 0"/><geometry><box size="0.618035 0.555235 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="6.114241 8.805615 0.25" rpy="0 0 0"/><geometry><box size="0.618035 0.555235 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="7.702844 1.63325 0.25" rpy="0 0 0"/><geometry><box size="0.627303 0.875566 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="7.702844 1.63325 0.25" rpy="0 0 0"/><geometry><box size="0.627303 0.875566 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="5.594012 6.973361 0.25" rpy="0 0 0"/><geometry><box size="0.514619 0.612769 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="5.594012 6.973361 0.25" rpy="0 0 0"/><geometry><box size="0.514619 0.612769 0.5"/></geometry></collision>
  </link>
</robot>
