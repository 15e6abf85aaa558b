<?xml version="1.0"?>
<!-- scenebench scene train-134 (cellular-v0, seed 134, hash f87de04877903aec) -->
<robot name="scene_train-134">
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
    <visual name="box_004"><origin xyz="2.625 9.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.625 9.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="5.75 9.375 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="5.75 9.375 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.125 9 0.25" rpy="0 0 0"/><geometry><box size="0.75 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.125 9 0.25" rpy="0 0 0"/><geometry><box size="0.75 0.5 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="2.875 9 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="2.875 9 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="6 9.125 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="6 9.125 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="6.625 8.625 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="6.625 8.625 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="2.125 8.625 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="2.125 8.625 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="6.375 8.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="6.375 8.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="6.875 8.625 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="6.875 8.625 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="7.875 8.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="7.875 8.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="8.625 8.5 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="8.625 8.5 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="1 8.375 0.25" rpy="0 0 0"/><geometry><box size="1 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="1 8.375 0.25" rpy="0 0 0"/><geometry><box size="1 0.25 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="7.625 8.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="7.625 8.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="8.25 8.25 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="8.25 8.25 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.5 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="8.875 8.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="8.875 8.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="1.25 8.125 0.25" rpy="0 0 0"/><geometry><box size="1 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="1.25 8.125 0.25" rpy="0 0 0"/><geometry><box size="1 0.25 0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="6.125 8.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="6.125 8.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="1.5 7.875 0.25" rpy="0 0 0"/><geometry><box size="1 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="1.5 7.875 0.25" rpy="0 0 0"/><geometry><box size="1 0.25 0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="8.125 7.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="8.125 7.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="1.375 7.625 0.25" rpy="0 0 0"/><geometry><box size="0.75 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="1.375 7.625 0.25" rpy="0 0 0"/><geometry><box size="0.75 0.25 0.5"/></geometry></collision>
    <visual name="box_024"><origin xyz="1.375 7.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_024"><origin xyz="1.375 7.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_025"><origin xyz="8.125 7.375 0.25" rpy="0 0 0"/><geometry><box size="0.75 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_025"><origin xyz="8.125 7.375 0.25" rpy="0 0 0"/><geometry><box size="0.75 0.25 0.5"/></geometry></collision>
    <visual name="box_026"><origin xyz="3 7 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_026"><origin xyz="3 7 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.5 0.5"/></geometry></collision>
    <visual name="box_027"><origin xyz="5.625 6.75 0.25" rpy="0 0 0"/><geometry><box size="0.25 1 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_027"><origin xyz="5.625 6.75 0.25" rpy="0 0 0"/><geometry><box size="0.25 1 0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="8.125 7.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="8.125 7.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="5.375 6.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="5.375 6.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="5.875 6.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 1.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="5.875 6.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 1.25 0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="6.25 6.25 0.25" rpy="0 0 0"/><geometry><box size="0.5 1 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="6.25 6.25 0.25" rpy="0 0 0"/><geometry><box size="0.5 1 0.5"/></geometry></collision>
    <visual name="box_032"><origin xyz="7.375 6.25 0.25" rpy="0 0 0"/><geometry><box size="0.25 1 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_032"><origin xyz="7.375 6.25 0.25" rpy="0 0 0"/><geometry><box size="0.25 1 0.5"/></geometry></collision>
    <visual name="box_033"><origin xyz="0.75 6.375 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_033"><origin xyz="0.75 6.375 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry></collision>
    <visual name="box_034"><origin xyz="7.125 6.25 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_034"><origin xyz="7.125 6.25 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry></collision>
    <visual name="box_035"><origin xyz="7.625 5.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 2.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_035"><origin xyz="7.625 5.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 2.25 0.5"/></geometry></collision>
    <visual name="box_036"><origin xyz="1 5.625 0.25" rpy="0 0 0"/><geometry><box size="0.5 1.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_036"><origin xyz="1 5.625 0.25" rpy="0 0 0"/><geometry><box size="0.5 1.25 0.5"/></geometry></collision>
    <visual name="box_037"><origin xyz="2.75 5.625 0.25" rpy="0 0 0"/><geometry><box size="0.5 1.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_037"><origin xyz="2.75 5.625 0.25" rpy="0 0 0"/><geometry><box size="0.5 1.25 0.5"/></geometry></collision>
    <visual name="box_038"><origin xyz="7.875 5.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 1.75 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_038"><origin xyz="7.875 5.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 1.75 0.5"/></geometry></collision>
    <visual name="box_039"><origin xyz="3.25 5.75 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_039"><origin xyz="3.25 5.75 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.5 0.5"/></geometry></collision>
    <visual name="box_040"><origin xyz="0.625 5.25 0.25" rpy="0 0 0"/><geometry><box size="0.25 1 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_040"><origin xyz="0.625 5.25 0.25" rpy="0 0 0"/><geometry><box size="0.25 1 0.5"/></geometry></collision>
    <visual name="box_041"><origin xyz="2.375 5.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_041"><origin xyz="2.375 5.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry></collision>
    <visual name="box_042"><origin xyz="4.875 5.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_042"><origin xyz="4.875 5.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry></collision>
    <visual name="box_043"><origin xyz="8.125 5.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 1.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_043"><origin xyz="8.125 5.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 1.25 0.5"/></geometry></collision>
    <visual name="box_044"><origin xyz="1.375 5.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_044"><origin xyz="1.375 5.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_045"><origin xyz="2.125 5.25 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_045"><origin xyz="2.125 5.25 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry></collision>
    <visual name="box_046"><origin xyz="3.125 5.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_046"><origin xyz="3.125 5.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_047"><origin xyz="4.5 5.125 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.75 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_047"><origin xyz="4.5 5.125 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.75 0.5"/></geometry></collision>
    <visual name="box_048"><origin xyz="8.375 4.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 1.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_048"><origin xyz="8.375 4.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 1.25 0.5"/></geometry></collision>
    <visual name="box_049"><origin xyz="8.625 4.75 0.25" rpy="0 0 0"/><geometry><box size="0.25 1 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_049"><origin xyz="8.625 4.75 0.25" rpy="0 0 0"/><geometry><box size="0.25 1 0.5"/></geometry></collision>
    <visual name="box_050"><origin xyz="4.125 4.75 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_050"><origin xyz="4.125 4.75 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry></collision>
    <visual name="box_051"><origin xyz="9 4.875 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_051"><origin xyz="9 4.875 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry></collision>
    <visual name="box_052"><origin xyz="4.375 4.625 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_052"><origin xyz="4.375 4.625 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_053"><origin xyz="6.25 4.125 0.25" rpy="0 0 0"/><geometry><box size="0.5 1.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_053"><origin xyz="6.25 4.125 0.25" rpy="0 0 0"/><geometry><box size="0.5 1.25 0.5"/></geometry></collision>
    <visual name="box_054"><origin xyz="8.875 4.625 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_054"><origin xyz="8.875 4.625 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_055"><origin xyz="3.125 4.25 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_055"><origin xyz="3.125 4.25 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry></collision>
    <visual name="box_056"><origin xyz="6.625 4.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_056"><origin xyz="6.625 4.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_057"><origin xyz="7.375 4.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_057"><origin xyz="7.375 4.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_058"><origin xyz="3.375 4.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_058"><origin xyz="3.375 4.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_059"><origin xyz="5.875 4.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_059"><origin xyz="5.875 4.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_060"><origin xyz="1.125 3.5 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_060"><origin xyz="1.125 3.5 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry></collision>
    <visual name="box_061"><origin xyz="1.375 3.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_061"><origin xyz="1.375 3.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_062"><origin xyz="5.5 2.875 0.25" rpy="0 0 0"/><geometry><box size="0.5 1.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_062"><origin xyz="5.5 2.875 0.25" rpy="0 0 0"/><geometry><box size="0.5 1.25 0.5"/></geometry></collision>
    <visual name="box_063"><origin xyz="6.75 3.25 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_063"><origin xyz="6.75 3.25 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.5 0.5"/></geometry></collision>
    <visual name="box_064"><origin xyz="8.75 2.5 0.25" rpy="0 0 0"/><geometry><box size="0.5 2 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_064"><origin xyz="8.75 2.5 0.25" rpy="0 0 0"/><geometry><box size="0.5 2 0.5"/></geometry></collision>
    <visual name="box_065"><origin xyz="2.625 2 0.25" rpy="0 0 0"/><geometry><box size="0.25 2.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_065"><origin xyz="2.625 2 0.25" rpy="0 0 0"/><geometry><box size="0.25 2.5 0.5"/></geometry></collision>
    <visual name="box_066"><origin xyz="8.375 2.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 1.75 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_066"><origin xyz="8.375 2.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 1.75 0.5"/></geometry></collision>
    <visual name="box_067"><origin xyz="9.125 2.75 0.25" rpy="0 0 0"/><geometry><box size="0.25 1 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_067"><origin xyz="9.125 2.75 0.25" rpy="0 0 0"/><geometry><box size="0.25 1 0.5"/></geometry></collision>
    <visual name="box_068"><origin xyz="2.25 2.375 0.25" rpy="0 0 0"/><geometry><box size="0.5 1.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_068"><origin xyz="2.25 2.375 0.25" rpy="0 0 0"/><geometry><box size="0.5 1.25 0.5"/></geometry></collision>
    <visual name="box_069"><origin xyz="2.875 1.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 2.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_069"><origin xyz="2.875 1.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 2.25 0.5"/></geometry></collision>
    <visual name="box_070"><origin xyz="5.125 2.625 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_070"><origin xyz="5.125 2.625 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry></collision>
    <visual name="box_071"><origin xyz="8.125 2.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 1.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_071"><origin xyz="8.125 2.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 1.25 0.5"/></geometry></collision>
    <visual name="box_072"><origin xyz="9.375 2.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_072"><origin xyz="9.375 2.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_073"><origin xyz="1.875 2.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 1.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_073"><origin xyz="1.875 2.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 1.25 0.5"/></geometry></collision>
    <visual name="box_074"><origin xyz="3.625 2.625 0.25" rpy="0 0 0"/><geometry><box size="1.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_074"><origin xyz="3.625 2.625 0.25" rpy="0 0 0"/><geometry><box size="1.25 0.25 0.5"/></geometry></collision>
    <visual name="box_075"><origin xyz="4.75 2.625 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_075"><origin xyz="4.75 2.625 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry></collision>
    <visual name="box_076"><origin xyz="3.5 2 0.25" rpy="0 0 0"/><geometry><box size="1 1 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_076"><origin xyz="3.5 2 0.25" rpy="0 0 0"/><geometry><box size="1 1 0.5"/></geometry></collision>
    <visual name="box_077"><origin xyz="4.875 2.25 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_077"><origin xyz="4.875 2.25 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry></collision>
    <visual name="box_078"><origin xyz="5.875 2.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_078"><origin xyz="5.875 2.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry></collision>
    <visual name="box_079"><origin xyz="5.625 2.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_079"><origin xyz="5.625 2.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_080"><origin xyz="4.125 1.75 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_080"><origin xyz="4.125 1.75 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry></collision>
    <visual name="box_081"><origin xyz="2.375 1.625 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_081"><origin xyz="2.375 1.625 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_082"><origin xyz="6.875 1.5 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_082"><origin xyz="6.875 1.5 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry></collision>
    <visual name="box_083"><origin xyz="3.125 1.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_083"><origin xyz="3.125 1.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_084"><origin xyz="5.875 1.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_084"><origin xyz="5.875 1.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry></collision>
    <visual name="box_085"><origin xyz="7.125 1 0.25" rpy="0 0 0"/><geometry><box size="0.25 1 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_085"><origin xyz="7.125 1 0.25" rpy="0 0 0"/><geometry><box size="0.25 1 0.5"/></geometry></collision>
    <visual name="box_086"><origin xyz="5.5 0.875 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.75 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_086"><origin xyz="5.5 0.875 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.75 0.5"/></geometry></collision>
    <visual name="box_087"><origin xyz="6.125 1.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_087"><origin xyz="6.125 1.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_088"><origin xyz="7.375 1 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_088"><origin xyz="7.375 1 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry></collision>
    <visual name="box_089"><origin xyz="8.25 1.125 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_089"><origin xyz="8.25 1.125 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry></collision>
    <visual name="box_090"><origin xyz="9.375 1 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_090"><origin xyz="9.375 1 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry></collision>
    <visual name="box_091"><origin xyz="2.375 0.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_091"><origin xyz="2.375 0.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_092"><origin xyz="8.375 0.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_092"><origin xyz="8.375 0.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_093"><origin xyz="9.125 0.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_093"><origin xyz="9.125 0.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_094"><origin xyz="5.125 0.625 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_094"><origin xyz="5.125 0.625 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
  </link>
</robot>
