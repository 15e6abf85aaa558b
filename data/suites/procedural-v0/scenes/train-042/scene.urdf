<?xml version="1.0"?>
<!-- scenebench scene train-042 (small-obstacles-v0, seed 42, hash b0ebaa1d30f72cd2) -->
<robot name="scene_train-042">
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
    <visual name="box_004"><origin xyz="7.684769 4.401009 0.25" rpy="0 0 0.295867"/><geometry><box size="0.915159 0.818421 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="7.684769 4.401009 0.25" rpy="0 0 0.295867"/><geometry><box size="0.915159 0.818421 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.326939 5.534931 0.25" rpy="0 0 1.984432"/><geometry><box size="0.43829 0.896579 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.326939 5.534931 0.25" rpy="0 0 1.984432"/><geometry><box size="0.43829 0.896579 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="8.852587 7.728158 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034732" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="8.852587 7.728158 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034732" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="6.79388 7.398669 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073375" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="6.79388 7.398669 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073375" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="3.293089 3.730505 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048478" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="3.293089 3.730505 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048478" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="1.956819 1.373231 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048785" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="1.956819 1.373231 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048785" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="2.323712 6.664177 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046858" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="2.323712 6.664177 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046858" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="8.260246 6.962598 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040618" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="8.260246 6.962598 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040618" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="8.256146 7.986691 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044374" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="8.256146 7.986691 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044374" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="2.925615 6.788456 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031988" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="2.925615 6.788456 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031988" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="4.597375 5.673664 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03199" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="4.597375 5.673664 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03199" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="1.222395 6.650349 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048555" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="1.222395 6.650349 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048555" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="5.639314 7.596989 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056736" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="5.639314 7.596989 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056736" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="5.525078 5.58023 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040198" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="5.525078 5.58023 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040198" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="4.103581 8.46335 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036697" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="4.103581 8.46335 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036697" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="0.671367 2.857562 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03968" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="0.671367 2.857562 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03968" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="6.586782 5.558915 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064195" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="6.586782 5.558915 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064195" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="6.610273 4.082591 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065701" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="6.610273 4.082591 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065701" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="5.010239 1.592659 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059816" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="5.010239 1.592659 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059816" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="4.472332 3.834008 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040076" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="4.472332 3.834008 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040076" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="6.276769 3.645764 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029382" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="6.276769 3.645764 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029382" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="6.95713 2.705526 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073459" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="6.95713 2.705526 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073459" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="7.731759 7.125524 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047468" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="7.731759 7.125524 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047468" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="2.767967 1.044631 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07013" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="2.767967 1.044631 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07013" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="4.566608 2.083161 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040298" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="4.566608 2.083161 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040298" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="5.776352 1.832373 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067831" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="5.776352 1.832373 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067831" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="0.927554 4.174913 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027081" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="0.927554 4.174913 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027081" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="4.94111 3.33264 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032226" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="4.94111 3.33264 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032226" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="1.113349 5.858917 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03353" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="1.113349 5.858917 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03353" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="9.166177 5.794399 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042343" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="9.166177 5.794399 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042343" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="4.826574 7.770805 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029136" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="4.826574 7.770805 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029136" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="4.869252 4.908929 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071891" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="4.869252 4.908929 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071891" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="5.702935 4.740196 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038349" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="5.702935 4.740196 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038349" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="3.349376 5.20259 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046946" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="3.349376 5.20259 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046946" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="9.076916 2.356097 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026871" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="9.076916 2.356097 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026871" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="5.537554 3.735038 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066489" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="5.537554 3.735038 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066489" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="8.020864 3.207961 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072645" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="8.020864 3.207961 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072645" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="9.273227 1.713157 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027246" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="9.273227 1.713157 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027246" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="7.436359 8.829766 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069672" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="7.436359 8.829766 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069672" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="1.602186 1.856829 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054969" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="1.602186 1.856829 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054969" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="8.670708 2.02506 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040516" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="8.670708 2.02506 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040516" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="5.062033 6.903772 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054056" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="5.062033 6.903772 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054056" length="0.5"/></geometry></collision>
    <visual name="post_046"><origin xyz="2.057801 7.98042 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06077" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_046"><origin xyz="2.057801 7.98042 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06077" length="0.5"/></geometry></collision>
    <visual name="post_047"><origin xyz="7.342043 1.384366 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031188" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_047"><origin xyz="7.342043 1.384366 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031188" length="0.5"/></geometry></collision>
    <visual name="post_048"><origin xyz="9.190113 3.996266 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040047" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_048"><origin xyz="9.190113 3.996266 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040047" length="0.5"/></geometry></collision>
    <visual name="post_049"><origin xyz="2.907173 9.163123 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026243" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_049"><origin xyz="2.907173 9.163123 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026243" length="0.5"/></geometry></collision>
    <visual name="post_050"><origin xyz="5.540941 6.312956 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030295" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_050"><origin xyz="5.540941 6.312956 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030295" length="0.5"/></geometry></collision>
    <visual name="post_051"><origin xyz="5.941217 9.243628 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065218" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_051"><origin xyz="5.941217 9.243628 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065218" length="0.5"/></geometry></collision>
    <visual name="post_052"><origin xyz="1.169611 8.2284 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064841" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_052"><origin xyz="1.169611 8.2284 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064841" length="0.5"/></geometry></collision>
    <visual name="post_053"><origin xyz="8.603842 6.01045 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045629" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_053"><origin xyz="8.603842 6.01045 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045629" length="0.5"/></geometry></collision>
    <visual name="post_054"><origin xyz="3.767004 4.273644 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057597" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_054"><origin xyz="3.767004 4.273644 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057597" length="0.5"/></geometry></collision>
    <visual name="post_055"><origin xyz="2.419291 7.41094 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065828" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_055"><origin xyz="2.419291 7.41094 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065828" length="0.5"/></geometry></collision>
    <visual name="post_056"><origin xyz="1.131725 0.752277 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054722" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_056"><origin xyz="1.131725 0.752277 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054722" length="0.5"/></geometry></collision>
    <visual name="post_057"><origin xyz="1.509945 9.125511 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033277" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_057"><origin xyz="1.509945 9.125511 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033277" length="0.5"/></geometry></collision>
    <visual name="post_058"><origin xyz="2.890257 1.605411 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030775" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_058"><origin xyz="2.890257 1.605411 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030775" length="0.5"/></geometry></collision>
    <visual name="post_059"><origin xyz="3.957578 3.216313 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050226" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_059"><origin xyz="3.957578 3.216313 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050226" length="0.5"/></geometry></collision>
    <visual name="post_060"><origin xyz="8.675048 8.44109 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027174" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_060"><origin xyz="8.675048 8.44109 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027174" length="0.5"/></geometry></collision>
    <visual name="post_061"><origin xyz="1.878684 2.4201 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037469" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_061"><origin xyz="1.878684 2.4201 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037469" length="0.5"/></geometry></collision>
    <visual name="post_062"><origin xyz="9.080211 4.812922 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041418" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_062"><origin xyz="9.080211 4.812922 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041418" length="0.5"/></geometry></collision>
    <visual name="post_063"><origin xyz="5.347261 8.415893 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057629" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_063"><origin xyz="5.347261 8.415893 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057629" length="0.5"/></geometry></collision>
    <visual name="post_064"><origin xyz="6.909022 8.535047 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031605" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_064"><origin xyz="6.909022 8.535047 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031605" length="0.5"/></geometry></collision>
    <visual name="post_065"><origin xyz="6.120921 1.031938 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061286" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_065"><origin xyz="6.120921 1.031938 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061286" length="0.5"/></geometry></collision>
    <visual name="post_066"><origin xyz="0.928034 9.27221 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03187" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_066"><origin xyz="0.928034 9.27221 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03187" length="0.5"/></geometry></collision>
    <visual name="post_067"><origin xyz="7.586449 7.932598 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049608" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_067"><origin xyz="7.586449 7.932598 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049608" length="0.5"/></geometry></collision>
    <visual name="post_068"><origin xyz="4.202361 7.68835 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058562" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_068"><origin xyz="4.202361 7.68835 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058562" length="0.5"/></geometry></collision>
    <visual name="post_069"><origin xyz="2.751242 3.669082 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040722" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_069"><origin xyz="2.751242 3.669082 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040722" length="0.5"/></geometry></collision>
    <visual name="post_070"><origin xyz="5.864928 6.823744 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025615" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_070"><origin xyz="5.864928 6.823744 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025615" length="0.5"/></geometry></collision>
    <visual name="post_071"><origin xyz="8.301586 1.142911 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074955" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_071"><origin xyz="8.301586 1.142911 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074955" length="0.5"/></geometry></collision>
    <visual name="post_072"><origin xyz="6.62371 6.471225 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029522" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_072"><origin xyz="6.62371 6.471225 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029522" length="0.5"/></geometry></collision>
    <visual name="post_073"><origin xyz="1.501614 7.712326 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03491" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_073"><origin xyz="1.501614 7.712326 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03491" length="0.5"/></geometry></collision>
    <visual name="post_074"><origin xyz="9.024255 6.531437 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026808" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_074"><origin xyz="9.024255 6.531437 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026808" length="0.5"/></geometry></collision>
    <visual name="post_075"><origin xyz="7.954522 2.437818 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06747" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_075"><origin xyz="7.954522 2.437818 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06747" length="0.5"/></geometry></collision>
  </link>
</robot>
