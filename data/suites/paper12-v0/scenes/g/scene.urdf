<?xml version="1.0"?>
<!-- scenebench scene g (clutter-v0, seed 1206, hash 1ccdd6d25775c22c) -->
<robot name="scene_g">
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
    <visual name="box_004"><origin xyz="1.820653 8.764968 0.25" rpy="0 0 0"/><geometry><box size="0.323047 0.842137 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.820653 8.764968 0.25" rpy="0 0 0"/><geometry><box size="0.323047 0.842137 0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="3.937657 4.231574 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.379014" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="3.937657 4.231574 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.379014" length="0.5"/></geometry></collision>
    <visual name="cylinder_006"><origin xyz="3.335916 8.255203 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.36424" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_006"><origin xyz="3.335916 8.255203 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.36424" length="0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="5.908912 8.366962 0.25" rpy="0 0 2.151187"/><geometry><box size="0.809347 0.799957 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="5.908912 8.366962 0.25" rpy="0 0 2.151187"/><geometry><box size="0.809347 0.799957 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="6.932481 1.585391 0.25" rpy="0 0 0"/><geometry><box size="0.764858 0.604362 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="6.932481 1.585391 0.25" rpy="0 0 0"/><geometry><box size="0.764858 0.604362 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="7.601087 6.906009 0.25" rpy="0 0 0"/><geometry><box size="0.862517 0.561194 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="7.601087 6.906009 0.25" rpy="0 0 0"/><geometry><box size="0.862517 0.561194 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="0.790165 4.062093 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.19246" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="0.790165 4.062093 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.19246" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="9.144485 5.378056 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.306305" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="9.144485 5.378056 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.306305" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="1.563239 4.962761 0.25" rpy="0 0 0.102167"/><geometry><box size="0.736645 0.96376 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="1.563239 4.962761 0.25" rpy="0 0 0.102167"/><geometry><box size="0.736645 0.96376 0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="5.54614 5.455306 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.264538" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="5.54614 5.455306 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.264538" length="0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="5.179489 2.381336 0.25" rpy="0 0 0"/><geometry><box size="0.357037 0.567534 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="5.179489 2.381336 0.25" rpy="0 0 0"/><geometry><box size="0.357037 0.567534 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="7.885057 3.943888 0.25" rpy="0 0 0"/><geometry><box size="0.605463 0.495666 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="7.885057 3.943888 0.25" rpy="0 0 0"/><geometry><box size="0.605463 0.495666 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="4.663981 6.592152 0.25" rpy="0 0 2.039631"/><geometry><box size="0.808876 0.995165 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="4.663981 6.592152 0.25" rpy="0 0 2.039631"/><geometry><box size="0.808876 0.995165 0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="7.873612 8.641912 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.281926" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="7.873612 8.641912 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.281926" length="0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="8.379895 2.814802 0.25" rpy="0 0 0"/><geometry><box size="0.743806 0.798146 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="8.379895 2.814802 0.25" rpy="0 0 0"/><geometry><box size="0.743806 0.798146 0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="7.046006 5.087128 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.385401" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="7.046006 5.087128 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.385401" length="0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="8.050826 5.753604 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18796" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="8.050826 5.753604 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18796" length="0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="3.020863 2.08118 0.25" rpy="0 0 1.200766"/><geometry><box size="0.884712 0.93948 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="3.020863 2.08118 0.25" rpy="0 0 1.200766"/><geometry><box size="0.884712 0.93948 0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="8.847724 6.84703 0.25" rpy="0 0 0"/><geometry><box size="0.468225 0.574416 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="8.847724 6.84703 0.25" rpy="0 0 0"/><geometry><box size="0.468225 0.574416 0.5"/></geometry></collision>
    <visual name="cylinder_023"><origin xyz="5.863896 1.5949 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.278437" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_023"><origin xyz="5.863896 1.5949 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.278437" length="0.5"/></geometry></collision>
    <visual name="box_024"><origin xyz="1.645713 7.625379 0.25" rpy="0 0 0"/><geometry><box size="0.521115 0.399472 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_024"><origin xyz="1.645713 7.625379 0.25" rpy="0 0 0"/><geometry><box size="0.521115 0.399472 0.5"/></geometry></collision>
    <visual name="box_025"><origin xyz="2.73832 5.686393 0.25" rpy="0 0 0"/><geometry><box size="0.754895 0.530651 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_025"><origin xyz="2.73832 5.686393 0.25" rpy="0 0 0"/><geometry><box size="0.754895 0.530651 0.5"/></geometry></collision>
    <visual name="cylinder_026"><origin xyz="3.739986 0.973957 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.151822" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_026"><origin xyz="3.739986 0.973957 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.151822" length="0.5"/></geometry></collision>
    <visual name="cylinder_027"><origin xyz="8.912541 1.443594 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.374473" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_027"><origin xyz="8.912541 1.443594 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.374473" length="0.5"/></geometry></collision>
    <visual name="cylinder_028"><origin xyz="5.90805 4.073227 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.16407" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_028"><origin xyz="5.90805 4.073227 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.16407" length="0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="1.022484 2.759673 0.25" rpy="0 0 0"/><geometry><box size="0.837586 0.964019 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="1.022484 2.759673 0.25" rpy="0 0 0"/><geometry><box size="0.837586 0.964019 0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="2.649437 3.802487 0.25" rpy="0 0 2.937863"/><geometry><box size="0.601692 0.930544 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="2.649437 3.802487 0.25" rpy="0 0 2.937863"/><geometry><box size="0.601692 0.930544 0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="1.56496 1.103418 0.25" rpy="0 0 0"/><geometry><box size="0.810389 0.531421 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="1.56496 1.103418 0.25" rpy="0 0 0"/><geometry><box size="0.810389 0.531421 0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="1.521058 6.68265 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.186861" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="1.521058 6.68265 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.186861" length="0.5"/></geometry></collision>
    <visual name="cylinder_033"><origin xyz="8.003476 7.785618 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.153842" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_033"><origin xyz="8.003476 7.785618 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.153842" length="0.5"/></geometry></collision>
    <visual name="cylinder_034"><origin xyz="9.275863 3.994969 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.201338" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_034"><origin xyz="9.275863 3.994969 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.201338" length="0.5"/></geometry></collision>
    <visual name="cylinder_035"><origin xyz="5.056765 4.4712 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.252859" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_035"><origin xyz="5.056765 4.4712 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.252859" length="0.5"/></geometry></collision>
  </link>
</robot>
