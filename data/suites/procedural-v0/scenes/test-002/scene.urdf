<?xml version="1.0"?>
<!-- scenebench scene test-002 (small-obstacles-v0, seed 20002, hash 8ab6913d2d70ca7b) -->
<robot name="scene_test-002">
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
    <visual name="box_004"><origin xyz="4.803951 6.909096 0.25" rpy="0 0 2.809563"/><geometry><box size="0.852169 0.971518 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="4.803951 6.909096 0.25" rpy="0 0 2.809563"/><geometry><box size="0.852169 0.971518 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.657857 7.939715 0.25" rpy="0 0 2.430574"/><geometry><box size="0.509415 0.749337 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.657857 7.939715 0.25" rpy="0 0 2.430574"/><geometry><box size="0.509415 0.749337 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="1.61687 4.002299 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061819" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="1.61687 4.002299 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061819" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="7.39543 5.374522 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052641" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="7.39543 5.374522 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052641" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="8.652741 6.739888 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046778" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="8.652741 6.739888 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046778" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="3.540191 1.229081 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046123" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="3.540191 1.229081 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046123" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="8.351031 4.119494 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041672" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="8.351031 4.119494 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041672" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="8.084081 2.510941 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046465" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="8.084081 2.510941 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046465" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="6.134459 1.965678 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052616" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="6.134459 1.965678 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052616" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="5.689773 2.862808 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064092" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="5.689773 2.862808 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064092" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="0.666024 2.48446 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032575" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="0.666024 2.48446 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032575" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="1.0369 8.145706 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040576" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="1.0369 8.145706 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040576" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="8.77576 3.652412 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07319" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="8.77576 3.652412 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07319" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="7.793347 1.865055 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052706" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="7.793347 1.865055 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052706" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="4.632718 3.115013 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028337" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="4.632718 3.115013 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028337" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="6.495988 7.728226 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036959" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="6.495988 7.728226 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036959" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="4.895202 5.681768 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062047" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="4.895202 5.681768 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062047" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="8.999148 7.32294 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052735" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="8.999148 7.32294 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052735" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="3.6168 3.553682 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028287" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="3.6168 3.553682 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028287" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="4.556358 4.000691 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031813" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="4.556358 4.000691 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031813" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="3.546673 8.910128 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036811" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="3.546673 8.910128 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036811" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="6.951402 6.673827 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046894" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="6.951402 6.673827 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046894" length="0.5"/></geometry></collision>
  </link>
</robot>
