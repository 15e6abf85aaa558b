<?xml version="1.0"?>
<!-- scenebench scene dev-026 (small-obstacles-v0, seed 10026, hash 8eff75e5d575228d) -->
<robot name="scene_dev-026">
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
    <visual name="box_004"><origin xyz="3.796005 1.395679 0.25" rpy="0 0 2.899183"/><geometry><box size="0.743264 0.706104 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="3.796005 1.395679 0.25" rpy="0 0 2.899183"/><geometry><box size="0.743264 0.706104 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.687349 8.119127 0.25" rpy="0 0 1.522226"/><geometry><box size="0.440274 0.592959 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.687349 8.119127 0.25" rpy="0 0 1.522226"/><geometry><box size="0.440274 0.592959 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="2.272825 4.9583 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0259" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="2.272825 4.9583 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0259" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="9.15193 8.733985 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048861" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="9.15193 8.733985 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048861" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="6.332368 5.989312 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032208" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="6.332368 5.989312 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032208" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="8.706593 6.927215 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034217" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="8.706593 6.927215 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034217" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="3.015248 5.914439 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049034" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="3.015248 5.914439 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049034" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="3.370129 7.161291 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067618" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="3.370129 7.161291 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067618" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="4.001065 8.46857 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06701" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="4.001065 8.46857 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06701" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="0.918734 0.94388 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027719" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="0.918734 0.94388 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027719" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="7.254954 5.704109 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049595" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="7.254954 5.704109 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049595" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="5.222879 9.326431 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057558" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="5.222879 9.326431 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057558" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="5.689879 5.389382 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036377" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="5.689879 5.389382 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036377" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="6.867944 4.101528 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043532" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="6.867944 4.101528 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043532" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="8.52933 7.632212 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027145" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="8.52933 7.632212 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027145" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="7.890722 5.918288 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06861" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="7.890722 5.918288 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06861" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="5.639215 2.018794 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031223" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="5.639215 2.018794 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031223" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="4.901287 2.69042 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033232" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="4.901287 2.69042 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033232" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="1.812346 1.642148 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054865" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="1.812346 1.642148 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054865" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="6.686268 8.648349 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074121" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="6.686268 8.648349 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074121" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="2.513881 1.912748 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039442" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="2.513881 1.912748 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039442" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="7.195335 8.096253 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047924" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="7.195335 8.096253 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047924" length="0.5"/></geometry></collision>
  </link>
</robot>
