<?xml version="1.0"?>
<!-- scenebench scene train-185 (clutter-v0, seed 185, hash d1ad7b629f7de9b5) -->
<robot name="scene_train-185">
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
    <visual name="cylinder_004"><origin xyz="2.251865 5.359606 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.246144" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_004"><origin xyz="2.251865 5.359606 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.246144" length="0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="3.261919 1.882005 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.226165" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="3.261919 1.882005 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.226165" length="0.5"/></geometry></collision>
    <visual name="cylinder_006"><origin xyz="7.015973 2.409221 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.186491" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_006"><origin xyz="7.015973 2.409221 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.186491" length="0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="8.90639 1.923241 0.25" rpy="0 0 2.23694"/><geometry><box size="0.692807 0.749792 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="8.90639 1.923241 0.25" rpy="0 0 2.23694"/><geometry><box size="0.692807 0.749792 0.5"/></geometry></collision>
    <visual name="cylinder_008"><origin xyz="4.8436 7.01597 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.336394" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_008"><origin xyz="4.8436 7.01597 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.336394" length="0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="2.183539 2.584037 0.25" rpy="0 0 0"/><geometry><box size="0.657979 0.646432 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="2.183539 2.584037 0.25" rpy="0 0 0"/><geometry><box size="0.657979 0.646432 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="1.858756 8.376487 0.25" rpy="0 0 0"/><geometry><box size="0.481448 0.740257 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="1.858756 8.376487 0.25" rpy="0 0 0"/><geometry><box size="0.481448 0.740257 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="0.862739 2.715921 0.25" rpy="0 0 0"/><geometry><box size="0.70803 0.901969 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="0.862739 2.715921 0.25" rpy="0 0 0"/><geometry><box size="0.70803 0.901969 0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="2.628593 6.982345 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.160448" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="2.628593 6.982345 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.160448" length="0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="8.901445 3.815767 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.354971" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="8.901445 3.815767 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.354971" length="0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="3.645376 7.576589 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.203395" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="3.645376 7.576589 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.203395" length="0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="3.708206 3.731423 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.389313" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="3.708206 3.731423 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.389313" length="0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="7.081259 7.171139 0.25" rpy="0 0 0"/><geometry><box size="0.5581 0.670025 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="7.081259 7.171139 0.25" rpy="0 0 0"/><geometry><box size="0.5581 0.670025 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="8.060954 8.799169 0.25" rpy="0 0 0"/><geometry><box size="0.865734 0.842242 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="8.060954 8.799169 0.25" rpy="0 0 0"/><geometry><box size="0.865734 0.842242 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="3.684099 6.140496 0.25" rpy="0 0 0"/><geometry><box size="0.794376 0.338947 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="3.684099 6.140496 0.25" rpy="0 0 0"/><geometry><box size="0.794376 0.338947 0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="6.368764 4.591238 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.153628" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="6.368764 4.591238 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.153628" length="0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="4.185929 8.946376 0.25" rpy="0 0 2.952982"/><geometry><box size="0.349149 0.458029 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="4.185929 8.946376 0.25" rpy="0 0 2.952982"/><geometry><box size="0.349149 0.458029 0.5"/></geometry></collision>
    <visual name="cylinder_021"><origin xyz="6.88166 5.793943 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.15536" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_021"><origin xyz="6.88166 5.793943 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.15536" length="0.5"/></geometry></collision>
    <visual name="cylinder_022"><origin xyz="6.022097 1.18097 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.335658" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_022"><origin xyz="6.022097 1.18097 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.335658" length="0.5"/></geometry></collision>
    <visual name="cylinder_023"><origin xyz="5.744592 3.106527 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.394815" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_023"><origin xyz="5.744592 3.106527 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.394815" length="0.5"/></geometry></collision>
    <visual name="cylinder_024"><origin xyz="4.450589 7.933856 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.180519" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_024"><origin xyz="4.450589 7.933856 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.180519" length="0.5"/></geometry></collision>
    <visual name="cylinder_025"><origin xyz="4.376823 1.215878 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.347245" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_025"><origin xyz="4.376823 1.215878 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.347245" length="0.5"/></geometry></collision>
    <visual name="cylinder_026"><origin xyz="8.12089 5.226392 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.217771" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_026"><origin xyz="8.12089 5.226392 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.217771" length="0.5"/></geometry></collision>
    <visual name="cylinder_027"><origin xyz="4.026674 2.606039 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.307566" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_027"><origin xyz="4.026674 2.606039 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.307566" length="0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="1.982468 3.818897 0.25" rpy="0 0 0"/><geometry><box size="0.345325 0.745577 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="1.982468 3.818897 0.25" rpy="0 0 0"/><geometry><box size="0.345325 0.745577 0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="1.610397 1.490011 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.382523" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="1.610397 1.490011 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.382523" length="0.5"/></geometry></collision>
    <visual name="cylinder_030"><origin xyz="6.205973 9.113894 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.181203" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_030"><origin xyz="6.205973 9.113894 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.181203" length="0.5"/></geometry></collision>
    <visual name="cylinder_031"><origin xyz="0.823133 6.746176 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.162699" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_031"><origin xyz="0.823133 6.746176 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.162699" length="0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="9.264858 6.321469 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.2293" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="9.264858 6.321469 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.2293" length="0.5"/></geometry></collision>
    <visual name="box_033"><origin xyz="5.608466 8.314891 0.25" rpy="0 0 0"/><geometry><box size="0.702523 0.464291 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_033"><origin xyz="5.608466 8.314891 0.25" rpy="0 0 0"/><geometry><box size="0.702523 0.464291 0.5"/></geometry></collision>
    <visual name="box_034"><origin xyz="5.870371 5.703008 0.25" rpy="0 0 0"/><geometry><box size="0.65631 0.754317 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_034"><origin xyz="5.870371 5.703008 0.25" rpy="0 0 0"/><geometry><box size="0.65631 0.754317 0.5"/></geometry></collision>
    <visual name="cylinder_035"><origin xyz="7.331237 1.370992 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.157263" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_035"><origin xyz="7.331237 1.370992 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.157263" length="0.5"/></geometry></collision>
    <visual name="box_036"><origin xyz="2.939155 8.321186 0.25" rpy="0 0 0"/><geometry><box size="0.366796 0.427742 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_036"><origin xyz="2.939155 8.321186 0.25" rpy="0 0 0"/><geometry><box size="0.366796 0.427742 0.5"/></geometry></collision>
    <visual name="cylinder_037"><origin xyz="4.28073 5.105754 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.327394" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_037"><origin xyz="4.28073 5.105754 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.327394" length="0.5"/></geometry></collision>
    <visual name="box_038"><origin xyz="5.004589 3.9301 0.25" rpy="0 0 1.185326"/><geometry><box size="0.478379 0.370599 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_038"><origin xyz="5.004589 3.9301 0.25" rpy="0 0 1.185326"/><geometry><box size="0.478379 0.370599 0.5"/></geometry></collision>
    <visual name="box_039"><origin xyz="7.320742 3.372296 0.25" rpy="0 0 0"/><geometry><box size="0.958369 0.407838 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_039"><origin xyz="7.320742 3.372296 0.25" rpy="0 0 0"/><geometry><box size="0.958369 0.407838 0.5"/></geometry></collision>
    <visual name="cylinder_040"><origin xyz="9.193306 9.260861 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.219739" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_040"><origin xyz="9.193306 9.260861 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.219739" length="0.5"/></geometry></collision>
    <visual name="cylinder_041"><origin xyz="8.512165 7.654324 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.254233" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_041"><origin xyz="8.512165 7.654324 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.254233" length="0.5"/></geometry></collision>
    <visual name="cylinder_042"><origin xyz="1.74513 6.877389 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.197335" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_042"><origin xyz="1.74513 6.877389 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.197335" length="0.5"/></geometry></collision>
    <visual name="box_043"><origin xyz="1.042119 5.604259 0.25" rpy="0 0 0"/><geometry><box size="0.840637 0.819524 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_043"><origin xyz="1.042119 5.604259 0.25" rpy="0 0 0"/><geometry><box size="0.840637 0.819524 0.5"/></geometry></collision>
    <visual name="cylinder_044"><origin xyz="2.70444 0.967717 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.227691" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_044"><origin xyz="2.70444 0.967717 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.227691" length="0.5"/></geometry></collision>
  </link>
</robot>
