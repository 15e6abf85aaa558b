<?xml version="1.0"?>
<!-- scenebench scene train-074 (small-obstacles-v0, seed 74, hash 05c4d586148be414) -->
<robot name="scene_train-074">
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
    <visual name="box_004"><origin xyz="8.864907 5.203065 0.25" rpy="0 0 1.774491"/><geometry><box size="0.805842 0.801519 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="8.864907 5.203065 0.25" rpy="0 0 1.774491"/><geometry><box size="0.805842 0.801519 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.621249 3.586352 0.25" rpy="0 0 1.685301"/><geometry><box size="0.634716 0.667167 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.621249 3.586352 0.25" rpy="0 0 1.685301"/><geometry><box size="0.634716 0.667167 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="5.109355 2.287019 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06643" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="5.109355 2.287019 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06643" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="6.154944 3.163239 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031635" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="6.154944 3.163239 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031635" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="9.222286 6.342008 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068569" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="9.222286 6.342008 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068569" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="6.302312 8.425986 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037437" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="6.302312 8.425986 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037437" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="2.831324 8.165201 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036748" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="2.831324 8.165201 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036748" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="4.850914 3.680391 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051316" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="4.850914 3.680391 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051316" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="8.054331 7.268852 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049822" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="8.054331 7.268852 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049822" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="1.072112 5.074853 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072718" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="1.072112 5.074853 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072718" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="1.547101 4.622495 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056733" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="1.547101 4.622495 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056733" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="3.496655 4.299464 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05485" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="3.496655 4.299464 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05485" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="8.333899 8.323279 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062306" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="8.333899 8.323279 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062306" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="3.735112 6.323336 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043035" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="3.735112 6.323336 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043035" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="6.909052 1.095916 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06294" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="6.909052 1.095916 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06294" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="0.664572 7.411135 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039601" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="0.664572 7.411135 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039601" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="6.499387 4.841849 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029818" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="6.499387 4.841849 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029818" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="0.848265 5.767148 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02848" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="0.848265 5.767148 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02848" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="6.071045 9.105161 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048388" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="6.071045 9.105161 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048388" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="1.421887 0.979496 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039888" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="1.421887 0.979496 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039888" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="1.568029 5.444338 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026771" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="1.568029 5.444338 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026771" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="8.117921 9.358921 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036816" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="8.117921 9.358921 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036816" length="0.5"/></geometry></collision>
  </link>
</robot>
