<?xml version="1.0"?>
<!-- scenebench scene train-188 (corridors-v0, seed 188, hash aee7d63f169deb08) -->
<robot name="scene_train-188">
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
    <visual name="box_004"><origin xyz="1.691634 1.960855 0.25" rpy="0 0 0"/><geometry><box size="2.264045 2.622959 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.691634 1.960855 0.25" rpy="0 0 0"/><geometry><box size="2.264045 2.622959 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.691634 4.450607 0.25" rpy="0 0 0"/><geometry><box size="2.264045 1.326455 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.691634 4.450607 0.25" rpy="0 0 0"/><geometry><box size="2.264045 1.326455 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.691634 6.366042 0.25" rpy="0 0 0"/><geometry><box size="2.264045 1.522689 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.691634 6.366042 0.25" rpy="0 0 0"/><geometry><box size="2.264045 1.522689 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="4.597935 1.345788 0.25" rpy="0 0 0"/><geometry><box size="2.504642 1.397463 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="4.597935 1.345788 0.25" rpy="0 0 0"/><geometry><box size="2.504642 1.397463 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.597935 3.70396 0.25" rpy="0 0 0"/><geometry><box size="2.504642 2.369199 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.597935 3.70396 0.25" rpy="0 0 0"/><geometry><box size="2.504642 2.369199 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="4.597935 6.163894 0.25" rpy="0 0 0"/><geometry><box size="2.504642 1.553066 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="4.597935 6.163894 0.25" rpy="0 0 0"/><geometry><box size="2.504642 1.553066 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="4.597935 8.414933 0.25" rpy="0 0 0"/><geometry><box size="2.504642 2.008612 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="4.597935 8.414933 0.25" rpy="0 0 0"/><geometry><box size="2.504642 2.008612 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="6.73173 1.718611 0.25" rpy="0 0 0"/><geometry><box size="0.695457 2.185215 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="6.73173 1.718611 0.25" rpy="0 0 0"/><geometry><box size="0.695457 2.185215 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="6.73173 6.307329 0.25" rpy="0 0 0"/><geometry><box size="0.695457 1.176848 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="6.73173 6.307329 0.25" rpy="0 0 0"/><geometry><box size="0.695457 1.176848 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="6.73173 8.373616 0.25" rpy="0 0 0"/><geometry><box size="0.695457 1.962957 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="6.73173 8.373616 0.25" rpy="0 0 0"/><geometry><box size="0.695457 1.962957 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="8.484151 1.689215 0.25" rpy="0 0 0"/><geometry><box size="1.786917 2.23969 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="8.484151 1.689215 0.25" rpy="0 0 0"/><geometry><box size="1.786917 2.23969 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="8.484151 3.919288 0.25" rpy="0 0 0"/><geometry><box size="1.786917 1.319807 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="8.484151 3.919288 0.25" rpy="0 0 0"/><geometry><box size="1.786917 1.319807 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="8.484151 5.532082 0.25" rpy="0 0 0"/><geometry><box size="1.786917 0.958823 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="8.484151 5.532082 0.25" rpy="0 0 0"/><geometry><box size="1.786917 0.958823 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="8.484151 7.974437 0.25" rpy="0 0 0"/><geometry><box size="1.786917 2.893574 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="8.484151 7.974437 0.25" rpy="0 0 0"/><geometry><box size="1.786917 2.893574 0.5"/></geometry></collision>
  </link>
</robot>
