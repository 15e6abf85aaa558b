<?xml version="1.0"?>
<!-- scenebench scene test-018 (small-obstacles-v0, seed 20018, hash 9fbcad89ee47df40) -->
<robot name="scene_test-018">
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
    <visual name="box_004"><origin xyz="3.95332 4.490793 0.25" rpy="0 0 2.439693"/><geometry><box size="0.735937 0.739172 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="3.95332 4.490793 0.25" rpy="0 0 2.439693"/><geometry><box size="0.735937 0.739172 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="3.166475 2.497256 0.25" rpy="0 0 2.748446"/><geometry><box size="0.699708 0.523071 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="3.166475 2.497256 0.25" rpy="0 0 2.748446"/><geometry><box size="0.699708 0.523071 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="5.994352 7.493687 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069317" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="5.994352 7.493687 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069317" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="4.776885 8.543294 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059237" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="4.776885 8.543294 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059237" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="7.856749 7.947357 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066926" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="7.856749 7.947357 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066926" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="3.875246 8.145773 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038833" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="3.875246 8.145773 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038833" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="9.01554 0.988022 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036123" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="9.01554 0.988022 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036123" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="4.593265 9.243997 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073006" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="4.593265 9.243997 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073006" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="5.594621 2.367932 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060814" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="5.594621 2.367932 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060814" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="6.932607 5.761122 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051771" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="6.932607 5.761122 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051771" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="5.995571 8.298124 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072675" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="5.995571 8.298124 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072675" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="4.693162 7.370851 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028178" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="4.693162 7.370851 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028178" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="0.950919 3.928922 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025826" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="0.950919 3.928922 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025826" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="1.689441 7.402741 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036514" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="1.689441 7.402741 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036514" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="8.689666 4.044223 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027728" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="8.689666 4.044223 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027728" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="2.677264 5.318819 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062921" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="2.677264 5.318819 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062921" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="5.90025 3.333487 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030211" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="5.90025 3.333487 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030211" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="6.471096 2.517231 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049686" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="6.471096 2.517231 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049686" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="2.97018 1.279902 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029605" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="2.97018 1.279902 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029605" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="3.532236 3.443033 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050785" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="3.532236 3.443033 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050785" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="2.939649 6.828834 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070272" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="2.939649 6.828834 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070272" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="6.123986 5.395523 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055602" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="6.123986 5.395523 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055602" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="8.621754 7.954972 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053608" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="8.621754 7.954972 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053608" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="7.203227 8.139878 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030325" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="7.203227 8.139878 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030325" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="4.355904 1.813578 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044124" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="4.355904 1.813578 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044124" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="3.491571 5.589112 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073557" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="3.491571 5.589112 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073557" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="8.337856 7.356106 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037358" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="8.337856 7.356106 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037358" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="8.463579 6.828337 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025749" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="8.463579 6.828337 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025749" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="2.862747 7.670373 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036431" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="2.862747 7.670373 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036431" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="6.41232 8.929973 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074481" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="6.41232 8.929973 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074481" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="3.108313 4.057117 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039938" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="3.108313 4.057117 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039938" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="8.687514 4.76721 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068934" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="8.687514 4.76721 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068934" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="7.964087 3.884233 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048886" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="7.964087 3.884233 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048886" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="0.965532 2.163427 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041833" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="0.965532 2.163427 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041833" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="7.491524 1.176184 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063574" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="7.491524 1.176184 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063574" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="1.38978 5.75556 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058448" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="1.38978 5.75556 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058448" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="8.806698 1.470748 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035857" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="8.806698 1.470748 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035857" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="7.152208 4.402911 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062881" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="7.152208 4.402911 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062881" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="7.047984 2.922969 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063285" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="7.047984 2.922969 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063285" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="1.252492 6.726262 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050821" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="1.252492 6.726262 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050821" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="6.286891 4.710078 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051132" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="6.286891 4.710078 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051132" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="1.51301 4.493722 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030879" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="1.51301 4.493722 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030879" length="0.5"/></geometry></collision>
    <visual name="post_046"><origin xyz="4.329198 0.849296 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060405" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_046"><origin xyz="4.329198 0.849296 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060405" length="0.5"/></geometry></collision>
    <visual name="post_047"><origin xyz="3.404214 7.428848 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064032" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_047"><origin xyz="3.404214 7.428848 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064032" length="0.5"/></geometry></collision>
    <visual name="post_048"><origin xyz="1.41325 9.179024 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03147" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_048"><origin xyz="1.41325 9.179024 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03147" length="0.5"/></geometry></collision>
    <visual name="post_049"><origin xyz="1.758621 3.991027 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032654" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_049"><origin xyz="1.758621 3.991027 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032654" length="0.5"/></geometry></collision>
    <visual name="post_050"><origin xyz="9.17884 3.408838 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064426" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_050"><origin xyz="9.17884 3.408838 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064426" length="0.5"/></geometry></collision>
    <visual name="post_051"><origin xyz="9.071769 9.022754 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039086" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_051"><origin xyz="9.071769 9.022754 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039086" length="0.5"/></geometry></collision>
    <visual name="post_052"><origin xyz="6.187438 0.871652 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028051" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_052"><origin xyz="6.187438 0.871652 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028051" length="0.5"/></geometry></collision>
    <visual name="post_053"><origin xyz="8.34309 5.677368 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025764" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_053"><origin xyz="8.34309 5.677368 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025764" length="0.5"/></geometry></collision>
    <visual name="post_054"><origin xyz="2.841363 8.770191 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071285" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_054"><origin xyz="2.841363 8.770191 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071285" length="0.5"/></geometry></collision>
    <visual name="post_055"><origin xyz="1.060784 7.649098 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03245" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_055"><origin xyz="1.060784 7.649098 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03245" length="0.5"/></geometry></collision>
    <visual name="post_056"><origin xyz="3.738915 9.274417 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051261" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_056"><origin xyz="3.738915 9.274417 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051261" length="0.5"/></geometry></collision>
    <visual name="post_057"><origin xyz="8.377757 3.302742 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069251" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_057"><origin xyz="8.377757 3.302742 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069251" length="0.5"/></geometry></collision>
    <visual name="post_058"><origin xyz="8.323278 0.713671 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050393" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_058"><origin xyz="8.323278 0.713671 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050393" length="0.5"/></geometry></collision>
    <visual name="post_059"><origin xyz="8.947381 6.237574 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064924" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_059"><origin xyz="8.947381 6.237574 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064924" length="0.5"/></geometry></collision>
    <visual name="post_060"><origin xyz="5.302612 7.356668 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054502" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_060"><origin xyz="5.302612 7.356668 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054502" length="0.5"/></geometry></collision>
    <visual name="post_061"><origin xyz="5.702857 9.086292 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053979" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_061"><origin xyz="5.702857 9.086292 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053979" length="0.5"/></geometry></collision>
    <visual name="post_062"><origin xyz="7.489219 2.35372 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074962" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_062"><origin xyz="7.489219 2.35372 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074962" length="0.5"/></geometry></collision>
    <visual name="post_063"><origin xyz="6.367929 6.019251 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074244" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_063"><origin xyz="6.367929 6.019251 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074244" length="0.5"/></geometry></collision>
    <visual name="post_064"><origin xyz="1.779496 5.02796 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067351" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_064"><origin xyz="1.779496 5.02796 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067351" length="0.5"/></geometry></collision>
    <visual name="post_065"><origin xyz="6.184992 3.901136 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038778" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_065"><origin xyz="6.184992 3.901136 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038778" length="0.5"/></geometry></collision>
    <visual name="post_066"><origin xyz="7.031775 3.783759 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030381" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_066"><origin xyz="7.031775 3.783759 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030381" length="0.5"/></geometry></collision>
    <visual name="post_067"><origin xyz="2.405265 4.808612 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030274" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_067"><origin xyz="2.405265 4.808612 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030274" length="0.5"/></geometry></collision>
    <visual name="post_068"><origin xyz="4.909698 3.252953 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039901" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_068"><origin xyz="4.909698 3.252953 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039901" length="0.5"/></geometry></collision>
    <visual name="post_069"><origin xyz="9.174589 2.696078 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025457" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_069"><origin xyz="9.174589 2.696078 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025457" length="0.5"/></geometry></collision>
    <visual name="post_070"><origin xyz="1.889322 8.601704 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061406" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_070"><origin xyz="1.889322 8.601704 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061406" length="0.5"/></geometry></collision>
    <visual name="post_071"><origin xyz="5.504754 2.944279 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059227" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_071"><origin xyz="5.504754 2.944279 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059227" length="0.5"/></geometry></collision>
    <visual name="post_072"><origin xyz="1.41012 1.40616 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03686" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_072"><origin xyz="1.41012 1.40616 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03686" length="0.5"/></geometry></collision>
    <visual name="post_073"><origin xyz="4.367143 5.580159 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047981" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_073"><origin xyz="4.367143 5.580159 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047981" length="0.5"/></geometry></collision>
    <visual name="post_074"><origin xyz="1.892983 1.584671 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025234" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_074"><origin xyz="1.892983 1.584671 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025234" length="0.5"/></geometry></collision>
    <visual name="post_075"><origin xyz="1.942366 2.715382 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039801" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_075"><origin xyz="1.942366 2.715382 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039801" length="0.5"/></geometry></collision>
  </link>
</robot>
