<?xml version="1.0"?>
<!-- scenebench scene train-082 (small-obstacles-v0, seed 82, hash fccff165cec0a6fa) -->
<robot name="scene_train-082">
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
    <visual name="box_004"><origin xyz="5.177891 3.623549 0.25" rpy="0 0 0.328386"/><geometry><box size="0.917598 0.447369 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.177891 3.623549 0.25" rpy="0 0 0.328386"/><geometry><box size="0.917598 0.447369 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="4.960416 7.545622 0.25" rpy="0 0 1.281935"/><geometry><box size="0.482737 0.762343 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="4.960416 7.545622 0.25" rpy="0 0 1.281935"/><geometry><box size="0.482737 0.762343 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="7.309704 4.586398 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038121" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="7.309704 4.586398 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038121" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="7.143123 6.694537 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045607" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="7.143123 6.694537 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045607" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="6.100788 1.541905 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064947" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="6.100788 1.541905 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064947" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="1.609995 1.696659 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063092" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="1.609995 1.696659 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063092" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="4.980904 1.140745 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05198" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="4.980904 1.140745 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05198" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="7.197778 2.095035 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06699" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="7.197778 2.095035 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06699" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="8.9506 1.30583 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048015" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="8.9506 1.30583 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048015" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="7.394602 1.202507 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029506" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="7.394602 1.202507 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029506" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="5.724971 4.746523 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048638" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="5.724971 4.746523 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048638" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="7.689867 6.638118 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050707" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="7.689867 6.638118 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050707" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="9.195088 4.820388 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055235" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="9.195088 4.820388 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055235" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="2.289796 3.934388 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039241" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="2.289796 3.934388 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039241" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="8.76511 3.974854 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068926" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="8.76511 3.974854 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068926" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="1.245781 4.336617 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043849" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="1.245781 4.336617 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043849" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="4.246534 9.027665 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045543" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="4.246534 9.027665 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045543" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="1.039654 6.201224 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054746" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="1.039654 6.201224 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054746" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="3.79439 8.129876 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048716" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="3.79439 8.129876 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048716" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="5.364311 9.072936 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074447" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="5.364311 9.072936 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074447" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="6.082104 8.858848 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067915" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="6.082104 8.858848 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067915" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="1.461213 0.831617 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050567" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="1.461213 0.831617 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050567" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="6.645019 8.59551 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029191" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="6.645019 8.59551 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029191" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="2.456373 6.278536 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06093" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="2.456373 6.278536 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06093" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="9.186248 6.096853 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031365" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="9.186248 6.096853 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031365" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="6.741117 1.596843 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034957" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="6.741117 1.596843 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034957" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="6.604441 2.11809 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04818" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="6.604441 2.11809 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04818" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="6.626567 5.896387 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047995" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="6.626567 5.896387 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047995" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="8.958006 9.30684 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068283" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="8.958006 9.30684 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068283" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="8.437714 5.856908 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034001" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="8.437714 5.856908 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034001" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="1.04656 5.038836 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041444" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="1.04656 5.038836 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041444" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="8.956352 7.758515 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04285" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="8.956352 7.758515 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04285" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="1.714783 2.630028 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054266" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="1.714783 2.630028 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054266" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="7.709786 7.614206 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061674" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="7.709786 7.614206 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061674" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="2.079977 8.02143 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033529" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="2.079977 8.02143 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033529" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="3.990408 5.651594 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069716" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="3.990408 5.651594 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069716" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="2.029725 5.173743 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036901" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="2.029725 5.173743 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036901" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="3.224928 7.133688 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030129" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="3.224928 7.133688 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030129" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="8.226093 1.241865 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037609" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="8.226093 1.241865 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037609" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="3.842883 1.493628 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028504" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="3.842883 1.493628 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028504" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="4.152014 3.353979 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06164" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="4.152014 3.353979 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06164" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="1.987167 3.381213 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066982" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="1.987167 3.381213 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066982" length="0.5"/></geometry></collision>
  </link>
</robot>
