<?xml version="1.0"?>
<!-- scenebench scene test-011 (rooms-v0, seed 20011, hash 4777906b8aff2542) -->
<robot name="scene_test-011">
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
    <visual name="wall_004"><origin xyz="4.395025 0.251841 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.303683 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.395025 0.251841 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.303683 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.395025 2.989635 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.371903 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.395025 2.989635 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.371903 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="4.395025 5.756283 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.161394 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="4.395025 5.756283 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.161394 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="4.395025 8.81849 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.16302 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="4.395025 8.81849 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.16302 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="0.684547 4.675586 0.25" rpy="0 0 0"/><geometry><box size="1.169093 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="0.684547 4.675586 0.25" rpy="0 0 0"/><geometry><box size="1.169093 0.1 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.282059 4.675586 0.25" rpy="0 0 0"/><geometry><box size="2.225932 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.282059 4.675586 0.25" rpy="0 0 0"/><geometry><box size="2.225932 0.1 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="5.843648 4.675586 0.25" rpy="0 0 0"/><geometry><box size="2.897246 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="5.843648 4.675586 0.25" rpy="0 0 0"/><geometry><box size="2.897246 0.1 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="9.046135 4.675586 0.25" rpy="0 0 0"/><geometry><box size="1.707729 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="9.046135 4.675586 0.25" rpy="0 0 0"/><geometry><box size="1.707729 0.1 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="1.041937 2.392485 0.25" rpy="0 0 0"/><geometry><box size="0.46601 0.826708 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="1.041937 2.392485 0.25" rpy="0 0 0"/><geometry><box size="0.46601 0.826708 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="7.070816 1.671309 0.25" rpy="0 0 0"/><geometry><box size="0.652782 0.552513 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="7.070816 1.671309 0.25" rpy="0 0 0"/><geometry><box size="0.652782 0.552513 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="1.499208 6.747105 0.25" rpy="0 0 0"/><geometry><box size="0.471335 0.44344 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="1.499208 6.747105 0.25" rpy="0 0 0"/><geometry><box size="0.471335 0.44344 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="7.76547 6.437051 0.25" rpy="0 0 0"/><geometry><box size="0.325517 0.814249 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="7.76547 6.437051 0.25" rpy="0 0 0"/><geometry><box size="0.325517 0.814249 0.5"/></geometry></collision>
  </link>
</robot>
