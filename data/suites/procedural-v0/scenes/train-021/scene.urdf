<?xml version="1.0"?>
<!-- scenebench scene train-021 (maze-v0, seed 21, hash 52f29f4df576ab58) -->
<robot name="scene_train-021">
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
    <visual name="wall_004"><origin xyz="1.2875 4.38125 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.3375 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="1.2875 4.38125 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.3375 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="1.2875 6.85625 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.3375 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="1.2875 6.85625 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.3375 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="2.525 8.09375 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.3375 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="2.525 8.09375 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.3375 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="3.7625 2.525 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.575 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="3.7625 2.525 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.575 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="3.7625 9.33125 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.3375 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="3.7625 9.33125 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.3375 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="5 0.66875 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.3375 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="5 0.66875 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.3375 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="5 8.09375 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.8125 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="5 8.09375 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.8125 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="6.2375 5.61875 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.3375 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="6.2375 5.61875 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.3375 0.5"/></geometry></collision>
    <visual name="wall_012"><origin xyz="7.475 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 7.525 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_012"><origin xyz="7.475 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 7.525 0.5"/></geometry></collision>
    <visual name="wall_013"><origin xyz="8.7125 3.14375 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.3375 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_013"><origin xyz="8.7125 3.14375 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.3375 0.5"/></geometry></collision>
    <visual name="wall_014"><origin xyz="8.7125 5.61875 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.3375 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_014"><origin xyz="8.7125 5.61875 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.3375 0.5"/></geometry></collision>
    <visual name="wall_015"><origin xyz="2.525 1.2875 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_015"><origin xyz="2.525 1.2875 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry></collision>
    <visual name="wall_016"><origin xyz="5.61875 1.2875 0.25" rpy="0 0 0"/><geometry><box size="1.3375 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_016"><origin xyz="5.61875 1.2875 0.25" rpy="0 0 0"/><geometry><box size="1.3375 0.1 0.5"/></geometry></collision>
    <visual name="wall_017"><origin xyz="9.33125 1.2875 0.25" rpy="0 0 0"/><geometry><box size="1.3375 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_017"><origin xyz="9.33125 1.2875 0.25" rpy="0 0 0"/><geometry><box size="1.3375 0.1 0.5"/></geometry></collision>
    <visual name="wall_018"><origin xyz="1.2875 2.525 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_018"><origin xyz="1.2875 2.525 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry></collision>
    <visual name="wall_019"><origin xyz="5 2.525 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_019"><origin xyz="5 2.525 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry></collision>
    <visual name="wall_020"><origin xyz="2.525 3.7625 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_020"><origin xyz="2.525 3.7625 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry></collision>
    <visual name="wall_021"><origin xyz="6.2375 3.7625 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_021"><origin xyz="6.2375 3.7625 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry></collision>
    <visual name="wall_022"><origin xyz="3.7625 5 0.25" rpy="0 0 0"/><geometry><box size="5.05 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_022"><origin xyz="3.7625 5 0.25" rpy="0 0 0"/><geometry><box size="5.05 0.1 0.5"/></geometry></collision>
    <visual name="wall_023"><origin xyz="9.33125 5 0.25" rpy="0 0 0"/><geometry><box size="1.3375 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_023"><origin xyz="9.33125 5 0.25" rpy="0 0 0"/><geometry><box size="1.3375 0.1 0.5"/></geometry></collision>
    <visual name="wall_024"><origin xyz="3.14375 6.2375 0.25" rpy="0 0 0"/><geometry><box size="3.8125 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_024"><origin xyz="3.14375 6.2375 0.25" rpy="0 0 0"/><geometry><box size="3.8125 0.1 0.5"/></geometry></collision>
    <visual name="wall_025"><origin xyz="6.85625 6.2375 0.25" rpy="0 0 0"/><geometry><box size="1.3375 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_025"><origin xyz="6.85625 6.2375 0.25" rpy="0 0 0"/><geometry><box size="1.3375 0.1 0.5"/></geometry></collision>
    <visual name="wall_026"><origin xyz="3.14375 7.475 0.25" rpy="0 0 0"/><geometry><box size="1.3375 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_026"><origin xyz="3.14375 7.475 0.25" rpy="0 0 0"/><geometry><box size="1.3375 0.1 0.5"/></geometry></collision>
    <visual name="wall_027"><origin xyz="5.61875 7.475 0.25" rpy="0 0 0"/><geometry><box size="1.3375 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_027"><origin xyz="5.61875 7.475 0.25" rpy="0 0 0"/><geometry><box size="1.3375 0.1 0.5"/></geometry></collision>
    <visual name="wall_028"><origin xyz="1.90625 8.7125 0.25" rpy="0 0 0"/><geometry><box size="1.3375 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_028"><origin xyz="1.90625 8.7125 0.25" rpy="0 0 0"/><geometry><box size="1.3375 0.1 0.5"/></geometry></collision>
    <visual name="wall_029"><origin xyz="6.85625 8.7125 0.25" rpy="0 0 0"/><geometry><box size="1.3375 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_029"><origin xyz="6.85625 8.7125 0.25" rpy="0 0 0"/><geometry><box size="1.3375 0.1 0.5"/></geometry></collision>
  </link>
</robot>
