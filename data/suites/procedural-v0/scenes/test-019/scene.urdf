<?xml version="1.0"?>
<!-- scenebench scene test-019 (rooms-v0, seed 20019, hash 517b588a291d2809) -->
<robot name="scene_test-019">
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
    <visual name="wall_004"><origin xyz="2.982251 0.94277 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.68554 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="2.982251 0.94277 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.68554 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="2.982251 2.715236 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.459393 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="2.982251 2.715236 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.459393 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="2.982251 4.133739 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.377612 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="2.982251 4.133739 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.377612 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="2.982251 6.437709 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.830327 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="2.982251 6.437709 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.830327 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="2.982251 7.478171 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.250598 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="2.982251 7.478171 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.250598 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="2.982251 9.351735 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.09653 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="2.982251 9.351735 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.09653 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="6.513141 0.274984 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.349968 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="6.513141 0.274984 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.349968 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="6.513141 2.04745 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.794965 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="6.513141 2.04745 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.794965 0.5"/></geometry></collision>
    <visual name="wall_012"><origin xyz="6.513141 3.917013 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.94416 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_012"><origin xyz="6.513141 3.917013 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.94416 0.5"/></geometry></collision>
    <visual name="wall_013"><origin xyz="6.513141 6.220982 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.263779 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_013"><origin xyz="6.513141 6.220982 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.263779 0.5"/></geometry></collision>
    <visual name="wall_014"><origin xyz="6.513141 7.428727 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.15171 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_014"><origin xyz="6.513141 7.428727 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.15171 0.5"/></geometry></collision>
    <visual name="wall_015"><origin xyz="6.513141 9.302291 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.195418 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_015"><origin xyz="6.513141 9.302291 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.195418 0.5"/></geometry></collision>
    <visual name="wall_016"><origin xyz="0.700566 2.944933 0.25" rpy="0 0 0"/><geometry><box size="1.201132 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_016"><origin xyz="0.700566 2.944933 0.25" rpy="0 0 0"/><geometry><box size="1.201132 0.1 0.5"/></geometry></collision>
    <visual name="wall_017"><origin xyz="2.491691 2.944933 0.25" rpy="0 0 0"/><geometry><box size="0.98112 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_017"><origin xyz="2.491691 2.944933 0.25" rpy="0 0 0"/><geometry><box size="0.98112 0.1 0.5"/></geometry></collision>
    <visual name="wall_018"><origin xyz="4.042522 2.944933 0.25" rpy="0 0 0"/><geometry><box size="2.120543 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_018"><origin xyz="4.042522 2.944933 0.25" rpy="0 0 0"/><geometry><box size="2.120543 0.1 0.5"/></geometry></collision>
    <visual name="wall_019"><origin xyz="6.157968 2.944933 0.25" rpy="0 0 0"/><geometry><box size="0.710348 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_019"><origin xyz="6.157968 2.944933 0.25" rpy="0 0 0"/><geometry><box size="0.710348 0.1 0.5"/></geometry></collision>
    <visual name="wall_020"><origin xyz="7.281805 2.944933 0.25" rpy="0 0 0"/><geometry><box size="1.537328 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_020"><origin xyz="7.281805 2.944933 0.25" rpy="0 0 0"/><geometry><box size="1.537328 0.1 0.5"/></geometry></collision>
    <visual name="wall_021"><origin xyz="9.325235 2.944933 0.25" rpy="0 0 0"/><geometry><box size="1.149531 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_021"><origin xyz="9.325235 2.944933 0.25" rpy="0 0 0"/><geometry><box size="1.149531 0.1 0.5"/></geometry></collision>
    <visual name="wall_022"><origin xyz="0.487749 6.852872 0.25" rpy="0 0 0"/><geometry><box size="0.775498 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_022"><origin xyz="0.487749 6.852872 0.25" rpy="0 0 0"/><geometry><box size="0.775498 0.1 0.5"/></geometry></collision>
    <visual name="wall_023"><origin xyz="2.278874 6.852872 0.25" rpy="0 0 0"/><geometry><box size="1.406753 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_023"><origin xyz="2.278874 6.852872 0.25" rpy="0 0 0"/><geometry><box size="1.406753 0.1 0.5"/></geometry></collision>
    <visual name="wall_024"><origin xyz="3.590948 6.852872 0.25" rpy="0 0 0"/><geometry><box size="1.217394 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_024"><origin xyz="3.590948 6.852872 0.25" rpy="0 0 0"/><geometry><box size="1.217394 0.1 0.5"/></geometry></collision>
    <visual name="wall_025"><origin xyz="5.706393 6.852872 0.25" rpy="0 0 0"/><geometry><box size="1.613496 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_025"><origin xyz="5.706393 6.852872 0.25" rpy="0 0 0"/><geometry><box size="1.613496 0.1 0.5"/></geometry></collision>
    <visual name="wall_026"><origin xyz="6.98578 6.852872 0.25" rpy="0 0 0"/><geometry><box size="0.945276 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_026"><origin xyz="6.98578 6.852872 0.25" rpy="0 0 0"/><geometry><box size="0.945276 0.1 0.5"/></geometry></collision>
    <visual name="wall_027"><origin xyz="9.029209 6.852872 0.25" rpy="0 0 0"/><geometry><box size="1.741582 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_027"><origin xyz="9.029209 6.852872 0.25" rpy="0 0 0"/><geometry><box size="1.741582 0.1 0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="4.42735 8.171476 0.25" rpy="0 0 0"/><geometry><box size="0.302246 0.82079 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="4.42735 8.171476 0.25" rpy="0 0 0"/><geometry><box size="0.302246 0.82079 0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="4.964089 1.006721 0.25" rpy="0 0 0"/><geometry><box size="0.886772 0.623604 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="4.964089 1.006721 0.25" rpy="0 0 0"/><geometry><box size="0.886772 0.623604 0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="1.235089 4.551488 0.25" rpy="0 0 0"/><geometry><box size="0.842117 0.834595 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="1.235089 4.551488 0.25" rpy="0 0 0"/><geometry><box size="0.842117 0.834595 0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="1.911568 8.692739 0.25" rpy="0 0 0"/><geometry><box size="0.662268 0.716728 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="1.911568 8.692739 0.25" rpy="0 0 0"/><geometry><box size="0.662268 0.716728 0.5"/></geometry></collision>
  </link>
</robot>
