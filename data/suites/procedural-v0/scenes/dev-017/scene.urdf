<?xml version="1.0"?>
<!-- scenebench scene dev-017 (clutter-v0, seed 10017, hash c7eb3f46d36286ba) -->
<robot name="scene_dev-017">
  <material name="wall"><color rgba="0.55 0.55 0.6 1"/></material>
  <material name="box"><color rgba="0.8 0.55 0.3 1"/></material>
  <material name="cylinder"><color rgba="0.3 0.55 0.8 1"/></material>
  <material name="post"><color rgba="0.85 0.2 0.2 1"/></material>
  <material name="polygon"><color rgba="0.4 0.7 0.4 1"/></material>
  <link name="obstacles" concave="yes">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
    <visual name="wall_000"><origin xyz="5 0.05 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_000"><origin xyz="5 0.05 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry></collision>
    <visual name="wall_001"><origin xyz="5 9.95 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_001"><origin xyz="5 9.95 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry></collision>
    <visual name="wall_002"><origin xyz="0.05 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_002"><origin xyz="0.05 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry></collision>
    <visual name="wall_003"><origin xyz="9.95 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_003"><origin xyz="9.95 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry></collision>
    <visual name="box_004"><origin xyz="5.982734 2.81709 0.25" rpy="0 0 0"/><geometry><box size="0.523073 0.57004 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.982734 2.81709 0.25" rpy="0 0 0"/><geometry><box size="0.523073 0.57004 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.997934 4.375511 0.25" rpy="0 0 1.287853"/><geometry><box size="0.589141 0.866168 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.997934 4.375511 0.25" rpy="0 0 1.287853"/><geometry><box size="0.589141 0.866168 0.5"/></geometry></collision>
    <visual name="cylinder_006"><origin xyz="1.521338 1.004675 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.23467" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_006"><origin xyz="1.521338 1.004675 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.23467" length="0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="2.674264 6.441699 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.349348" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="2.674264 6.441699 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.349348" length="0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="6.331294 8.397312 0.25" rpy="0 0 1.456636"/><geometry><box size="0.828196 0.783384 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="6.331294 8.397312 0.25" rpy="0 0 1.456636"/><geometry><box size="0.828196 0.783384 0.5"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="8.037108 4.704269 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.167085" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="8.037108 4.704269 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.167085" length="0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="3.423231 2.244736 0.25" rpy="0 0 0"/><geometry><box size="0.891619 0.815831 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="3.423231 2.244736 0.25" rpy="0 0 0"/><geometry><box size="0.891619 0.815831 0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="6.379592 5.229548 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.31644" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="6.379592 5.229548 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.31644" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="4.696499 1.152962 0.25" rpy="0 0 0"/><geometry><box size="0.738029 0.417322 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="4.696499 1.152962 0.25" rpy="0 0 0"/><geometry><box size="0.738029 0.417322 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="5.042265 7.291827 0.25" rpy="0 0 0"/><geometry><box size="0.964208 0.690026 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="5.042265 7.291827 0.25" rpy="0 0 0"/><geometry><box size="0.964208 0.690026 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="1.696362 3.20537 0.25" rpy="0 0 0"/><geometry><box size="0.964924 0.751475 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="1.696362 3.20537 0.25" rpy="0 0 0"/><geometry><box size="0.964924 0.751475 0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="8.843538 3.565592 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.291174" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="8.843538 3.565592 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.291174" length="0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="1.64704 8.684596 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.282374" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="1.64704 8.684596 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.282374" length="0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="3.854161 5.865779 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.157145" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="3.854161 5.865779 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.157145" length="0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="6.136158 1.382943 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.203879" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="6.136158 1.382943 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.203879" length="0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="3.79694 8.415887 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.212383" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="3.79694 8.415887 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.212383" length="0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="5.729542 4.012907 0.25" rpy="0 0 0"/><geometry><box size="0.330977 0.402173 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="5.729542 4.012907 0.25" rpy="0 0 0"/><geometry><box size="0.330977 0.402173 0.5"/></geometry></collision>
    <visual name="cylinder_021"><origin xyz="7.143192 1.2977 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.172788" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_021"><origin xyz="7.143192 1.2977 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.172788" length="0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="8.071504 6.402296 0.25" rpy="0 0 0"/><geometry><box size="0.638274 0.309549 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="8.071504 6.402296 0.25" rpy="0 0 0"/><geometry><box size="0.638274 0.309549 0.5"/></geometry></collision>
    <visual name="cylinder_023"><origin xyz="2.860396 7.827141 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.23" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_023"><origin xyz="2.860396 7.827141 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.23" length="0.5"/></geometry></collision>
    <visual name="cylinder_024"><origin xyz="1.798492 5.258387 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.332479" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_024"><origin xyz="1.798492 5.258387 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.332479" length="0.5"/></geometry></collision>
    <visual name="cylinder_025"><origin xyz="7.964216 2.491099 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.326014" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_025"><origin xyz="7.964216 2.491099 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.326014" length="0.5"/></geometry></collision>
    <visual name="cylinder_026"><origin xyz="4.557641 3.607938 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.192916" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_026"><origin xyz="4.557641 3.607938 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.192916" length="0.5"/></geometry></collision>
    <visual name="cylinder_027"><origin xyz="7.034166 3.38173 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.318223" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_027"><origin xyz="7.034166 3.38173 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.318223" length="0.5"/></geometry></collision>
    <visual name="cylinder_028"><origin xyz="4.203754 4.547819 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.16115" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_028"><origin xyz="4.203754 4.547819 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.16115" length="0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="9.138479 8.541985 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.249898" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="9.138479 8.541985 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.249898" length="0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="4.987638 5.296058 0.25" rpy="0 0 0"/><geometry><box size="0.565937 0.437345 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="4.987638 5.296058 0.25" rpy="0 0 0"/><geometry><box size="0.565937 0.437345 0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="2.72562 0.962179 0.25" rpy="0 0 1.305732"/><geometry><box size="0.614757 0.353859 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="2.72562 0.962179 0.25" rpy="0 0 1.305732"/><geometry><box size="0.614757 0.353859 0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="7.956296 7.728035 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.161644" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="7.956296 7.728035 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.161644" length="0.5"/></geometry></collision>
    <visual name="cylinder_033"><origin xyz="7.606799 5.580894 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.175192" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_033"><origin xyz="7.606799 5.580894 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.175192" length="0.5"/></geometry></collision>
    <visual name="box_034"><origin xyz="4.882508 2.368621 0.25" rpy="0 0 0"/><geometry><box size="0.609305 0.968101 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_034"><origin xyz="4.882508 2.368621 0.25" rpy="0 0 0"/><geometry><box size="0.609305 0.968101 0.5"/></geometry></collision>
    <visual name="box_035"><origin xyz="9.174213 5.790053 0.25" rpy="0 0 1.801382"/><geometry><box size="0.473817 0.30658 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_035"><origin xyz="9.174213 5.790053 0.25" rpy="0 0 1.801382"/><geometry><box size="0.473817 0.30658 0.5"/></geometry></collision>
    <visual name="box_036"><origin xyz="8.764426 1.416979 0.25" rpy="0 0 0"/><geometry><box size="0.588086 0.420687 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_036"><origin xyz="8.764426 1.416979 0.25" rpy="0 0 0"/><geometry><box size="0.588086 0.420687 0.5"/></geometry></collision>
    <visual name="cylinder_037"><origin xyz="7.132107 4.481419 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.157873" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_037"><origin xyz="7.132107 4.481419 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.157873" length="0.5"/></geometry></collision>
    <visual name="box_038"><origin xyz="8.093167 9.083711 0.25" rpy="0 0 0"/><geometry><box size="0.646614 0.63207 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_038"><origin xyz="8.093167 9.083711 0.25" rpy="0 0 0"/><geometry><box size="0.646614 0.63207 0.5"/></geometry></collision>
    <visual name="cylinder_039"><origin xyz="2.574496 8.989231 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.179796" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_039"><origin xyz="2.574496 8.989231 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.179796" length="0.5"/></geometry></collision>
    <visual name="box_040"><origin xyz="4.906894 6.27353 0.25" rpy="0 0 0"/><geometry><box size="0.697005 0.300931 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_040"><origin xyz="4.906894 6.27353 0.25" rpy="0 0 0"/><geometry><box size="0.697005 0.300931 0.5"/></geometry></collision>
    <visual name="box_041"><origin xyz="8.953054 7.263398 0.25" rpy="0 0 0"/><geometry><box size="0.517024 0.608032 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_041"><origin xyz="8.953054 7.263398 0.25" rpy="0 0 0"/><geometry><box size="0.517024 0.608032 0.5"/></geometry></collision>
    <visual name="box_042"><origin xyz="1.363741 7.508747 0.25" rpy="0 0 0"/><geometry><box size="0.873254 0.687609 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_042"><origin xyz="1.363741 7.508747 0.25" rpy="0 0 0"/><geometry><box size="0.873254 0.687609 0.5"/></geometry></collision>
    <visual name="cylinder_043"><origin xyz="6.868818 6.547487 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.312206" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_043"><origin xyz="6.868818 6.547487 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.312206" length="0.5"/></geometry></collision>
    <visual name="cylinder_044"><origin xyz="4.614304 9.088224 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.3006" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_044"><origin xyz="4.614304 9.088224 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.3006" length="0.5"/></geometry></collision>
    <visual name="cylinder_045"><origin xyz="3.740331 7.400369 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.175708" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_045"><origin xyz="3.740331 7.400369 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.175708" length="0.5"/></geometry></collision>
  </link>
</robot>
