<?xml version="1.0"?>
<!-- scenebench scene train-088 (open-v0, seed 88, hash 729505198f3060cb) -->
<robot name="scene_train-088">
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
    <visual name="box_004"><origin xyz="6.850917 6.591897 0.25" rpy="0 0 2.163016"/><geometry><box size="0.444372 0.792231 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="6.850917 6.591897 0.25" rpy="0 0 2.163016"/><geometry><box size="0.444372 0.792231 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="6.526901 3.348629 0.25" rpy="0 0 1.052232"/><geometry><box size="0.645167 0.98971 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="6.526901 3.348629 0.25" rpy="0 0 1.052232"/><geometry><box size="0.645167 0.98971 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="3.646471 4.574417 0.25" rpy="0 0 2.896094"/><geometry><box size="0.610108 0.634367 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="3.646471 4.574417 0.25" rpy="0 0 2.896094"/><geometry><box size="0.610108 0.634367 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="1.570673 2.481424 0.25" rpy="0 0 1.612814"/><geometry><box size="0.631438 0.520608 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="1.570673 2.481424 0.25" rpy="0 0 1.612814"/><geometry><box size="0.631438 0.520608 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="3.286805 8.308837 0.25" rpy="0 0 1.765584"/><geometry><box size="0.634979 0.366635 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="3.286805 8.308837 0.25" rpy="0 0 1.765584"/><geometry><box size="0.634979 0.366635 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.199238 8.27958 0.25" rpy="0 0 1.412989"/><geometry><box size="0.71885 0.316796 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.199238 8.27958 0.25" rpy="0 0 1.412989"/><geometry><box size="0.71885 0.316796 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.477074 1.904121 0.25" rpy="0 0 1.190418"/><geometry><box size="0.739711 0.456277 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.477074 1.904121 0.25" rpy="0 0 1.190418"/><geometry><box size="0.739711 0.456277 0.5"/></geometry></collision>
  </link>
</robot>
