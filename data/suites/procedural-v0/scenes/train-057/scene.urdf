<?xml version="1.0"?>
<!-- scenebench scene train-057 (clutter-v0, seed 57, hash 27dae2e1136957c1) -->
<robot name="scene_train-057">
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
    <visual name="box_004"><origin xyz="6.804834 4.689457 0.25" rpy="0 0 0"/><geometry><box size="0.575675 0.409509 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="6.804834 4.689457 0.25" rpy="0 0 0"/><geometry><box size="0.575675 0.409509 0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="4.306338 7.218126 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.234269" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="4.306338 7.218126 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.234269" length="0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.938126 4.828751 0.25" rpy="0 0 0"/><geometry><box size="0.684965 0.751527 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.938126 4.828751 0.25" rpy="0 0 0"/><geometry><box size="0.684965 0.751527 0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="8.506268 7.461764 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.342722" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="8.506268 7.461764 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.342722" length="0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="6.168437 2.132775 0.25" rpy="0 0 0"/><geometry><box size="0.536073 0.405276 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="6.168437 2.132775 0.25" rpy="0 0 0"/><geometry><box size="0.536073 0.405276 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="6.416501 6.068359 0.25" rpy="0 0 0"/><geometry><box size="0.442757 0.925354 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="6.416501 6.068359 0.25" rpy="0 0 0"/><geometry><box size="0.442757 0.925354 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="2.626031 6.017561 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.199179" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="2.626031 6.017561 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.199179" length="0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="7.694077 8.466639 0.25" rpy="0 0 2.362042"/><geometry><box size="0.756575 0.785737 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="7.694077 8.466639 0.25" rpy="0 0 2.362042"/><geometry><box size="0.756575 0.785737 0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="1.569879 2.397551 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.348083" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="1.569879 2.397551 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.348083" length="0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="4.795422 8.595341 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.242249" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="4.795422 8.595341 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.242249" length="0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="3.446235 2.524686 0.25" rpy="0 0 1.253018"/><geometry><box size="0.678997 0.527911 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="3.446235 2.524686 0.25" rpy="0 0 1.253018"/><geometry><box size="0.678997 0.527911 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="7.512688 3.448091 0.25" rpy="0 0 0"/><geometry><box size="0.942353 0.949383 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="7.512688 3.448091 0.25" rpy="0 0 0"/><geometry><box size="0.942353 0.949383 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="2.007159 8.025616 0.25" rpy="0 0 0"/><geometry><box size="0.969684 0.975021 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="2.007159 8.025616 0.25" rpy="0 0 0"/><geometry><box size="0.969684 0.975021 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="3.381527 7.900349 0.25" rpy="0 0 0.331326"/><geometry><box size="0.362059 0.567065 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="3.381527 7.900349 0.25" rpy="0 0 0.331326"/><geometry><box size="0.362059 0.567065 0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="5.334426 1.288871 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.284436" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="5.334426 1.288871 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.284436" length="0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="7.441058 1.484335 0.25" rpy="0 0 2.507647"/><geometry><box size="0.795124 0.327106 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="7.441058 1.484335 0.25" rpy="0 0 2.507647"/><geometry><box size="0.795124 0.327106 0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="4.836141 6.199819 0.25" rpy="0 0 0"/><geometry><box size="0.979663 0.56494 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="4.836141 6.199819 0.25" rpy="0 0 0"/><geometry><box size="0.979663 0.56494 0.5"/></geometry></collision>
    <visual name="cylinder_021"><origin xyz="2.366948 3.303487 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.303474" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_021"><origin xyz="2.366948 3.303487 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.303474" length="0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="5.727377 3.286739 0.25" rpy="0 0 0"/><geometry><box size="0.472183 0.858047 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="5.727377 3.286739 0.25" rpy="0 0 0"/><geometry><box size="0.472183 0.858047 0.5"/></geometry></collision>
    <visual name="cylinder_023"><origin xyz="8.512026 4.588576 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.271831" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_023"><origin xyz="8.512026 4.588576 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.271831" length="0.5"/></geometry></collision>
    <visual name="box_024"><origin xyz="7.55489 5.826363 0.25" rpy="0 0 0"/><geometry><box size="0.799853 0.605029 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_024"><origin xyz="7.55489 5.826363 0.25" rpy="0 0 0"/><geometry><box size="0.799853 0.605029 0.5"/></geometry></collision>
    <visual name="cylinder_025"><origin xyz="6.444471 9.215376 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.160495" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_025"><origin xyz="6.444471 9.215376 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.160495" length="0.5"/></geometry></collision>
    <visual name="box_026"><origin xyz="3.317131 4.084868 0.25" rpy="0 0 0"/><geometry><box size="0.339715 0.483522 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_026"><origin xyz="3.317131 4.084868 0.25" rpy="0 0 0"/><geometry><box size="0.339715 0.483522 0.5"/></geometry></collision>
    <visual name="cylinder_027"><origin xyz="0.954971 3.701501 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.312261" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_027"><origin xyz="0.954971 3.701501 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.312261" length="0.5"/></geometry></collision>
    <visual name="cylinder_028"><origin xyz="6.28193 8.090477 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.378043" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_028"><origin xyz="6.28193 8.090477 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.378043" length="0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="4.913843 4.448957 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.286136" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="4.913843 4.448957 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.286136" length="0.5"/></geometry></collision>
    <visual name="cylinder_030"><origin xyz="8.571264 0.979608 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.160614" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_030"><origin xyz="8.571264 0.979608 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.160614" length="0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="8.947558 6.216934 0.25" rpy="0 0 2.790181"/><geometry><box size="0.475038 0.843845 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="8.947558 6.216934 0.25" rpy="0 0 2.790181"/><geometry><box size="0.475038 0.843845 0.5"/></geometry></collision>
  </link>
</robot>
