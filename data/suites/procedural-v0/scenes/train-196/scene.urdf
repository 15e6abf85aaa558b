<?xml version="1.0"?>
<!-- scenebench scene train-196 (corridors-v0, seed 196, hash e455bb56ec305faf) -->
<robot name="scene_train-196">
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
    <visual name="box_004"><origin xyz="1.911245 1.981412 0.25" rpy="0 0 0"/><geometry><box size="1.669672 1.790735 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.911245 1.981412 0.25" rpy="0 0 0"/><geometry><box size="1.669672 1.790735 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.911245 4.819988 0.25" rpy="0 0 0"/><geometry><box size="1.669672 1.954487 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.911245 4.819988 0.25" rpy="0 0 0"/><geometry><box size="1.669672 1.954487 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.911245 7.843469 0.25" rpy="0 0 0"/><geometry><box size="1.669672 2.250617 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.911245 7.843469 0.25" rpy="0 0 0"/><geometry><box size="1.669672 2.250617 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="4.682319 7.518084 0.25" rpy="0 0 0"/><geometry><box size="2.105655 2.916309 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="4.682319 7.518084 0.25" rpy="0 0 0"/><geometry><box size="2.105655 2.916309 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="7.797658 4.400759 0.25" rpy="0 0 0"/><geometry><box size="2.234155 2.030607 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="7.797658 4.400759 0.25" rpy="0 0 0"/><geometry><box size="2.234155 2.030607 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="7.797658 7.617049 0.25" rpy="0 0 0"/><geometry><box size="2.234155 2.629439 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="7.797658 7.617049 0.25" rpy="0 0 0"/><geometry><box size="2.234155 2.629439 0.5"/></geometry></collision>
  </link>
</robot>
