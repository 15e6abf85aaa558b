<?xml version="1.0"?>
<!-- scenebench scene train-091 (rooms-v0, seed 91, hash c096e5fc091113bf) -->
<robot name="scene_train-091">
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
    <visual name="wall_004"><origin xyz="3.154088 1.23505 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.2701 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.154088 1.23505 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.2701 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="3.154088 3.374848 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.609495 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="3.154088 3.374848 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.609495 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="3.154088 4.52609 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.692989 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="3.154088 4.52609 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.692989 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="3.154088 6.251297 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.357424 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="3.154088 6.251297 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.357424 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="3.154088 6.866829 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.87364 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="3.154088 6.866829 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.87364 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.154088 8.951824 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.896351 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.154088 8.951824 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.896351 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="7.035379 1.307185 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.414371 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="7.035379 1.307185 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.414371 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="7.035379 3.446983 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.465224 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="7.035379 3.446983 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.465224 0.5"/></geometry></collision>
    <visual name="wall_012"><origin xyz="7.035379 4.108338 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.857485 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_012"><origin xyz="7.035379 4.108338 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.857485 0.5"/></geometry></collision>
    <visual name="wall_013"><origin xyz="7.035379 5.833545 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.192928 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_013"><origin xyz="7.035379 5.833545 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.192928 0.5"/></geometry></collision>
    <visual name="wall_014"><origin xyz="7.035379 7.209959 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.559901 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_014"><origin xyz="7.035379 7.209959 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.559901 0.5"/></geometry></collision>
    <visual name="wall_015"><origin xyz="7.035379 9.294955 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.21009 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_015"><origin xyz="7.035379 9.294955 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.21009 0.5"/></geometry></collision>
    <visual name="wall_016"><origin xyz="0.387102 3.679595 0.25" rpy="0 0 0"/><geometry><box size="0.574204 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_016"><origin xyz="0.387102 3.679595 0.25" rpy="0 0 0"/><geometry><box size="0.574204 0.1 0.5"/></geometry></collision>
    <visual name="wall_017"><origin xyz="2.264146 3.679595 0.25" rpy="0 0 0"/><geometry><box size="1.779884 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_017"><origin xyz="2.264146 3.679595 0.25" rpy="0 0 0"/><geometry><box size="1.779884 0.1 0.5"/></geometry></collision>
    <visual name="wall_018"><origin xyz="4.416932 3.679595 0.25" rpy="0 0 0"/><geometry><box size="2.525689 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_018"><origin xyz="4.416932 3.679595 0.25" rpy="0 0 0"/><geometry><box size="2.525689 0.1 0.5"/></geometry></collision>
    <visual name="wall_019"><origin xyz="6.707578 3.679595 0.25" rpy="0 0 0"/><geometry><box size="0.655603 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_019"><origin xyz="6.707578 3.679595 0.25" rpy="0 0 0"/><geometry><box size="0.655603 0.1 0.5"/></geometry></collision>
    <visual name="wall_020"><origin xyz="7.91643 3.679595 0.25" rpy="0 0 0"/><geometry><box size="1.762101 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_020"><origin xyz="7.91643 3.679595 0.25" rpy="0 0 0"/><geometry><box size="1.762101 0.1 0.5"/></geometry></collision>
    <visual name="wall_021"><origin xyz="9.69874 3.679595 0.25" rpy="0 0 0"/><geometry><box size="0.402519 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_021"><origin xyz="9.69874 3.679595 0.25" rpy="0 0 0"/><geometry><box size="0.402519 0.1 0.5"/></geometry></collision>
    <visual name="wall_022"><origin xyz="0.665748 6.430009 0.25" rpy="0 0 0"/><geometry><box size="1.131495 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_022"><origin xyz="0.665748 6.430009 0.25" rpy="0 0 0"/><geometry><box size="1.131495 0.1 0.5"/></geometry></collision>
    <visual name="wall_023"><origin xyz="2.542792 6.430009 0.25" rpy="0 0 0"/><geometry><box size="1.222593 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_023"><origin xyz="2.542792 6.430009 0.25" rpy="0 0 0"/><geometry><box size="1.222593 0.1 0.5"/></geometry></collision>
    <visual name="wall_024"><origin xyz="4.016638 6.430009 0.25" rpy="0 0 0"/><geometry><box size="1.725099 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_024"><origin xyz="4.016638 6.430009 0.25" rpy="0 0 0"/><geometry><box size="1.725099 0.1 0.5"/></geometry></collision>
    <visual name="wall_025"><origin xyz="6.307283 6.430009 0.25" rpy="0 0 0"/><geometry><box size="1.456192 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_025"><origin xyz="6.307283 6.430009 0.25" rpy="0 0 0"/><geometry><box size="1.456192 0.1 0.5"/></geometry></collision>
    <visual name="wall_026"><origin xyz="7.319664 6.430009 0.25" rpy="0 0 0"/><geometry><box size="0.56857 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_026"><origin xyz="7.319664 6.430009 0.25" rpy="0 0 0"/><geometry><box size="0.56857 0.1 0.5"/></geometry></collision>
    <visual name="wall_027"><origin xyz="9.101975 6.430009 0.25" rpy="0 0 0"/><geometry><box size="1.596051 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_027"><origin xyz="9.101975 6.430009 0.25" rpy="0 0 0"/><geometry><box size="1.596051 0.1 0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="1.004779 5.504124 0.25" rpy="0 0 0"/><geometry><box size="0.630831 0.547358 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="1.004779 5.504124 0.25" rpy="0 0 0"/><geometry><box size="0.630831 0.547358 0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="4.218814 8.000801 0.25" rpy="0 0 0"/><geometry><box size="0.617305 0.899997 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="4.218814 8.000801 0.25" rpy="0 0 0"/><geometry><box size="0.617305 0.899997 0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="6.030251 2.69266 0.25" rpy="0 0 0"/><geometry><box size="0.545812 0.583685 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="6.030251 2.69266 0.25" rpy="0 0 0"/><geometry><box size="0.545812 0.583685 0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="1.719172 1.711218 0.25" rpy="0 0 0"/><geometry><box size="0.822961 0.548751 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="1.719172 1.711218 0.25" rpy="0 0 0"/><geometry><box size="0.822961 0.548751 0.5"/></geometry></collision>
  </link>
</robot>
