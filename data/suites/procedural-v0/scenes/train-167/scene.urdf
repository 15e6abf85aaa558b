<?xml version="1.0"?>
<!-- scenebench scene train-167 (mixed-v0, seed 167, hash a812ff3076c50672) -->
<robot name="scene_train-167">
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
    <visual name="wall_004"><origin xyz="5.439535 2.588949 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.977897 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="5.439535 2.588949 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.977897 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="5.439535 7.988949 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.822103 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="5.439535 7.988949 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.822103 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="7.43065 3.926604 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.3569" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="7.43065 3.926604 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.3569" length="0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="4.263334 1.018213 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.316659" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="4.263334 1.018213 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.316659" length="0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="2.922379 1.722844 0.25" rpy="0 0 0"/><geometry><box size="0.803474 0.778092 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="2.922379 1.722844 0.25" rpy="0 0 0"/><geometry><box size="0.803474 0.778092 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="7.484798 8.625873 0.25" rpy="0 0 0"/><geometry><box size="0.78595 0.728707 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="7.484798 8.625873 0.25" rpy="0 0 0"/><geometry><box size="0.78595 0.728707 0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="1.871607 6.422414 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.346547" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="1.871607 6.422414 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.346547" length="0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="6.518938 1.427851 0.25" rpy="0 0 0"/><geometry><box size="0.344969 0.801393 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="6.518938 1.427851 0.25" rpy="0 0 0"/><geometry><box size="0.344969 0.801393 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="6.550476 7.276671 0.25" rpy="0 0 0.853152"/><geometry><box size="0.513881 0.681491 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="6.550476 7.276671 0.25" rpy="0 0 0.853152"/><geometry><box size="0.513881 0.681491 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="6.390851 5.267554 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.298891" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="6.390851 5.267554 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.298891" length="0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="8.927312 7.634171 0.25" rpy="0 0 0"/><geometry><box size="0.615499 0.512388 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="8.927312 7.634171 0.25" rpy="0 0 0"/><geometry><box size="0.615499 0.512388 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="4.264615 5.368306 0.25" rpy="0 0 2.440066"/><geometry><box size="0.698515 0.540806 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="4.264615 5.368306 0.25" rpy="0 0 2.440066"/><geometry><box size="0.698515 0.540806 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="2.943802 8.233002 0.25" rpy="0 0 0.959953"/><geometry><box size="0.731726 0.819689 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="2.943802 8.233002 0.25" rpy="0 0 0.959953"/><geometry><box size="0.731726 0.819689 0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="9.017185 5.000551 0.25" rpy="0 0 0"/><geometry><box size="0.411197 0.47645 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="9.017185 5.000551 0.25" rpy="0 0 0"/><geometry><box size="0.411197 0.47645 0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="3.416965 6.059389 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073693" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="3.416965 6.059389 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073693" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="2.289748 7.290492 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037236" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="2.289748 7.290492 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037236" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="1.36451 3.459788 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056362" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="1.36451 3.459788 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056362" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="0.760873 8.945901 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071147" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="0.760873 8.945901 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071147" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="0.905453 6.104295 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058952" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="0.905453 6.104295 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058952" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="8.577177 1.347197 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062907" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="8.577177 1.347197 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062907" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="0.854148 4.626801 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065333" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="0.854148 4.626801 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065333" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="1.500685 1.432913 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073729" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="1.500685 1.432913 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073729" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="1.715833 9.2595 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065957" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="1.715833 9.2595 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065957" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="3.877704 9.33923 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03227" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="3.877704 9.33923 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03227" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="2.472251 4.29579 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066944" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="2.472251 4.29579 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066944" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="8.783831 6.083776 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040814" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="8.783831 6.083776 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040814" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="6.917969 2.510247 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038167" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="6.917969 2.510247 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038167" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="7.701963 5.40907 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045297" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="7.701963 5.40907 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045297" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="8.418266 2.66882 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026508" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="8.418266 2.66882 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026508" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="2.768527 5.199616 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043714" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="2.768527 5.199616 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043714" length="0.5"/></geometry></collision>
  </link>
</robot>
