<?xml version="1.0"?>
<!-- scenebench scene dev-042 (small-obstacles-v0, seed 10042, hash 5a1e126f86b04b06) -->
<robot name="scene_dev-042">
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
    <visual name="box_004"><origin xyz="6.611476 4.806968 0.25" rpy="0 0 0.877008"/><geometry><box size="0.940148 0.584942 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="6.611476 4.806968 0.25" rpy="0 0 0.877008"/><geometry><box size="0.940148 0.584942 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="8.527946 2.695963 0.25" rpy="0 0 2.042582"/><geometry><box size="0.932263 0.940386 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="8.527946 2.695963 0.25" rpy="0 0 2.042582"/><geometry><box size="0.932263 0.940386 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="5.85621 8.146254 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053457" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="5.85621 8.146254 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053457" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="7.386555 7.158269 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025583" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="7.386555 7.158269 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025583" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="3.784556 8.410518 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026399" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="3.784556 8.410518 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026399" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="0.881488 2.580965 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059072" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="0.881488 2.580965 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059072" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="4.83136 3.361811 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039431" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="4.83136 3.361811 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039431" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="5.413953 8.514364 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04827" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="5.413953 8.514364 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04827" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="1.137622 5.311387 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070421" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="1.137622 5.311387 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070421" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="2.432181 6.180857 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069203" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="2.432181 6.180857 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069203" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="1.11245 7.082355 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042349" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="1.11245 7.082355 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042349" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="8.147463 6.509845 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031292" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="8.147463 6.509845 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031292" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="6.271557 1.75805 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064443" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="6.271557 1.75805 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064443" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="8.149488 3.872623 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061433" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="8.149488 3.872623 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061433" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="8.582696 6.868695 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038038" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="8.582696 6.868695 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038038" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="0.995075 7.863285 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05922" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="0.995075 7.863285 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05922" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="3.385037 3.210262 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046335" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="3.385037 3.210262 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046335" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="7.777237 5.428499 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044466" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="7.777237 5.428499 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044466" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="2.60797 9.352546 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055589" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="2.60797 9.352546 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055589" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="9.237155 0.744261 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027437" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="9.237155 0.744261 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027437" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="4.471412 5.791563 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027201" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="4.471412 5.791563 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027201" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="4.691033 6.326101 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034023" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="4.691033 6.326101 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034023" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="6.473861 2.385308 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0548" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="6.473861 2.385308 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0548" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="0.722733 6.485228 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047327" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="0.722733 6.485228 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047327" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="2.12437 3.547212 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040508" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="2.12437 3.547212 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040508" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="6.273963 7.200266 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025859" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="6.273963 7.200266 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025859" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="2.741948 3.05887 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058889" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="2.741948 3.05887 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058889" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="3.157651 5.355494 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066792" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="3.157651 5.355494 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066792" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="8.659883 7.892031 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043594" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="8.659883 7.892031 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043594" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="6.918058 6.480871 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056986" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="6.918058 6.480871 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056986" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="5.320546 5.402793 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041637" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="5.320546 5.402793 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041637" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="4.067329 5.063425 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070968" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="4.067329 5.063425 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070968" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="2.889396 7.719785 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071302" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="2.889396 7.719785 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071302" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="1.884292 7.608166 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066089" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="1.884292 7.608166 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066089" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="4.825 4.864783 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062989" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="4.825 4.864783 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062989" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="4.086357 3.943165 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026398" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="4.086357 3.943165 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026398" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="5.690166 2.981934 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027417" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="5.690166 2.981934 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027417" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="5.642474 5.988872 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027434" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="5.642474 5.988872 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027434" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="2.613758 1.726164 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063847" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="2.613758 1.726164 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063847" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="1.504568 2.485092 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063657" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="1.504568 2.485092 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063657" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="8.723022 4.344971 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064935" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="8.723022 4.344971 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064935" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="2.941866 1.210351 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057928" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="2.941866 1.210351 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057928" length="0.5"/></geometry></collision>
    <visual name="post_046"><origin xyz="4.517851 7.941791 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072518" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_046"><origin xyz="4.517851 7.941791 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072518" length="0.5"/></geometry></collision>
    <visual name="post_047"><origin xyz="9.18824 7.762338 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046541" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_047"><origin xyz="9.18824 7.762338 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046541" length="0.5"/></geometry></collision>
    <visual name="post_048"><origin xyz="1.579018 1.126657 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066505" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_048"><origin xyz="1.579018 1.126657 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066505" length="0.5"/></geometry></collision>
    <visual name="post_049"><origin xyz="7.639665 4.868457 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038567" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_049"><origin xyz="7.639665 4.868457 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038567" length="0.5"/></geometry></collision>
    <visual name="post_050"><origin xyz="6.897761 5.877822 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047563" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_050"><origin xyz="6.897761 5.877822 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047563" length="0.5"/></geometry></collision>
    <visual name="post_051"><origin xyz="8.951199 1.315649 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026825" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_051"><origin xyz="8.951199 1.315649 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026825" length="0.5"/></geometry></collision>
    <visual name="post_052"><origin xyz="3.629364 6.368067 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065331" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_052"><origin xyz="3.629364 6.368067 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065331" length="0.5"/></geometry></collision>
    <visual name="post_053"><origin xyz="3.50875 7.783718 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035049" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_053"><origin xyz="3.50875 7.783718 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035049" length="0.5"/></geometry></collision>
    <visual name="post_054"><origin xyz="0.644909 0.652971 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037674" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_054"><origin xyz="0.644909 0.652971 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037674" length="0.5"/></geometry></collision>
    <visual name="post_055"><origin xyz="1.7113 9.368722 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062061" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_055"><origin xyz="1.7113 9.368722 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062061" length="0.5"/></geometry></collision>
    <visual name="post_056"><origin xyz="5.949048 9.292853 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030165" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_056"><origin xyz="5.949048 9.292853 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030165" length="0.5"/></geometry></collision>
    <visual name="post_057"><origin xyz="9.286196 5.995372 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026306" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_057"><origin xyz="9.286196 5.995372 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026306" length="0.5"/></geometry></collision>
    <visual name="post_058"><origin xyz="5.67662 7.429002 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048109" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_058"><origin xyz="5.67662 7.429002 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048109" length="0.5"/></geometry></collision>
    <visual name="post_059"><origin xyz="4.251152 7.413329 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068462" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_059"><origin xyz="4.251152 7.413329 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068462" length="0.5"/></geometry></collision>
    <visual name="post_060"><origin xyz="5.105494 0.761333 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041804" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_060"><origin xyz="5.105494 0.761333 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041804" length="0.5"/></geometry></collision>
    <visual name="post_061"><origin xyz="1.26999 8.591205 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031117" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_061"><origin xyz="1.26999 8.591205 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031117" length="0.5"/></geometry></collision>
    <visual name="post_062"><origin xyz="5.057073 7.086137 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065129" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_062"><origin xyz="5.057073 7.086137 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065129" length="0.5"/></geometry></collision>
    <visual name="post_063"><origin xyz="7.170338 1.914154 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039996" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_063"><origin xyz="7.170338 1.914154 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039996" length="0.5"/></geometry></collision>
    <visual name="post_064"><origin xyz="8.10475 4.49931 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048438" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_064"><origin xyz="8.10475 4.49931 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048438" length="0.5"/></geometry></collision>
    <visual name="post_065"><origin xyz="7.358017 1.205167 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060391" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_065"><origin xyz="7.358017 1.205167 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060391" length="0.5"/></geometry></collision>
    <visual name="post_066"><origin xyz="6.724044 2.93523 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038406" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_066"><origin xyz="6.724044 2.93523 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038406" length="0.5"/></geometry></collision>
    <visual name="post_067"><origin xyz="0.907438 1.159677 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054282" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_067"><origin xyz="0.907438 1.159677 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054282" length="0.5"/></geometry></collision>
    <visual name="post_068"><origin xyz="5.039741 9.194237 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066294" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_068"><origin xyz="5.039741 9.194237 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066294" length="0.5"/></geometry></collision>
    <visual name="post_069"><origin xyz="6.237146 6.562968 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03404" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_069"><origin xyz="6.237146 6.562968 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03404" length="0.5"/></geometry></collision>
    <visual name="post_070"><origin xyz="7.385103 8.962399 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069377" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_070"><origin xyz="7.385103 8.962399 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069377" length="0.5"/></geometry></collision>
    <visual name="post_071"><origin xyz="3.058469 8.966309 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071397" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_071"><origin xyz="3.058469 8.966309 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071397" length="0.5"/></geometry></collision>
    <visual name="post_072"><origin xyz="8.130763 7.241767 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049664" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_072"><origin xyz="8.130763 7.241767 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049664" length="0.5"/></geometry></collision>
    <visual name="post_073"><origin xyz="1.437303 4.003704 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032866" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_073"><origin xyz="1.437303 4.003704 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032866" length="0.5"/></geometry></collision>
    <visual name="post_074"><origin xyz="6.388626 3.745357 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072496" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_074"><origin xyz="6.388626 3.745357 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072496" length="0.5"/></geometry></collision>
    <visual name="post_075"><origin xyz="5.677955 3.877455 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057309" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_075"><origin xyz="5.677955 3.877455 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057309" length="0.5"/></geometry></collision>
  </link>
</robot>
