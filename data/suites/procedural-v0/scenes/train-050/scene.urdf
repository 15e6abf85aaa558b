<?xml version="1.0"?>
<!-- scenebench scene train-050 (small-obstacles-v0, seed 50, hash 02ac3356a2638d23) -->
<robot name="scene_train-050">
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
    <visual name="box_004"><origin xyz="7.816742 8.269959 0.25" rpy="0 0 0.744035"/><geometry><box size="0.728743 0.984069 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="7.816742 8.269959 0.25" rpy="0 0 0.744035"/><geometry><box size="0.728743 0.984069 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="4.218194 3.762563 0.25" rpy="0 0 0.740818"/><geometry><box size="0.823905 0.436845 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="4.218194 3.762563 0.25" rpy="0 0 0.740818"/><geometry><box size="0.823905 0.436845 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="2.508472 4.496383 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041584" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="2.508472 4.496383 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041584" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="7.663112 4.736309 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064021" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="7.663112 4.736309 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064021" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="1.323657 5.772531 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060338" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="1.323657 5.772531 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060338" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="6.068651 2.738144 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047574" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="6.068651 2.738144 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047574" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="8.863942 8.552842 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025179" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="8.863942 8.552842 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025179" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="5.137643 9.208938 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042482" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="5.137643 9.208938 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042482" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="4.408057 8.965356 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034548" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="4.408057 8.965356 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034548" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="4.993348 2.595935 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067857" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="4.993348 2.595935 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067857" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="5.55327 3.776151 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068537" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="5.55327 3.776151 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068537" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="4.236988 5.040991 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049109" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="4.236988 5.040991 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049109" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="8.617269 4.390656 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054279" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="8.617269 4.390656 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054279" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="0.920951 7.526282 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028853" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="0.920951 7.526282 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028853" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="6.805134 3.429205 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067679" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="6.805134 3.429205 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067679" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="0.87763 1.928477 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048975" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="0.87763 1.928477 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048975" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="7.933727 0.722471 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074227" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="7.933727 0.722471 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074227" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="3.100531 0.680711 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03948" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="3.100531 0.680711 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03948" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="5.161815 1.731754 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07265" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="5.161815 1.731754 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07265" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="8.77097 3.270972 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071638" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="8.77097 3.270972 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071638" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="1.419836 3.352956 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066642" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="1.419836 3.352956 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066642" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="7.356126 0.865056 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033697" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="7.356126 0.865056 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033697" length="0.5"/></geometry></collision>
  </link>
</robot>
