<?xml version="1.0"?>
<!-- scenebench scene train-122 (small-obstacles-v0, seed 122, hash fcf3909214e8eef2) -->
<robot name="scene_train-122">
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
    <visual name="box_004"><origin xyz="8.188455 1.821115 0.25" rpy="0 0 2.584092"/><geometry><box size="0.626551 0.525587 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="8.188455 1.821115 0.25" rpy="0 0 2.584092"/><geometry><box size="0.626551 0.525587 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="5.053349 7.670656 0.25" rpy="0 0 2.905174"/><geometry><box size="0.445118 0.944072 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="5.053349 7.670656 0.25" rpy="0 0 2.905174"/><geometry><box size="0.445118 0.944072 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="1.484349 8.368663 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050196" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="1.484349 8.368663 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050196" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="2.537824 5.769666 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030077" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="2.537824 5.769666 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030077" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="0.911045 6.127181 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053973" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="0.911045 6.127181 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053973" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="3.485011 8.923407 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039549" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="3.485011 8.923407 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039549" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="8.28088 2.882973 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066475" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="8.28088 2.882973 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066475" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="5.224134 3.586019 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043211" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="5.224134 3.586019 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043211" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="3.889529 3.332328 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041384" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="3.889529 3.332328 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041384" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="6.164387 3.789332 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026412" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="6.164387 3.789332 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026412" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="2.359961 4.420108 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032896" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="2.359961 4.420108 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032896" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="2.850171 0.886612 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061503" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="2.850171 0.886612 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061503" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="8.859619 8.150283 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048646" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="8.859619 8.150283 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048646" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="4.093647 5.033021 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056309" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="4.093647 5.033021 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056309" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="7.238005 7.150302 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026085" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="7.238005 7.150302 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026085" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="5.200445 9.158955 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068639" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="5.200445 9.158955 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068639" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="4.530791 2.703723 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030196" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="4.530791 2.703723 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030196" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="6.820581 8.994182 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057356" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="6.820581 8.994182 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057356" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="5.333344 4.142416 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061166" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="5.333344 4.142416 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061166" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="3.518584 7.20482 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039171" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="3.518584 7.20482 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039171" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="5.187146 5.741523 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074136" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="5.187146 5.741523 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074136" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="5.457261 2.265283 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057913" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="5.457261 2.265283 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057913" length="0.5"/></geometry></collision>
  </link>
</robot>
