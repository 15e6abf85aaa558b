<?xml version="1.0"?>
<!-- scenebench scene test-017 (clutter-v0, seed 20017, hash 7a0c6ea2dda213c9) -->
<robot name="scene_test-017">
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
    <visual name="box_004"><origin xyz="4.632767 6.786183 0.25" rpy="0 0 0"/><geometry><box size="0.715931 0.300471 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="4.632767 6.786183 0.25" rpy="0 0 0"/><geometry><box size="0.715931 0.300471 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="7.348322 7.14494 0.25" rpy="0 0 0"/><geometry><box size="0.431319 0.977378 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="7.348322 7.14494 0.25" rpy="0 0 0"/><geometry><box size="0.431319 0.977378 0.5"/></geometry></collision>
    <visual name="cylinder_006"><origin xyz="6.689296 8.609204 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.223031" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_006"><origin xyz="6.689296 8.609204 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.223031" length="0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="4.071518 9.141421 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.338674" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="4.071518 9.141421 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.338674" length="0.5"/></geometry></collision>
    <visual name="cylinder_008"><origin xyz="7.747448 5.311931 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.27773" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_008"><origin xyz="7.747448 5.311931 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.27773" length="0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="3.020514 6.87583 0.25" rpy="0 0 0"/><geometry><box size="0.306881 0.365868 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="3.020514 6.87583 0.25" rpy="0 0 0"/><geometry><box size="0.306881 0.365868 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="3.201691 8.133874 0.25" rpy="0 0 0.613401"/><geometry><box size="0.625299 0.921076 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="3.201691 8.133874 0.25" rpy="0 0 0.613401"/><geometry><box size="0.625299 0.921076 0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="4.311327 4.233672 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.367554" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="4.311327 4.233672 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.367554" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="2.95751 1.959457 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.251854" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="2.95751 1.959457 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.251854" length="0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="0.841455 9.159924 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.196124" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="0.841455 9.159924 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.196124" length="0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="5.799309 9.229394 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.259718" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="5.799309 9.229394 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.259718" length="0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="6.68414 3.699963 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.391973" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="6.68414 3.699963 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.391973" length="0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="4.251662 1.519903 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.340768" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="4.251662 1.519903 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.340768" length="0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="5.222351 5.219995 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.389276" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="5.222351 5.219995 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.389276" length="0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="1.544413 4.88037 0.25" rpy="0 0 2.894523"/><geometry><box size="0.740088 0.982217 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="1.544413 4.88037 0.25" rpy="0 0 2.894523"/><geometry><box size="0.740088 0.982217 0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="3.790892 6.047843 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.23114" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="3.790892 6.047843 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.23114" length="0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="5.328836 7.758231 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.212581" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="5.328836 7.758231 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.212581" length="0.5"/></geometry></collision>
    <visual name="cylinder_021"><origin xyz="8.220773 9.080403 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.164597" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_021"><origin xyz="8.220773 9.080403 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.164597" length="0.5"/></geometry></collision>
    <visual name="cylinder_022"><origin xyz="2.855384 3.391082 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.295307" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_022"><origin xyz="2.855384 3.391082 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.295307" length="0.5"/></geometry></collision>
    <visual name="cylinder_023"><origin xyz="6.482779 0.873446 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.328233" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_023"><origin xyz="6.482779 0.873446 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.328233" length="0.5"/></geometry></collision>
    <visual name="cylinder_024"><origin xyz="1.76932 6.529245 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.206627" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_024"><origin xyz="1.76932 6.529245 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.206627" length="0.5"/></geometry></collision>
    <visual name="cylinder_025"><origin xyz="1.101558 1.998612 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.260066" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_025"><origin xyz="1.101558 1.998612 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.260066" length="0.5"/></geometry></collision>
    <visual name="box_026"><origin xyz="1.105681 3.059405 0.25" rpy="0 0 0.599209"/><geometry><box size="0.468011 0.439259 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_026"><origin xyz="1.105681 3.059405 0.25" rpy="0 0 0.599209"/><geometry><box size="0.468011 0.439259 0.5"/></geometry></collision>
    <visual name="cylinder_027"><origin xyz="1.09552 7.830961 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.153276" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_027"><origin xyz="1.09552 7.830961 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.153276" length="0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="8.858011 2.883078 0.25" rpy="0 0 0.490389"/><geometry><box size="0.350482 0.469992 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="8.858011 2.883078 0.25" rpy="0 0 0.490389"/><geometry><box size="0.350482 0.469992 0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="4.771878 2.321382 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.160205" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="4.771878 2.321382 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.160205" length="0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="5.64852 3.201391 0.25" rpy="0 0 0"/><geometry><box size="0.441609 0.332652 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="5.64852 3.201391 0.25" rpy="0 0 0"/><geometry><box size="0.441609 0.332652 0.5"/></geometry></collision>
    <visual name="cylinder_031"><origin xyz="9.102357 8.637427 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.260081" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_031"><origin xyz="9.102357 8.637427 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.260081" length="0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="5.106098 0.775808 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.158644" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="5.106098 0.775808 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.158644" length="0.5"/></geometry></collision>
    <visual name="box_033"><origin xyz="6.974474 2.327428 0.25" rpy="0 0 0"/><geometry><box size="0.516569 0.758814 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_033"><origin xyz="6.974474 2.327428 0.25" rpy="0 0 0"/><geometry><box size="0.516569 0.758814 0.5"/></geometry></collision>
    <visual name="cylinder_034"><origin xyz="6.259054 7.176958 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.267758" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_034"><origin xyz="6.259054 7.176958 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.267758" length="0.5"/></geometry></collision>
    <visual name="box_035"><origin xyz="9.003083 3.766298 0.25" rpy="0 0 0"/><geometry><box size="0.416145 0.305564 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_035"><origin xyz="9.003083 3.766298 0.25" rpy="0 0 0"/><geometry><box size="0.416145 0.305564 0.5"/></geometry></collision>
    <visual name="box_036"><origin xyz="7.935349 3.683745 0.25" rpy="0 0 0.391757"/><geometry><box size="0.646079 0.452221 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_036"><origin xyz="7.935349 3.683745 0.25" rpy="0 0 0.391757"/><geometry><box size="0.646079 0.452221 0.5"/></geometry></collision>
    <visual name="box_037"><origin xyz="2.412195 0.775452 0.25" rpy="0 0 0"/><geometry><box size="0.998628 0.414969 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_037"><origin xyz="2.412195 0.775452 0.25" rpy="0 0 0"/><geometry><box size="0.998628 0.414969 0.5"/></geometry></collision>
    <visual name="cylinder_038"><origin xyz="8.200727 2.515616 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.170775" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_038"><origin xyz="8.200727 2.515616 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.170775" length="0.5"/></geometry></collision>
    <visual name="cylinder_039"><origin xyz="6.408843 5.381373 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.213578" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_039"><origin xyz="6.408843 5.381373 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.213578" length="0.5"/></geometry></collision>
    <visual name="box_040"><origin xyz="8.899578 1.089103 0.25" rpy="0 0 0"/><geometry><box size="0.647266 0.788656 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_040"><origin xyz="8.899578 1.089103 0.25" rpy="0 0 0"/><geometry><box size="0.647266 0.788656 0.5"/></geometry></collision>
    <visual name="cylinder_041"><origin xyz="8.775565 7.723657 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.241105" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_041"><origin xyz="8.775565 7.723657 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.241105" length="0.5"/></geometry></collision>
    <visual name="cylinder_042"><origin xyz="2.064919 2.75001 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.216473" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_042"><origin xyz="2.064919 2.75001 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.216473" length="0.5"/></geometry></collision>
    <visual name="cylinder_043"><origin xyz="4.307867 7.787122 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.167723" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_043"><origin xyz="4.307867 7.787122 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.167723" length="0.5"/></geometry></collision>
    <visual name="box_044"><origin xyz="8.966399 6.13757 0.25" rpy="0 0 0"/><geometry><box size="0.442383 0.66255 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_044"><origin xyz="8.966399 6.13757 0.25" rpy="0 0 0"/><geometry><box size="0.442383 0.66255 0.5"/></geometry></collision>
    <visual name="cylinder_045"><origin xyz="1.874553 8.446557 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.222123" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_045"><origin xyz="1.874553 8.446557 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.222123" length="0.5"/></geometry></collision>
    <visual name="box_046"><origin xyz="7.914428 1.139579 0.25" rpy="0 0 0"/><geometry><box size="0.475037 0.610555 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_046"><origin xyz="7.914428 1.139579 0.25" rpy="0 0 0"/><geometry><box size="0.475037 0.610555 0.5"/></geometry></collision>
    <visual name="cylinder_047"><origin xyz="3.942023 3.268857 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.226462" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_047"><origin xyz="3.942023 3.268857 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.226462" length="0.5"/></geometry></collision>
    <visual name="cylinder_048"><origin xyz="8.940932 4.962908 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.353084" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_048"><origin xyz="8.940932 4.962908 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.353084" length="0.5"/></geometry></collision>
    <visual name="cylinder_049"><origin xyz="3.357491 5.122224 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.241972" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_049"><origin xyz="3.357491 5.122224 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.241972" length="0.5"/></geometry></collision>
    <visual name="box_050"><origin xyz="0.807813 6.332126 0.25" rpy="0 0 0"/><geometry><box size="0.486172 0.441255 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_050"><origin xyz="0.807813 6.332126 0.25" rpy="0 0 0"/><geometry><box size="0.486172 0.441255 0.5"/></geometry></collision>
  </link>
</robot>
