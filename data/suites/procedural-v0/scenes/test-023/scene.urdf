<?xml version="1.0"?>
<!-- scenebench scene test-023 (mixed-v0, seed 20023, hash e3f902d2dc4a2c5e) -->
<robot name="scene_test-023">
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
    <visual name="wall_004"><origin xyz="2.525944 5.885599 0.25" rpy="0 0 0"/><geometry><box size="4.851888 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="2.525944 5.885599 0.25" rpy="0 0 0"/><geometry><box size="4.851888 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="7.925944 5.885599 0.25" rpy="0 0 0"/><geometry><box size="3.948112 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="7.925944 5.885599 0.25" rpy="0 0 0"/><geometry><box size="3.948112 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="7.706116 0.903649 0.25" rpy="0 0 0"/><geometry><box size="0.424025 0.522279 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="7.706116 0.903649 0.25" rpy="0 0 0"/><geometry><box size="0.424025 0.522279 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="1.77602 8.522016 0.25" rpy="0 0 0"/><geometry><box size="0.37772 0.404231 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="1.77602 8.522016 0.25" rpy="0 0 0"/><geometry><box size="0.37772 0.404231 0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="8.276523 3.026653 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.324367" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="8.276523 3.026653 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.324367" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="6.388458 4.471206 0.25" rpy="0 0 0"/><geometry><box size="0.773806 0.463732 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="6.388458 4.471206 0.25" rpy="0 0 0"/><geometry><box size="0.773806 0.463732 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="7.01523 2.176986 0.25" rpy="0 0 0"/><geometry><box size="0.761691 0.809643 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="7.01523 2.176986 0.25" rpy="0 0 0"/><geometry><box size="0.761691 0.809643 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="2.631972 1.534223 0.25" rpy="0 0 0"/><geometry><box size="0.64483 0.623788 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="2.631972 1.534223 0.25" rpy="0 0 0"/><geometry><box size="0.64483 0.623788 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="5.479376 2.887488 0.25" rpy="0 0 0"/><geometry><box size="0.645942 0.879998 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="5.479376 2.887488 0.25" rpy="0 0 0"/><geometry><box size="0.645942 0.879998 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="8.290529 4.848307 0.25" rpy="0 0 0"/><geometry><box size="0.82333 0.318083 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="8.290529 4.848307 0.25" rpy="0 0 0"/><geometry><box size="0.82333 0.318083 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="7.685325 8.302452 0.25" rpy="0 0 2.504869"/><geometry><box size="0.328128 0.866141 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="7.685325 8.302452 0.25" rpy="0 0 2.504869"/><geometry><box size="0.328128 0.866141 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="3.561375 4.450651 0.25" rpy="0 0 0"/><geometry><box size="0.483129 0.976031 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="3.561375 4.450651 0.25" rpy="0 0 0"/><geometry><box size="0.483129 0.976031 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="5.668532 8.093493 0.25" rpy="0 0 0"/><geometry><box size="0.342873 0.446316 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="5.668532 8.093493 0.25" rpy="0 0 0"/><geometry><box size="0.342873 0.446316 0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="4.764377 4.955786 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.282161" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="4.764377 4.955786 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.282161" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="3.799211 2.69111 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027914" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="3.799211 2.69111 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027914" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="9.352561 2.900085 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032546" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="9.352561 2.900085 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032546" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="5.168519 1.445941 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039364" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="5.168519 1.445941 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039364" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="0.699366 6.829414 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063303" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="0.699366 6.829414 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063303" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="8.464852 1.201804 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040131" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="8.464852 1.201804 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040131" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="1.305666 7.417232 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063249" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="1.305666 7.417232 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063249" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="4.563715 8.896014 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032739" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="4.563715 8.896014 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032739" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="3.905815 9.092802 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039277" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="3.905815 9.092802 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039277" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="2.673525 7.313487 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044472" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="2.673525 7.313487 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044472" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="3.335781 7.990439 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04574" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="3.335781 7.990439 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04574" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="5.576839 0.894089 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056508" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="5.576839 0.894089 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056508" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="8.292918 6.799741 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069312" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="8.292918 6.799741 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069312" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="2.081268 4.905527 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040647" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="2.081268 4.905527 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040647" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="6.996425 3.655846 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029373" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="6.996425 3.655846 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029373" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="4.845819 6.920155 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043425" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="4.845819 6.920155 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043425" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="3.976746 8.171956 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027565" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="3.976746 8.171956 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027565" length="0.5"/></geometry></collision>
  </link>
</robot>
