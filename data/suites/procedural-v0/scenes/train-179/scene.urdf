<?xml version="1.0"?>
<!-- scenebench scene train-179 (rooms-v0, seed 179, hash cefaa08cd2420f36) -->
<robot name="scene_train-179">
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
    <visual name="wall_004"><origin xyz="5.614562 2.241172 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.282345 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="5.614562 2.241172 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.282345 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="5.614562 5.464862 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.365034 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="5.614562 5.464862 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.365034 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="5.614562 5.93675 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.578743 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="5.614562 5.93675 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.578743 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="5.614562 8.513061 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.773878 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="5.614562 8.513061 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.773878 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="1.747557 5.647379 0.25" rpy="0 0 0"/><geometry><box size="3.295113 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="1.747557 5.647379 0.25" rpy="0 0 0"/><geometry><box size="3.295113 0.1 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="4.954838 5.647379 0.25" rpy="0 0 0"/><geometry><box size="1.319449 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="4.954838 5.647379 0.25" rpy="0 0 0"/><geometry><box size="1.319449 0.1 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="5.92631 5.647379 0.25" rpy="0 0 0"/><geometry><box size="0.623496 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="5.92631 5.647379 0.25" rpy="0 0 0"/><geometry><box size="0.623496 0.1 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="8.519029 5.647379 0.25" rpy="0 0 0"/><geometry><box size="2.761942 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="8.519029 5.647379 0.25" rpy="0 0 0"/><geometry><box size="2.761942 0.1 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="7.263969 1.143002 0.25" rpy="0 0 0"/><geometry><box size="0.811065 0.339917 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="7.263969 1.143002 0.25" rpy="0 0 0"/><geometry><box size="0.811065 0.339917 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="6.782575 6.793091 0.25" rpy="0 0 0"/><geometry><box size="0.893841 0.373868 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="6.782575 6.793091 0.25" rpy="0 0 0"/><geometry><box size="0.893841 0.373868 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="2.253084 0.917667 0.25" rpy="0 0 0"/><geometry><box size="0.677824 0.557209 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="2.253084 0.917667 0.25" rpy="0 0 0"/><geometry><box size="0.677824 0.557209 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="4.189537 7.024855 0.25" rpy="0 0 0"/><geometry><box size="0.394699 0.350477 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="4.189537 7.024855 0.25" rpy="0 0 0"/><geometry><box size="0.394699 0.350477 0.5"/></geometry></collision>
  </link>
</robot>
