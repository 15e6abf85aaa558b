<?xml version="1.0"?>
<!-- scenebench scene test-047 (mixed-v0, seed 20047, hash c0f38b40dd6e0536) -->
<robot name="scene_test-047">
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
    <visual name="wall_004"><origin xyz="3.833829 1.368826 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.537652 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.833829 1.368826 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.537652 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="3.833829 6.768826 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.262348 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="3.833829 6.768826 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.262348 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="5.340884 3.027454 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.160044" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="5.340884 3.027454 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.160044" length="0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.037048 3.25198 0.25" rpy="0 0 0.423649"/><geometry><box size="0.996518 0.398567 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.037048 3.25198 0.25" rpy="0 0 0.423649"/><geometry><box size="0.996518 0.398567 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="8.542407 5.101337 0.25" rpy="0 0 0"/><geometry><box size="0.716127 0.699988 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="8.542407 5.101337 0.25" rpy="0 0 0"/><geometry><box size="0.716127 0.699988 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="0.869129 3.862483 0.25" rpy="0 0 0"/><geometry><box size="0.330104 0.603418 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="0.869129 3.862483 0.25" rpy="0 0 0"/><geometry><box size="0.330104 0.603418 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="2.684662 4.284161 0.25" rpy="0 0 2.230967"/><geometry><box size="0.842158 0.30838 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="2.684662 4.284161 0.25" rpy="0 0 2.230967"/><geometry><box size="0.842158 0.30838 0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="7.120102 7.561512 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.330447" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="7.120102 7.561512 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.330447" length="0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="6.218482 2.312602 0.25" rpy="0 0 0.179873"/><geometry><box size="0.658628 0.645824 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="6.218482 2.312602 0.25" rpy="0 0 0.179873"/><geometry><box size="0.658628 0.645824 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="1.846738 7.986953 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.288617" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="1.846738 7.986953 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.288617" length="0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="1.677858 5.068329 0.25" rpy="0 0 0"/><geometry><box size="0.352107 0.443654 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="1.677858 5.068329 0.25" rpy="0 0 0"/><geometry><box size="0.352107 0.443654 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="7.050693 4.885461 0.25" rpy="0 0 0"/><geometry><box size="0.527957 0.575324 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="7.050693 4.885461 0.25" rpy="0 0 0"/><geometry><box size="0.527957 0.575324 0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="2.790839 7.499899 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.22753" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="2.790839 7.499899 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.22753" length="0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="6.304649 6.380347 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.1592" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="6.304649 6.380347 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.1592" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="1.355383 0.943572 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051682" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="1.355383 0.943572 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051682" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="2.261093 9.051415 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053717" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="2.261093 9.051415 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053717" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="9.188514 3.303736 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025573" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="9.188514 3.303736 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025573" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="1.872696 6.862275 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063105" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="1.872696 6.862275 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063105" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="3.167966 4.827239 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033853" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="3.167966 4.827239 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033853" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="6.371055 3.461028 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025658" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="6.371055 3.461028 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025658" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="2.023733 1.318304 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04908" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="2.023733 1.318304 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04908" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="6.167035 7.429282 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046978" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="6.167035 7.429282 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046978" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="8.349955 8.506541 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039508" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="8.349955 8.506541 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039508" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="2.069107 2.015071 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061071" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="2.069107 2.015071 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061071" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="7.010504 1.652721 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033633" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="7.010504 1.652721 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033633" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="5.192158 6.559205 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054756" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="5.192158 6.559205 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054756" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="6.088652 4.623263 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062859" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="6.088652 4.623263 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062859" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="8.413519 6.680824 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061032" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="8.413519 6.680824 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061032" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="8.886826 3.88102 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030542" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="8.886826 3.88102 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030542" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="8.108718 7.769047 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051699" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="8.108718 7.769047 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051699" length="0.5"/></geometry></collision>
  </link>
</robot>
