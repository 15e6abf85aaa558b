<?xml version="1.0"?>
<!-- scenebench scene train-098 (small-obstacles-v0, seed 98, hash 5a385428be602119) -->
<robot name="scene_train-098">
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
    <visual name="box_004"><origin xyz="3.529085 2.840829 0.25" rpy="0 0 1.238288"/><geometry><box size="0.427487 0.574278 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="3.529085 2.840829 0.25" rpy="0 0 1.238288"/><geometry><box size="0.427487 0.574278 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="3.319995 0.928616 0.25" rpy="0 0 1.837605"/><geometry><box size="0.476069 0.972235 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="3.319995 0.928616 0.25" rpy="0 0 1.837605"/><geometry><box size="0.476069 0.972235 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="5.728395 4.106879 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070654" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="5.728395 4.106879 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070654" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="2.677934 5.635557 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028633" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="2.677934 5.635557 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028633" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="5.404174 7.017877 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028014" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="5.404174 7.017877 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028014" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="2.535696 9.242483 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066492" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="2.535696 9.242483 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066492" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="6.405268 3.863213 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04432" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="6.405268 3.863213 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04432" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="5.815522 7.904942 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040228" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="5.815522 7.904942 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040228" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="5.84455 3.339377 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061025" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="5.84455 3.339377 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061025" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="7.871789 4.963845 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025364" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="7.871789 4.963845 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025364" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="7.541855 2.027149 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066867" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="7.541855 2.027149 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066867" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="2.237883 7.394078 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030744" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="2.237883 7.394078 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030744" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="2.719202 3.702347 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069172" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="2.719202 3.702347 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069172" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="5.820859 4.93592 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055746" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="5.820859 4.93592 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055746" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="1.350863 7.886058 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062235" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="1.350863 7.886058 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062235" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="6.962596 6.670467 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050332" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="6.962596 6.670467 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050332" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="2.935138 4.73825 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041444" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="2.935138 4.73825 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041444" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="8.755344 6.481347 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026861" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="8.755344 6.481347 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026861" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="6.824401 2.708967 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033963" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="6.824401 2.708967 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033963" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="4.51212 4.148161 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027569" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="4.51212 4.148161 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027569" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="5.466104 1.001771 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033729" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="5.466104 1.001771 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033729" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="7.126027 4.964812 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073851" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="7.126027 4.964812 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073851" length="0.5"/></geometry></collision>
  </link>
</robot>
