<?xml version="1.0"?>
<!-- scenebench scene train-052 (corridors-v0, seed 52, hash 9bcd3ef36612afeb) -->
<robot name="scene_train-052">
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
    <visual name="box_004"><origin xyz="2.341527 2.718033 0.25" rpy="0 0 0"/><geometry><box size="2.636749 3.277661 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.341527 2.718033 0.25" rpy="0 0 0"/><geometry><box size="2.636749 3.277661 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.341527 5.734347 0.25" rpy="0 0 0"/><geometry><box size="2.636749 0.965451 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.341527 5.734347 0.25" rpy="0 0 0"/><geometry><box size="2.636749 0.965451 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.341527 8.062371 0.25" rpy="0 0 0"/><geometry><box size="2.636749 2.043735 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.341527 8.062371 0.25" rpy="0 0 0"/><geometry><box size="2.636749 2.043735 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="5.80772 2.094877 0.25" rpy="0 0 0"/><geometry><box size="2.465946 2.07903 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="5.80772 2.094877 0.25" rpy="0 0 0"/><geometry><box size="2.465946 2.07903 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="5.80772 4.896264 0.25" rpy="0 0 0"/><geometry><box size="2.465946 1.705858 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="5.80772 4.896264 0.25" rpy="0 0 0"/><geometry><box size="2.465946 1.705858 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="5.80772 7.766004 0.25" rpy="0 0 0"/><geometry><box size="2.465946 2.358698 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="5.80772 7.766004 0.25" rpy="0 0 0"/><geometry><box size="2.465946 2.358698 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.521662 1.81802 0.25" rpy="0 0 0"/><geometry><box size="1.154121 1.606931 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.521662 1.81802 0.25" rpy="0 0 0"/><geometry><box size="1.154121 1.606931 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="8.521662 5.05301 0.25" rpy="0 0 0"/><geometry><box size="1.154121 3.096427 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="8.521662 5.05301 0.25" rpy="0 0 0"/><geometry><box size="1.154121 3.096427 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="8.521662 8.253255 0.25" rpy="0 0 0"/><geometry><box size="1.154121 1.635277 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="8.521662 8.253255 0.25" rpy="0 0 0"/><geometry><box size="1.154121 1.635277 0.5"/></geometry></collision>
  </link>
</robot>
