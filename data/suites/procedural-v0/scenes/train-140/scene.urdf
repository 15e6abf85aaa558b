<?xml version="1.0"?>
<!-- scenebench scene train-140 (corridors-v0, seed 140, hash 9720b520f4dc400a) -->
<robot name="scene_train-140">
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
    <visual name="box_004"><origin xyz="2.074382 1.351664 0.25" rpy="0 0 0"/><geometry><box size="2.91524 1.521078 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.074382 1.351664 0.25" rpy="0 0 0"/><geometry><box size="2.91524 1.521078 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.074382 3.275 0.25" rpy="0 0 0"/><geometry><box size="2.91524 1.313664 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.074382 3.275 0.25" rpy="0 0 0"/><geometry><box size="2.91524 1.313664 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.074382 5.916498 0.25" rpy="0 0 0"/><geometry><box size="2.91524 3.044881 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.074382 5.916498 0.25" rpy="0 0 0"/><geometry><box size="2.91524 3.044881 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="2.074382 8.666788 0.25" rpy="0 0 0"/><geometry><box size="2.91524 1.537232 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="2.074382 8.666788 0.25" rpy="0 0 0"/><geometry><box size="2.91524 1.537232 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.555008 1.610367 0.25" rpy="0 0 0"/><geometry><box size="1.021743 2.068133 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.555008 1.610367 0.25" rpy="0 0 0"/><geometry><box size="1.021743 2.068133 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="4.555008 3.803496 0.25" rpy="0 0 0"/><geometry><box size="1.021743 1.227487 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="4.555008 3.803496 0.25" rpy="0 0 0"/><geometry><box size="1.021743 1.227487 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="4.555008 6.405324 0.25" rpy="0 0 0"/><geometry><box size="1.021743 2.880085 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="4.555008 6.405324 0.25" rpy="0 0 0"/><geometry><box size="1.021743 2.880085 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="5.746809 1.245937 0.25" rpy="0 0 0"/><geometry><box size="0.320443 1.205738 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="5.746809 1.245937 0.25" rpy="0 0 0"/><geometry><box size="0.320443 1.205738 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="5.746809 3.372686 0.25" rpy="0 0 0"/><geometry><box size="0.320443 2.031046 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="5.746809 3.372686 0.25" rpy="0 0 0"/><geometry><box size="0.320443 2.031046 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="5.746809 5.980827 0.25" rpy="0 0 0"/><geometry><box size="0.320443 2.216349 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="5.746809 5.980827 0.25" rpy="0 0 0"/><geometry><box size="0.320443 2.216349 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="7.884407 3.501095 0.25" rpy="0 0 0"/><geometry><box size="3.010115 1.250832 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="7.884407 3.501095 0.25" rpy="0 0 0"/><geometry><box size="3.010115 1.250832 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="7.884407 5.491112 0.25" rpy="0 0 0"/><geometry><box size="3.010115 1.785188 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="7.884407 5.491112 0.25" rpy="0 0 0"/><geometry><box size="3.010115 1.785188 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="7.884407 8.156219 0.25" rpy="0 0 0"/><geometry><box size="3.010115 2.446951 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="7.884407 8.156219 0.25" rpy="0 0 0"/><geometry><box size="3.010115 2.446951 0.5"/></geometry></collision>
  </link>
</robot>
