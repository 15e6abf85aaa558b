<?xml version="1.0"?>
<!-- scenebench scene train-040 (open-v0, seed 40, hash 0e98dba77884e25e) -->
<robot name="scene_train-040">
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
    <visual name="box_004"><origin xyz="5.998451 7.260152 0.25" rpy="0 0 1.063086"/><geometry><box size="0.945678 0.632978 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.998451 7.260152 0.25" rpy="0 0 1.063086"/><geometry><box size="0.945678 0.632978 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="7.912965 1.783526 0.25" rpy="0 0 2.438648"/><geometry><box size="0.52349 0.447844 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="7.912965 1.783526 0.25" rpy="0 0 2.438648"/><geometry><box size="0.52349 0.447844 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="5.415177 3.825216 0.25" rpy="0 0 1.663918"/><geometry><box size="0.397999 0.55903 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="5.415177 3.825216 0.25" rpy="0 0 1.663918"/><geometry><box size="0.397999 0.55903 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="3.375611 2.478291 0.25" rpy="0 0 0.954836"/><geometry><box size="0.593032 0.65882 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="3.375611 2.478291 0.25" rpy="0 0 0.954836"/><geometry><box size="0.593032 0.65882 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="6.096564 1.696391 0.25" rpy="0 0 1.766209"/><geometry><box size="0.515241 0.378472 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="6.096564 1.696391 0.25" rpy="0 0 1.766209"/><geometry><box size="0.515241 0.378472 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.271235 4.679721 0.25" rpy="0 0 1.902627"/><geometry><box size="0.531242 0.61018 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.271235 4.679721 0.25" rpy="0 0 1.902627"/><geometry><box size="0.531242 0.61018 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="3.135863 5.807753 0.25" rpy="0 0 3.104716"/><geometry><box size="0.984841 0.545336 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="3.135863 5.807753 0.25" rpy="0 0 3.104716"/><geometry><box size="0.984841 0.545336 0.5"/></geometry></collision>
  </link>
</robot>
