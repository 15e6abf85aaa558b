<?xml version="1.0"?>
<!-- scenebench scene train-001 (clutter-v0, seed 1, hash d04657ffb24688cb) -->
<robot name="scene_train-001">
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
    <visual name="box_004"><origin xyz="3.155948 4.248599 0.25" rpy="0 0 0"/><geometry><box size="0.684716 0.319291 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="3.155948 4.248599 0.25" rpy="0 0 0"/><geometry><box size="0.684716 0.319291 0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="7.484428 5.373804 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.347107" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="7.484428 5.373804 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.347107" length="0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.093861 2.670671 0.25" rpy="0 0 1.524272"/><geometry><box size="0.986516 0.97316 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.093861 2.670671 0.25" rpy="0 0 1.524272"/><geometry><box size="0.986516 0.97316 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="6.385016 8.455802 0.25" rpy="0 0 2.638566"/><geometry><box size="0.656647 0.657622 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="6.385016 8.455802 0.25" rpy="0 0 2.638566"/><geometry><box size="0.656647 0.657622 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="7.479696 1.549636 0.25" rpy="0 0 0"/><geometry><box size="0.850968 0.434131 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="7.479696 1.549636 0.25" rpy="0 0 0"/><geometry><box size="0.850968 0.434131 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.540578 8.690064 0.25" rpy="0 0 0.02228"/><geometry><box size="0.752005 0.803937 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.540578 8.690064 0.25" rpy="0 0 0.02228"/><geometry><box size="0.752005 0.803937 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="8.288578 2.862403 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.309833" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="8.288578 2.862403 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.309833" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="8.778099 6.571483 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.342129" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="8.778099 6.571483 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.342129" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="2.174412 8.246493 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.356372" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="2.174412 8.246493 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.356372" length="0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="1.850004 3.98331 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.215624" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="1.850004 3.98331 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.215624" length="0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="4.22765 1.138028 0.25" rpy="0 0 0"/><geometry><box size="0.807706 0.757706 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="4.22765 1.138028 0.25" rpy="0 0 0"/><geometry><box size="0.807706 0.757706 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="4.326022 8.599741 0.25" rpy="0 0 0"/><geometry><box size="0.539256 0.680569 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="4.326022 8.599741 0.25" rpy="0 0 0"/><geometry><box size="0.539256 0.680569 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="0.817263 2.626471 0.25" rpy="0 0 0"/><geometry><box size="0.390071 0.563367 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="0.817263 2.626471 0.25" rpy="0 0 0"/><geometry><box size="0.390071 0.563367 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="4.22503 6.616846 0.25" rpy="0 0 0"/><geometry><box size="0.887779 0.808532 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="4.22503 6.616846 0.25" rpy="0 0 0"/><geometry><box size="0.887779 0.808532 0.5"/></geometry></collision>
  </link>
</robot>
