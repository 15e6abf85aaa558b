<?xml version="1.0"?>
<!-- scenebench scene test-020 (corridors-v0, seed 20020, hash 1823201964e96e5a) -->
<robot name="scene_test-020">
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
    <visual name="box_004"><origin xyz="1.17456 1.534979 0.25" rpy="0 0 0"/><geometry><box size="1.174754 1.911587 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.17456 1.534979 0.25" rpy="0 0 0"/><geometry><box size="1.174754 1.911587 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.17456 4.097812 0.25" rpy="0 0 0"/><geometry><box size="1.174754 2.142003 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.17456 4.097812 0.25" rpy="0 0 0"/><geometry><box size="1.174754 2.142003 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.17456 6.365224 0.25" rpy="0 0 0"/><geometry><box size="1.174754 1.36747 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.17456 6.365224 0.25" rpy="0 0 0"/><geometry><box size="1.174754 1.36747 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="1.17456 8.480094 0.25" rpy="0 0 0"/><geometry><box size="1.174754 1.921785 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="1.17456 8.480094 0.25" rpy="0 0 0"/><geometry><box size="1.174754 1.921785 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.250569 3.200146 0.25" rpy="0 0 0"/><geometry><box size="3.966238 1.084964 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.250569 3.200146 0.25" rpy="0 0 0"/><geometry><box size="3.966238 1.084964 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="4.250569 6.004706 0.25" rpy="0 0 0"/><geometry><box size="3.966238 3.479437 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="4.250569 6.004706 0.25" rpy="0 0 0"/><geometry><box size="3.966238 3.479437 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="7.224329 1.639654 0.25" rpy="0 0 0"/><geometry><box size="1.016731 2.003304 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="7.224329 1.639654 0.25" rpy="0 0 0"/><geometry><box size="1.016731 2.003304 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="7.224329 3.999581 0.25" rpy="0 0 0"/><geometry><box size="1.016731 1.759242 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="7.224329 3.999581 0.25" rpy="0 0 0"/><geometry><box size="1.016731 1.759242 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="7.224329 6.352838 0.25" rpy="0 0 0"/><geometry><box size="1.016731 1.95085 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="7.224329 6.352838 0.25" rpy="0 0 0"/><geometry><box size="1.016731 1.95085 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="7.224329 8.632109 0.25" rpy="0 0 0"/><geometry><box size="1.016731 1.570764 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="7.224329 8.632109 0.25" rpy="0 0 0"/><geometry><box size="1.016731 1.570764 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="8.803338 4.00406 0.25" rpy="0 0 0"/><geometry><box size="1.103003 1.001813 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="8.803338 4.00406 0.25" rpy="0 0 0"/><geometry><box size="1.103003 1.001813 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="8.803338 5.635232 0.25" rpy="0 0 0"/><geometry><box size="1.103003 1.283319 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="8.803338 5.635232 0.25" rpy="0 0 0"/><geometry><box size="1.103003 1.283319 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="8.803338 8.119655 0.25" rpy="0 0 0"/><geometry><box size="1.103003 2.648475 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="8.803338 8.119655 0.25" rpy="0 0 0"/><geometry><box size="1.103003 2.648475 0.5"/></geometry></collision>
  </link>
</robot>
