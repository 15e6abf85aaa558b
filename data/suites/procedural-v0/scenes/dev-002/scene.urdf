<?xml version="1.0"?>
<!-- scenebench scene dev-002 (small-obstacles-v0, seed 10002, hash 2fd27d73e842a927) -->
<robot name="scene_dev-002">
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
    <visual name="box_004"><origin xyz="6.324822 2.550147 0.25" rpy="0 0 2.030641"/><geometry><box size="0.729652 0.404871 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="6.324822 2.550147 0.25" rpy="0 0 2.030641"/><geometry><box size="0.729652 0.404871 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="8.79301 3.401458 0.25" rpy="0 0 2.164638"/><geometry><box size="0.62542 0.871153 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="8.79301 3.401458 0.25" rpy="0 0 2.164638"/><geometry><box size="0.62542 0.871153 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="9.035528 6.319635 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073167" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="9.035528 6.319635 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073167" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="8.665764 5.189866 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038354" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="8.665764 5.189866 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038354" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="2.892315 2.521007 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056596" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="2.892315 2.521007 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056596" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="3.766375 3.256462 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074424" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="3.766375 3.256462 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074424" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="3.386156 5.013917 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049336" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="3.386156 5.013917 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049336" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="8.12682 8.689555 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039978" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="8.12682 8.689555 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039978" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="1.297086 3.437843 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056028" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="1.297086 3.437843 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056028" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="8.019079 1.610131 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070613" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="8.019079 1.610131 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070613" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="6.158834 4.20425 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033506" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="6.158834 4.20425 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033506" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="5.100687 8.42391 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066216" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="5.100687 8.42391 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066216" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="3.226629 5.869614 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058854" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="3.226629 5.869614 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058854" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="2.332884 7.133935 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061576" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="2.332884 7.133935 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061576" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="4.405801 9.1034 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036347" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="4.405801 9.1034 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036347" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="8.349661 4.205033 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027278" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="8.349661 4.205033 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027278" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="2.339238 4.938826 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037535" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="2.339238 4.938826 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037535" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="5.71658 1.993221 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059946" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="5.71658 1.993221 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059946" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="3.422545 8.973114 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06415" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="3.422545 8.973114 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06415" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="6.253242 9.095908 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037616" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="6.253242 9.095908 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037616" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="1.144147 0.853527 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031053" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="1.144147 0.853527 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031053" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="4.262429 7.712059 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047221" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="4.262429 7.712059 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047221" length="0.5"/></geometry></collision>
  </link>
</robot>
