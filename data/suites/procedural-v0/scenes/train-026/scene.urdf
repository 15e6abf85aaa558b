<?xml version="1.0"?>
<!-- scenebench scene train-026 (small-obstacles-v0, seed 26, hash 90eab834cb5bcbe1) -->
<robot name="scene_train-026">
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
    <visual name="box_004"><origin xyz="4.917669 2.397115 0.25" rpy="0 0 2.554477"/><geometry><box size="0.440565 0.827715 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="4.917669 2.397115 0.25" rpy="0 0 2.554477"/><geometry><box size="0.440565 0.827715 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="5.4737 6.316226 0.25" rpy="0 0 0.55233"/><geometry><box size="0.50152 0.732599 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="5.4737 6.316226 0.25" rpy="0 0 0.55233"/><geometry><box size="0.50152 0.732599 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="5.064371 3.451657 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073121" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="5.064371 3.451657 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073121" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="5.493864 8.41263 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041858" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="5.493864 8.41263 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041858" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="8.963215 2.455358 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070864" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="8.963215 2.455358 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070864" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="7.243917 9.23347 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072536" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="7.243917 9.23347 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072536" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="1.669077 6.980275 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036988" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="1.669077 6.980275 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036988" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="6.115568 2.603452 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04805" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="6.115568 2.603452 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04805" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="3.948879 0.735716 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056314" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="3.948879 0.735716 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056314" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="6.723982 8.717891 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06065" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="6.723982 8.717891 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06065" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="1.973439 6.178043 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048505" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="1.973439 6.178043 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048505" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="2.885116 1.152652 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028094" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="2.885116 1.152652 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028094" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="7.866012 3.116569 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038816" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="7.866012 3.116569 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038816" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="7.679376 6.959095 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036757" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="7.679376 6.959095 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036757" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="5.585304 9.185549 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05481" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="5.585304 9.185549 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05481" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="2.589422 5.130098 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066798" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="2.589422 5.130098 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066798" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="4.439342 8.583187 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042983" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="4.439342 8.583187 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042983" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="0.910468 2.434009 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049702" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="0.910468 2.434009 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049702" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="8.2542 2.084936 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041141" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="8.2542 2.084936 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041141" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="9.260326 6.737564 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056503" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="9.260326 6.737564 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056503" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="0.679495 4.572165 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037557" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="0.679495 4.572165 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037557" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="3.390571 7.707292 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044768" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="3.390571 7.707292 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044768" length="0.5"/></geometry></collision>
  </link>
</robot>
