<?xml version="1.0"?>
<!-- scenebench scene test-043 (rooms-v0, seed 20043, hash 12a8749af699e51f) -->
<robot name="scene_test-043">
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
    <visual name="wall_004"><origin xyz="3.441957 0.426825 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.653649 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.441957 0.426825 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.653649 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="3.441957 2.242923 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.578548 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="3.441957 2.242923 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.578548 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="3.441957 3.760781 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.457167 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="3.441957 3.760781 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.457167 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="3.441957 5.873807 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.368885 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="3.441957 5.873807 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.368885 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="3.441957 7.372756 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.629013 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="3.441957 7.372756 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.629013 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.441957 9.393631 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.012738 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.441957 9.393631 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.012738 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="6.564594 0.668305 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.13661 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="6.564594 0.668305 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.13661 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="6.564594 2.484404 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.095587 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="6.564594 2.484404 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.095587 0.5"/></geometry></collision>
    <visual name="wall_012"><origin xyz="6.564594 4.055311 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.046228 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_012"><origin xyz="6.564594 4.055311 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.046228 0.5"/></geometry></collision>
    <visual name="wall_013"><origin xyz="6.564594 6.168337 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.779825 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_013"><origin xyz="6.564594 6.168337 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.779825 0.5"/></geometry></collision>
    <visual name="wall_014"><origin xyz="6.564594 6.725423 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.334347 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_014"><origin xyz="6.564594 6.725423 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.334347 0.5"/></geometry></collision>
    <visual name="wall_015"><origin xyz="6.564594 8.746298 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.307403 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_015"><origin xyz="6.564594 8.746298 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.307403 0.5"/></geometry></collision>
    <visual name="wall_016"><origin xyz="1.103506 3.032197 0.25" rpy="0 0 0"/><geometry><box size="2.007012 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_016"><origin xyz="1.103506 3.032197 0.25" rpy="0 0 0"/><geometry><box size="2.007012 0.1 0.5"/></geometry></collision>
    <visual name="wall_017"><origin xyz="3.124485 3.032197 0.25" rpy="0 0 0"/><geometry><box size="0.634945 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_017"><origin xyz="3.124485 3.032197 0.25" rpy="0 0 0"/><geometry><box size="0.634945 0.1 0.5"/></geometry></collision>
    <visual name="wall_018"><origin xyz="3.816356 3.032197 0.25" rpy="0 0 0"/><geometry><box size="0.748798 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_018"><origin xyz="3.816356 3.032197 0.25" rpy="0 0 0"/><geometry><box size="0.748798 0.1 0.5"/></geometry></collision>
    <visual name="wall_019"><origin xyz="5.727674 3.032197 0.25" rpy="0 0 0"/><geometry><box size="1.673839 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_019"><origin xyz="5.727674 3.032197 0.25" rpy="0 0 0"/><geometry><box size="1.673839 0.1 0.5"/></geometry></collision>
    <visual name="wall_020"><origin xyz="6.716196 3.032197 0.25" rpy="0 0 0"/><geometry><box size="0.303204 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_020"><origin xyz="6.716196 3.032197 0.25" rpy="0 0 0"/><geometry><box size="0.303204 0.1 0.5"/></geometry></collision>
    <visual name="wall_021"><origin xyz="8.733899 3.032197 0.25" rpy="0 0 0"/><geometry><box size="2.332202 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_021"><origin xyz="8.733899 3.032197 0.25" rpy="0 0 0"/><geometry><box size="2.332202 0.1 0.5"/></geometry></collision>
    <visual name="wall_022"><origin xyz="0.994775 6.55825 0.25" rpy="0 0 0"/><geometry><box size="1.78955 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_022"><origin xyz="0.994775 6.55825 0.25" rpy="0 0 0"/><geometry><box size="1.78955 0.1 0.5"/></geometry></collision>
    <visual name="wall_023"><origin xyz="3.015754 6.55825 0.25" rpy="0 0 0"/><geometry><box size="0.852408 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_023"><origin xyz="3.015754 6.55825 0.25" rpy="0 0 0"/><geometry><box size="0.852408 0.1 0.5"/></geometry></collision>
    <visual name="wall_024"><origin xyz="4.058975 6.55825 0.25" rpy="0 0 0"/><geometry><box size="1.234035 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_024"><origin xyz="4.058975 6.55825 0.25" rpy="0 0 0"/><geometry><box size="1.234035 0.1 0.5"/></geometry></collision>
    <visual name="wall_025"><origin xyz="5.970293 6.55825 0.25" rpy="0 0 0"/><geometry><box size="1.188602 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_025"><origin xyz="5.970293 6.55825 0.25" rpy="0 0 0"/><geometry><box size="1.188602 0.1 0.5"/></geometry></collision>
    <visual name="wall_026"><origin xyz="7.674519 6.55825 0.25" rpy="0 0 0"/><geometry><box size="2.219851 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_026"><origin xyz="7.674519 6.55825 0.25" rpy="0 0 0"/><geometry><box size="2.219851 0.1 0.5"/></geometry></collision>
    <visual name="wall_027"><origin xyz="9.692222 6.55825 0.25" rpy="0 0 0"/><geometry><box size="0.415555 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_027"><origin xyz="9.692222 6.55825 0.25" rpy="0 0 0"/><geometry><box size="0.415555 0.1 0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="9.162025 1.212861 0.25" rpy="0 0 0"/><geometry><box size="0.456323 0.326523 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="9.162025 1.212861 0.25" rpy="0 0 0"/><geometry><box size="0.456323 0.326523 0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="8.393697 4.561458 0.25" rpy="0 0 0"/><geometry><box size="0.408975 0.329262 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="8.393697 4.561458 0.25" rpy="0 0 0"/><geometry><box size="0.408975 0.329262 0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="8.398536 8.687178 0.25" rpy="0 0 0"/><geometry><box size="0.726068 0.89277 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="8.398536 8.687178 0.25" rpy="0 0 0"/><geometry><box size="0.726068 0.89277 0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="5.213634 4.112962 0.25" rpy="0 0 0"/><geometry><box size="0.361296 0.418672 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="5.213634 4.112962 0.25" rpy="0 0 0"/><geometry><box size="0.361296 0.418672 0.5"/></geometry></collision>
  </link>
</robot>
