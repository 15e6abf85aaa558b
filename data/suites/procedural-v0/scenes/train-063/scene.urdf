<?xml version="1.0"?>
<!-- scenebench scene train-063 (mixed-v0, seed 63, hash b95505eef95a2b15) -->
<robot name="scene_train-063">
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
    <visual name="wall_004"><origin xyz="1.117081 6.447241 0.25" rpy="0 0 0"/><geometry><box size="2.034162 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="1.117081 6.447241 0.25" rpy="0 0 0"/><geometry><box size="2.034162 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="6.517081 6.447241 0.25" rpy="0 0 0"/><geometry><box size="6.765838 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="6.517081 6.447241 0.25" rpy="0 0 0"/><geometry><box size="6.765838 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="2.673781 8.667051 0.25" rpy="0 0 0"/><geometry><box size="0.915429 0.923367 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="2.673781 8.667051 0.25" rpy="0 0 0"/><geometry><box size="0.915429 0.923367 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="8.620463 1.902725 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.399545" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="8.620463 1.902725 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.399545" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="4.308685 7.882365 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.358938" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="4.308685 7.882365 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.358938" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="3.006596 3.633855 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.230703" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="3.006596 3.633855 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.230703" length="0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="4.746551 3.202752 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.155511" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="4.746551 3.202752 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.155511" length="0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="2.545148 1.750296 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.223605" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="2.545148 1.750296 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.223605" length="0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="7.250812 1.778731 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.359576" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="7.250812 1.778731 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.359576" length="0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="7.136333 5.556744 0.25" rpy="0 0 1.102359"/><geometry><box size="0.390677 0.680979 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="7.136333 5.556744 0.25" rpy="0 0 1.102359"/><geometry><box size="0.390677 0.680979 0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="7.099733 8.91254 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051971" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="7.099733 8.91254 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051971" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="3.34526 7.071651 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045093" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="3.34526 7.071651 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045093" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="2.047174 0.905292 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072114" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="2.047174 0.905292 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072114" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="1.661904 7.743034 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070564" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="1.661904 7.743034 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070564" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="5.363559 7.50514 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063431" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="5.363559 7.50514 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063431" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="4.007042 5.702133 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047727" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="4.007042 5.702133 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047727" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="0.745042 4.992886 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06203" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="0.745042 4.992886 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06203" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="4.613426 1.112264 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037428" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="4.613426 1.112264 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037428" length="0.5"/></geometry></collision>
  </link>
</robot>
