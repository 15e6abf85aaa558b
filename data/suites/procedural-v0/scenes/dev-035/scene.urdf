<?xml version="1.0"?>
<!-- scenebench scene dev-035 (rooms-v0, seed 10035, hash 064ab49254ee25fb) -->
<robot name="scene_dev-035">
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
    <visual name="wall_004"><origin xyz="4.309922 1.034779 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.869559 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.309922 1.034779 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.869559 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.309922 3.914686 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.090255 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.309922 3.914686 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.090255 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="4.309922 6.188394 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.45716 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="4.309922 6.188394 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.45716 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="4.309922 9.108487 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.583026 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="4.309922 9.108487 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.583026 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="0.624046 4.959814 0.25" rpy="0 0 0"/><geometry><box size="1.048093 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="0.624046 4.959814 0.25" rpy="0 0 0"/><geometry><box size="1.048093 0.1 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.179007 4.959814 0.25" rpy="0 0 0"/><geometry><box size="2.261829 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.179007 4.959814 0.25" rpy="0 0 0"/><geometry><box size="2.261829 0.1 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="5.019961 4.959814 0.25" rpy="0 0 0"/><geometry><box size="1.420079 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="5.019961 4.959814 0.25" rpy="0 0 0"/><geometry><box size="1.420079 0.1 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="8.265 4.959814 0.25" rpy="0 0 0"/><geometry><box size="3.269999 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="8.265 4.959814 0.25" rpy="0 0 0"/><geometry><box size="3.269999 0.1 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="2.376104 2.307529 0.25" rpy="0 0 0"/><geometry><box size="0.567785 0.620023 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="2.376104 2.307529 0.25" rpy="0 0 0"/><geometry><box size="0.567785 0.620023 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="1.750266 3.521827 0.25" rpy="0 0 0"/><geometry><box size="0.824484 0.432704 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="1.750266 3.521827 0.25" rpy="0 0 0"/><geometry><box size="0.824484 0.432704 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="7.610553 6.808338 0.25" rpy="0 0 0"/><geometry><box size="0.544048 0.495446 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="7.610553 6.808338 0.25" rpy="0 0 0"/><geometry><box size="0.544048 0.495446 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="8.941241 1.897359 0.25" rpy="0 0 0"/><geometry><box size="0.801964 0.547614 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="8.941241 1.897359 0.25" rpy="0 0 0"/><geometry><box size="0.801964 0.547614 0.5"/></geometry></collision>
  </link>
</robot>
