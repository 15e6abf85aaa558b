<?xml version="1.0"?>
<!-- scenebench scene dev-010 (small-obstacles-v0, seed 10010, hash ca371d003c836448) -->
<robot name="scene_dev-010">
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
    <visual name="box_004"><origin xyz="3.649978 6.188907 0.25" rpy="0 0 1.560525"/><geometry><box size="0.405034 0.608211 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="3.649978 6.188907 0.25" rpy="0 0 1.560525"/><geometry><box size="0.405034 0.608211 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="4.765889 4.85155 0.25" rpy="0 0 0.526699"/><geometry><box size="0.439165 0.437191 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="4.765889 4.85155 0.25" rpy="0 0 0.526699"/><geometry><box size="0.439165 0.437191 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="2.796066 1.188646 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043914" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="2.796066 1.188646 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043914" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="4.866524 7.163873 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035283" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="4.866524 7.163873 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035283" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="5.252357 8.92226 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061633" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="5.252357 8.92226 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061633" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="7.789351 4.76844 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048989" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="7.789351 4.76844 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048989" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="1.164739 8.145643 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030249" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="1.164739 8.145643 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030249" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="6.302558 3.417171 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063257" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="6.302558 3.417171 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063257" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="8.945005 5.452716 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066522" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="8.945005 5.452716 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066522" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="6.858002 3.67826 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07361" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="6.858002 3.67826 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07361" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="3.26341 8.051586 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027013" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="3.26341 8.051586 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027013" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="6.507064 0.864758 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055621" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="6.507064 0.864758 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055621" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="8.304193 8.492708 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074294" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="8.304193 8.492708 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074294" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="0.769426 1.66546 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065917" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="0.769426 1.66546 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065917" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="5.646155 0.610951 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03141" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="5.646155 0.610951 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03141" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="1.005326 0.855754 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073734" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="1.005326 0.855754 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073734" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="1.158268 5.103052 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073502" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="1.158268 5.103052 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073502" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="1.728839 9.052869 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070063" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="1.728839 9.052869 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070063" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="5.968718 1.082835 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064086" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="5.968718 1.082835 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064086" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="6.284454 6.126021 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029349" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="6.284454 6.126021 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029349" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="9.282265 1.826305 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04673" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="9.282265 1.826305 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04673" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="4.069285 8.158171 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030027" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="4.069285 8.158171 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030027" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="3.90486 1.364239 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064107" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="3.90486 1.364239 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064107" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="9.006698 8.586542 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046655" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="9.006698 8.586542 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046655" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="8.010375 0.994652 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069316" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="8.010375 0.994652 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069316" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="0.646688 2.564241 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041605" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="0.646688 2.564241 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041605" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="4.84653 7.980721 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036091" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="4.84653 7.980721 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036091" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="2.246606 8.421464 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067574" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="2.246606 8.421464 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067574" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="4.815309 2.101053 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046285" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="4.815309 2.101053 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046285" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="2.420609 3.63539 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064339" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="2.420609 3.63539 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064339" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="5.168912 5.67989 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034005" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="5.168912 5.67989 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034005" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="6.402304 9.116992 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059319" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="6.402304 9.116992 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059319" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="2.798487 7.425415 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030475" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="2.798487 7.425415 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030475" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="5.398452 7.484927 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034311" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="5.398452 7.484927 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034311" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="8.797296 0.833265 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065401" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="8.797296 0.833265 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065401" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="6.056455 7.797674 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030369" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="6.056455 7.797674 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030369" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="6.319645 2.709565 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071246" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="6.319645 2.709565 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071246" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="8.166782 1.584854 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06919" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="8.166782 1.584854 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06919" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="8.511513 4.722618 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051117" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="8.511513 4.722618 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051117" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="1.117502 8.801037 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03593" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="1.117502 8.801037 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03593" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="5.350776 4.292517 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048425" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="5.350776 4.292517 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048425" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="7.341165 1.425927 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05585" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="7.341165 1.425927 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05585" length="0.5"/></geometry></collision>
  </link>
</robot>
