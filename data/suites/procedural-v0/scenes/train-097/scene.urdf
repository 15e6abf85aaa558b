<?xml version="1.0"?>
<!-- scenebench scene train-097 (clutter-v0, seed 97, hash 7304bc0b00628fb0) -->
<robot name="scene_train-097">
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
    <visual name="box_004"><origin xyz="6.707879 4.33665 0.25" rpy="0 0 0"/><geometry><box size="0.425963 0.822607 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="6.707879 4.33665 0.25" rpy="0 0 0"/><geometry><box size="0.425963 0.822607 0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="9.069782 4.07742 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.210275" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="9.069782 4.07742 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.210275" length="0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="6.14156 6.220162 0.25" rpy="0 0 0"/><geometry><box size="0.523174 0.894296 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="6.14156 6.220162 0.25" rpy="0 0 0"/><geometry><box size="0.523174 0.894296 0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="2.510096 3.509814 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.37625" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="2.510096 3.509814 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.37625" length="0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="7.404601 7.163222 0.25" rpy="0 0 2.409825"/><geometry><box size="0.580625 0.512126 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="7.404601 7.163222 0.25" rpy="0 0 2.409825"/><geometry><box size="0.580625 0.512126 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.998377 1.535168 0.25" rpy="0 0 0"/><geometry><box size="0.652952 0.749987 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.998377 1.535168 0.25" rpy="0 0 0"/><geometry><box size="0.652952 0.749987 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="5.218885 1.447397 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.177719" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="5.218885 1.447397 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.177719" length="0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="8.442068 5.319827 0.25" rpy="0 0 2.819596"/><geometry><box size="0.950702 0.514792 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="8.442068 5.319827 0.25" rpy="0 0 2.819596"/><geometry><box size="0.950702 0.514792 0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="1.138529 8.127284 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.328588" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="1.138529 8.127284 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.328588" length="0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="2.655142 7.115773 0.25" rpy="0 0 0"/><geometry><box size="0.951982 0.676108 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="2.655142 7.115773 0.25" rpy="0 0 0"/><geometry><box size="0.951982 0.676108 0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="2.915753 2.491478 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.21645" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="2.915753 2.491478 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.21645" length="0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="6.717237 1.429269 0.25" rpy="0 0 0"/><geometry><box size="0.737149 0.421486 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="6.717237 1.429269 0.25" rpy="0 0 0"/><geometry><box size="0.737149 0.421486 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="8.333427 8.543208 0.25" rpy="0 0 0"/><geometry><box size="0.313157 0.352747 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="8.333427 8.543208 0.25" rpy="0 0 0"/><geometry><box size="0.313157 0.352747 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="6.457314 2.827887 0.25" rpy="0 0 0"/><geometry><box size="0.881304 0.475993 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="6.457314 2.827887 0.25" rpy="0 0 0"/><geometry><box size="0.881304 0.475993 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="2.879934 4.641897 0.25" rpy="0 0 0"/><geometry><box size="0.566923 0.444242 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="2.879934 4.641897 0.25" rpy="0 0 0"/><geometry><box size="0.566923 0.444242 0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="1.313111 4.049592 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.225371" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="1.313111 4.049592 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.225371" length="0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="4.448922 3.145325 0.25" rpy="0 0 0"/><geometry><box size="0.466408 0.758202 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="4.448922 3.145325 0.25" rpy="0 0 0"/><geometry><box size="0.466408 0.758202 0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="1.85759 1.735347 0.25" rpy="0 0 0"/><geometry><box size="0.559531 0.818097 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="1.85759 1.735347 0.25" rpy="0 0 0"/><geometry><box size="0.559531 0.818097 0.5"/></geometry></collision>
  </link>
</robot>
