<?xml version="1.0"?>
<!-- scenebench scene test-010 (small-obstacles-v0, seed 20010, hash 6075cb2c15857548) -->
<robot name="scene_test-010">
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
    <visual name="box_004"><origin xyz="4.186118 4.761184 0.25" rpy="0 0 3.091539"/><geometry><box size="0.406827 0.861215 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="4.186118 4.761184 0.25" rpy="0 0 3.091539"/><geometry><box size="0.406827 0.861215 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.381437 6.905696 0.25" rpy="0 0 1.136126"/><geometry><box size="0.926444 0.549835 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.381437 6.905696 0.25" rpy="0 0 1.136126"/><geometry><box size="0.926444 0.549835 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="6.670322 2.389549 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068061" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="6.670322 2.389549 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068061" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="0.881766 8.216943 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043685" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="0.881766 8.216943 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043685" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="9.201826 3.511506 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069762" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="9.201826 3.511506 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069762" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="2.433427 8.236359 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025228" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="2.433427 8.236359 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025228" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="0.746328 0.631473 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048218" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="0.746328 0.631473 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048218" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="5.005179 6.453371 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07014" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="5.005179 6.453371 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07014" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="1.540917 2.010378 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052984" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="1.540917 2.010378 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052984" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="8.577279 1.347269 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068657" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="8.577279 1.347269 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068657" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="6.615905 6.055203 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058094" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="6.615905 6.055203 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058094" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="4.679028 3.80881 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029871" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="4.679028 3.80881 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029871" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="1.943355 8.668466 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072712" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="1.943355 8.668466 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072712" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="4.748708 2.186682 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074035" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="4.748708 2.186682 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074035" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="5.950462 3.895926 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066761" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="5.950462 3.895926 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066761" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="5.853041 8.587023 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070108" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="5.853041 8.587023 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070108" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="7.812002 4.259464 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048552" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="7.812002 4.259464 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048552" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="5.724322 7.921366 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040762" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="5.724322 7.921366 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040762" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="9.295709 6.354014 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043589" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="9.295709 6.354014 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043589" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="5.993734 2.331443 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036086" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="5.993734 2.331443 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036086" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="2.476345 5.543501 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027144" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="2.476345 5.543501 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027144" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="2.575266 0.692221 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072929" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="2.575266 0.692221 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072929" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="3.446475 1.533861 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054119" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="3.446475 1.533861 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054119" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="4.455548 5.817047 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073556" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="4.455548 5.817047 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073556" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="6.825999 0.888397 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046366" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="6.825999 0.888397 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046366" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="4.550443 7.283319 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070087" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="4.550443 7.283319 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070087" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="6.244666 8.098361 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030561" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="6.244666 8.098361 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030561" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="3.814276 2.463397 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055246" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="3.814276 2.463397 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055246" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="7.915289 1.51886 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031008" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="7.915289 1.51886 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031008" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="8.546302 6.113652 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056958" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="8.546302 6.113652 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056958" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="3.784194 6.740067 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051655" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="3.784194 6.740067 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051655" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="1.095793 6.848395 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070556" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="1.095793 6.848395 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070556" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="8.595483 6.874586 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046214" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="8.595483 6.874586 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046214" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="5.299824 0.68537 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027882" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="5.299824 0.68537 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027882" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="4.85429 8.113727 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071894" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="4.85429 8.113727 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071894" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="0.954362 4.688798 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039417" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="0.954362 4.688798 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039417" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="6.069591 0.817579 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031407" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="6.069591 0.817579 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031407" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="5.817613 1.55775 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074968" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="5.817613 1.55775 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074968" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="5.100957 5.64901 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05128" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="5.100957 5.64901 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05128" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="8.680511 7.706057 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043259" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="8.680511 7.706057 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043259" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="5.73743 3.230809 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062347" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="5.73743 3.230809 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062347" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="7.455522 4.838412 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055514" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="7.455522 4.838412 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055514" length="0.5"/></geometry></collision>
  </link>
</robot>
