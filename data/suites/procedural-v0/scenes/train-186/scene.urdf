<?xml version="1.0"?>
<!-- scenebench scene train-186 (small-obstacles-v0, seed 186, hash aff68f8090db73e2) -->
<robot name="scene_train-186">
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
    <visual name="box_004"><origin xyz="5.463093 6.3205 0.25" rpy="0 0 1.916522"/><geometry><box size="0.923377 0.832693 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.463093 6.3205 0.25" rpy="0 0 1.916522"/><geometry><box size="0.923377 0.832693 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="8.599873 8.939528 0.25" rpy="0 0 0.368984"/><geometry><box size="0.568103 0.703411 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="8.599873 8.939528 0.25" rpy="0 0 0.368984"/><geometry><box size="0.568103 0.703411 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="9.329599 1.749119 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055034" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="9.329599 1.749119 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055034" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="7.554 4.942261 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041274" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="7.554 4.942261 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041274" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="8.878943 7.009013 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064881" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="8.878943 7.009013 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064881" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="2.059963 5.22357 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048576" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="2.059963 5.22357 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048576" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="8.944078 2.900599 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074035" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="8.944078 2.900599 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074035" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="1.31855 2.632455 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05143" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="1.31855 2.632455 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05143" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="3.495408 3.351881 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040875" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="3.495408 3.351881 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040875" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="0.659386 3.874286 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040303" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="0.659386 3.874286 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040303" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="2.918305 0.809224 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036809" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="2.918305 0.809224 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036809" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="3.381733 7.883103 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069143" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="3.381733 7.883103 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069143" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="4.478368 5.48708 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070128" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="4.478368 5.48708 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070128" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="6.845977 4.759343 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051554" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="6.845977 4.759343 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051554" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="2.757502 6.970093 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056053" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="2.757502 6.970093 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056053" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="7.034142 2.708983 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043931" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="7.034142 2.708983 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043931" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="4.022378 2.09957 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047235" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="4.022378 2.09957 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047235" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="4.75413 7.842876 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069652" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="4.75413 7.842876 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069652" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="2.252995 1.560766 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06473" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="2.252995 1.560766 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06473" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="1.362601 4.838847 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044758" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="1.362601 4.838847 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044758" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="0.905702 7.066913 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035136" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="0.905702 7.066913 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035136" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="9.160728 5.052796 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06029" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="9.160728 5.052796 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06029" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="4.239985 6.651871 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025457" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="4.239985 6.651871 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025457" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="1.84443 6.46734 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02601" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="1.84443 6.46734 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02601" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="2.913456 1.53113 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068483" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="2.913456 1.53113 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068483" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="8.575234 5.256436 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055109" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="8.575234 5.256436 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055109" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="7.8409 2.049159 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057449" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="7.8409 2.049159 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057449" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="3.864457 1.085716 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05802" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="3.864457 1.085716 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05802" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="6.142762 3.929757 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054775" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="6.142762 3.929757 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054775" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="1.415307 8.340154 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031871" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="1.415307 8.340154 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031871" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="1.328346 7.692214 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054796" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="1.328346 7.692214 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054796" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="3.865613 8.827823 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043865" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="3.865613 8.827823 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043865" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="7.374004 0.719177 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053765" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="7.374004 0.719177 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053765" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="6.736075 5.559692 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065396" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="6.736075 5.559692 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065396" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="2.230726 8.818587 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048078" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="2.230726 8.818587 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048078" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="5.81498 9.154257 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030978" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="5.81498 9.154257 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030978" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="4.733636 8.656959 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04643" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="4.733636 8.656959 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04643" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="9.01745 7.851897 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044781" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="9.01745 7.851897 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044781" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="1.146864 1.286379 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047108" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="1.146864 1.286379 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047108" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="3.121788 2.473059 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050105" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="3.121788 2.473059 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050105" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="6.160765 5.306527 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064072" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="6.160765 5.306527 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064072" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="5.090416 4.13217 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044964" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="5.090416 4.13217 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044964" length="0.5"/></geometry></collision>
    <visual name="post_046"><origin xyz="1.507732 1.916911 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048725" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_046"><origin xyz="1.507732 1.916911 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048725" length="0.5"/></geometry></collision>
    <visual name="post_047"><origin xyz="8.003113 0.70762 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029664" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_047"><origin xyz="8.003113 0.70762 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029664" length="0.5"/></geometry></collision>
    <visual name="post_048"><origin xyz="3.476307 5.485911 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051834" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_048"><origin xyz="3.476307 5.485911 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051834" length="0.5"/></geometry></collision>
    <visual name="post_049"><origin xyz="2.232434 4.673604 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035834" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_049"><origin xyz="2.232434 4.673604 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035834" length="0.5"/></geometry></collision>
    <visual name="post_050"><origin xyz="6.581233 8.117555 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055981" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_050"><origin xyz="6.581233 8.117555 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055981" length="0.5"/></geometry></collision>
    <visual name="post_051"><origin xyz="5.273362 1.664627 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033683" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_051"><origin xyz="5.273362 1.664627 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033683" length="0.5"/></geometry></collision>
    <visual name="post_052"><origin xyz="7.225855 3.869869 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068475" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_052"><origin xyz="7.225855 3.869869 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068475" length="0.5"/></geometry></collision>
    <visual name="post_053"><origin xyz="6.888271 1.419829 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031836" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_053"><origin xyz="6.888271 1.419829 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031836" length="0.5"/></geometry></collision>
    <visual name="post_054"><origin xyz="6.722432 7.049049 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029607" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_054"><origin xyz="6.722432 7.049049 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029607" length="0.5"/></geometry></collision>
    <visual name="post_055"><origin xyz="4.083038 4.556901 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060615" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_055"><origin xyz="4.083038 4.556901 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060615" length="0.5"/></geometry></collision>
    <visual name="post_056"><origin xyz="7.625824 6.881588 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038685" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_056"><origin xyz="7.625824 6.881588 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038685" length="0.5"/></geometry></collision>
    <visual name="post_057"><origin xyz="9.02306 4.005247 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025244" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_057"><origin xyz="9.02306 4.005247 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025244" length="0.5"/></geometry></collision>
    <visual name="post_058"><origin xyz="6.067702 2.03247 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072686" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_058"><origin xyz="6.067702 2.03247 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072686" length="0.5"/></geometry></collision>
    <visual name="post_059"><origin xyz="3.286237 4.52882 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05807" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_059"><origin xyz="3.286237 4.52882 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05807" length="0.5"/></geometry></collision>
    <visual name="post_060"><origin xyz="2.947212 8.913382 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028531" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_060"><origin xyz="2.947212 8.913382 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028531" length="0.5"/></geometry></collision>
    <visual name="post_061"><origin xyz="4.539757 1.231176 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060084" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_061"><origin xyz="4.539757 1.231176 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060084" length="0.5"/></geometry></collision>
    <visual name="post_062"><origin xyz="5.4556 7.777415 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031705" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_062"><origin xyz="5.4556 7.777415 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031705" length="0.5"/></geometry></collision>
    <visual name="post_063"><origin xyz="8.297663 2.405625 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033688" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_063"><origin xyz="8.297663 2.405625 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033688" length="0.5"/></geometry></collision>
    <visual name="post_064"><origin xyz="7.972226 6.264227 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048356" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_064"><origin xyz="7.972226 6.264227 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048356" length="0.5"/></geometry></collision>
    <visual name="post_065"><origin xyz="1.424832 0.67319 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031452" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_065"><origin xyz="1.424832 0.67319 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031452" length="0.5"/></geometry></collision>
    <visual name="post_066"><origin xyz="0.815014 5.217483 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049123" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_066"><origin xyz="0.815014 5.217483 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049123" length="0.5"/></geometry></collision>
    <visual name="post_067"><origin xyz="8.474397 3.541423 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031565" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_067"><origin xyz="8.474397 3.541423 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031565" length="0.5"/></geometry></collision>
    <visual name="post_068"><origin xyz="2.31289 2.62761 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062092" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_068"><origin xyz="2.31289 2.62761 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062092" length="0.5"/></geometry></collision>
    <visual name="post_069"><origin xyz="5.858025 0.920217 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031308" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_069"><origin xyz="5.858025 0.920217 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031308" length="0.5"/></geometry></collision>
    <visual name="post_070"><origin xyz="7.705584 8.363115 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029737" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_070"><origin xyz="7.705584 8.363115 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029737" length="0.5"/></geometry></collision>
    <visual name="post_071"><origin xyz="7.503322 1.314152 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061808" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_071"><origin xyz="7.503322 1.314152 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061808" length="0.5"/></geometry></collision>
    <visual name="post_072"><origin xyz="0.924198 2.253435 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038471" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_072"><origin xyz="0.924198 2.253435 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038471" length="0.5"/></geometry></collision>
    <visual name="post_073"><origin xyz="8.003135 4.285772 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049996" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_073"><origin xyz="8.003135 4.285772 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049996" length="0.5"/></geometry></collision>
    <visual name="post_074"><origin xyz="0.67908 2.758674 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048017" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_074"><origin xyz="0.67908 2.758674 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048017" length="0.5"/></geometry></collision>
    <visual name="post_075"><origin xyz="8.58335 1.11956 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034468" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_075"><origin xyz="8.58335 1.11956 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034468" length="0.5"/></geometry></collision>
  </link>
</robot>
