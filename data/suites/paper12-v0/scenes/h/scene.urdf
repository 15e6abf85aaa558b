<?xml version="1.0"?>
<!-- scenebench scene h (small-obstacles-v0, seed 1207, hash 7676671d0fc690cf) -->
<robot name="scene_h">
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
    <visual name="box_004"><origin xyz="1.841717 4.483101 0.25" rpy="0 0 0.089405"/><geometry><box size="0.873267 0.43872 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.841717 4.483101 0.25" rpy="0 0 0.089405"/><geometry><box size="0.873267 0.43872 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="6.421129 3.567207 0.25" rpy="0 0 2.659958"/><geometry><box size="0.603427 0.907153 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="6.421129 3.567207 0.25" rpy="0 0 2.659958"/><geometry><box size="0.603427 0.907153 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="6.676632 7.768243 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04672" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="6.676632 7.768243 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04672" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="7.572003 6.623635 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035596" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="7.572003 6.623635 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035596" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="4.070814 7.539095 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064842" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="4.070814 7.539095 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064842" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="6.860388 0.821397 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027774" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="6.860388 0.821397 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027774" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="5.474033 5.294858 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057652" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="5.474033 5.294858 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057652" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="1.118268 1.329664 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066321" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="1.118268 1.329664 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066321" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="4.972654 2.315922 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025562" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="4.972654 2.315922 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025562" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="2.028224 9.198316 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03604" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="2.028224 9.198316 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03604" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="3.890732 2.92831 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032545" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="3.890732 2.92831 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032545" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="3.041699 1.885503 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045537" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="3.041699 1.885503 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045537" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="7.550833 1.954209 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056555" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="7.550833 1.954209 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056555" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="6.229081 1.244431 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050671" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="6.229081 1.244431 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050671" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="1.186386 7.573758 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062092" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="1.186386 7.573758 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062092" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="9.166013 6.599032 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045995" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="9.166013 6.599032 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045995" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="9.323196 2.091983 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072574" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="9.323196 2.091983 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072574" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="3.890259 1.396946 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063744" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="3.890259 1.396946 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063744" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="2.486868 6.681938 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070744" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="2.486868 6.681938 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070744" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="4.925397 3.040966 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073529" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="4.925397 3.040966 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073529" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="2.707366 3.050881 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047556" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="2.707366 3.050881 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047556" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="5.754333 2.214471 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040623" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="5.754333 2.214471 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040623" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="3.845903 2.105345 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032296" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="3.845903 2.105345 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032296" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="6.983125 6.968639 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035237" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="6.983125 6.968639 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035237" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="7.602543 4.758708 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035044" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="7.602543 4.758708 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035044" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="1.406667 3.147689 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029186" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="1.406667 3.147689 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029186" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="1.888351 8.383855 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03998" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="1.888351 8.383855 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03998" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="6.533765 5.561026 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066687" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="6.533765 5.561026 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066687" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="3.488825 4.268914 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035725" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="3.488825 4.268914 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035725" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="4.090552 4.494319 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026237" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="4.090552 4.494319 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026237" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="9.028593 7.593679 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034555" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="9.028593 7.593679 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034555" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="2.006574 3.082059 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054163" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="2.006574 3.082059 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054163" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="8.476167 7.231398 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047819" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="8.476167 7.231398 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047819" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="2.946385 0.988121 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058749" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="2.946385 0.988121 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058749" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="0.693944 7.118804 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048956" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="0.693944 7.118804 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048956" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="8.75268 9.05745 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052738" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="8.75268 9.05745 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052738" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="8.705394 2.495765 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02655" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="8.705394 2.495765 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02655" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="0.739764 8.200553 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032442" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="0.739764 8.200553 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032442" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="8.002423 2.864813 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053613" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="8.002423 2.864813 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053613" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="8.321469 4.97945 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039169" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="8.321469 4.97945 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039169" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="6.125215 8.873538 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029563" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="6.125215 8.873538 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029563" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="5.474136 3.637655 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02952" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="5.474136 3.637655 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02952" length="0.5"/></geometry></collision>
    <visual name="post_046"><origin xyz="4.92276 5.724713 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070032" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_046"><origin xyz="4.92276 5.724713 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070032" length="0.5"/></geometry></collision>
    <visual name="post_047"><origin xyz="4.802776 9.406566 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034679" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_047"><origin xyz="4.802776 9.406566 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034679" length="0.5"/></geometry></collision>
    <visual name="post_048"><origin xyz="4.084402 5.722141 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056743" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_048"><origin xyz="4.084402 5.722141 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056743" length="0.5"/></geometry></collision>
    <visual name="post_049"><origin xyz="2.951148 8.881291 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05157" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_049"><origin xyz="2.951148 8.881291 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05157" length="0.5"/></geometry></collision>
    <visual name="post_050"><origin xyz="7.639465 9.152489 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032883" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_050"><origin xyz="7.639465 9.152489 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032883" length="0.5"/></geometry></collision>
    <visual name="post_051"><origin xyz="6.242321 2.386957 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025684" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_051"><origin xyz="6.242321 2.386957 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025684" length="0.5"/></geometry></collision>
    <visual name="post_052"><origin xyz="4.000247 8.123388 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050711" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_052"><origin xyz="4.000247 8.123388 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050711" length="0.5"/></geometry></collision>
    <visual name="post_053"><origin xyz="3.815233 8.85845 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035821" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_053"><origin xyz="3.815233 8.85845 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035821" length="0.5"/></geometry></collision>
    <visual name="post_054"><origin xyz="1.233259 8.73958 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038038" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_054"><origin xyz="1.233259 8.73958 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038038" length="0.5"/></geometry></collision>
    <visual name="post_055"><origin xyz="1.031563 5.74876 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067081" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_055"><origin xyz="1.031563 5.74876 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067081" length="0.5"/></geometry></collision>
  </link>
</robot>
