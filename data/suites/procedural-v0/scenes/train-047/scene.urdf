<?xml version="1.0"?>
<!-- scenebench scene train-047 (mixed-v0, seed 47, hash ad6b9ff53d144285) -->
<robot name="scene_train-047">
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
    <visual name="wall_004"><origin xyz="2.164204 5.745786 0.25" rpy="0 0 0"/><geometry><box size="4.128408 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="2.164204 5.745786 0.25" rpy="0 0 0"/><geometry><box size="4.128408 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="7.564204 5.745786 0.25" rpy="0 0 0"/><geometry><box size="4.671592 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="7.564204 5.745786 0.25" rpy="0 0 0"/><geometry><box size="4.671592 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="5.083411 7.806434 0.25" rpy="0 0 0"/><geometry><box size="0.836706 0.443664 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="5.083411 7.806434 0.25" rpy="0 0 0"/><geometry><box size="0.836706 0.443664 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="3.014518 3.096719 0.25" rpy="0 0 1.826678"/><geometry><box size="0.428839 0.387782 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="3.014518 3.096719 0.25" rpy="0 0 1.826678"/><geometry><box size="0.428839 0.387782 0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="7.417998 8.270443 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.277282" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="7.417998 8.270443 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.277282" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="3.51666 7.815173 0.25" rpy="0 0 0.78302"/><geometry><box size="0.955731 0.71153 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="3.51666 7.815173 0.25" rpy="0 0 0.78302"/><geometry><box size="0.955731 0.71153 0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="1.535585 7.464982 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.24336" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="1.535585 7.464982 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.24336" length="0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="4.367902 2.829476 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.252616" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="4.367902 2.829476 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.252616" length="0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="6.154322 6.668223 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.362163" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="6.154322 6.668223 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.362163" length="0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="4.304999 1.089058 0.25" rpy="0 0 0"/><geometry><box size="0.829248 0.861393 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="4.304999 1.089058 0.25" rpy="0 0 0"/><geometry><box size="0.829248 0.861393 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="5.073331 4.971262 0.25" rpy="0 0 0"/><geometry><box size="0.641826 0.387056 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="5.073331 4.971262 0.25" rpy="0 0 0"/><geometry><box size="0.641826 0.387056 0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="2.728225 4.44279 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.239719" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="2.728225 4.44279 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.239719" length="0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="7.32238 3.746522 0.25" rpy="0 0 0"/><geometry><box size="0.571227 0.714253 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="7.32238 3.746522 0.25" rpy="0 0 0"/><geometry><box size="0.571227 0.714253 0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="6.259815 8.819217 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.379048" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="6.259815 8.819217 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.379048" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="7.704468 6.458217 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044556" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="7.704468 6.458217 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044556" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="5.560425 4.025753 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035484" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="5.560425 4.025753 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035484" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="9.063767 0.79719 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066144" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="9.063767 0.79719 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066144" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="7.85385 4.842699 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040635" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="7.85385 4.842699 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040635" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="8.719158 8.975363 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031615" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="8.719158 8.975363 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031615" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="2.85939 2.066375 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07059" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="2.85939 2.066375 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07059" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="6.348507 7.831228 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06722" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="6.348507 7.831228 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06722" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="6.864184 4.919596 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026682" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="6.864184 4.919596 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026682" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="4.91702 4.089663 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041961" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="4.91702 4.089663 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041961" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="8.434626 7.909807 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062383" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="8.434626 7.909807 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062383" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="8.653793 3.15289 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051303" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="8.653793 3.15289 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051303" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="5.00564 8.64507 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053864" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="5.00564 8.64507 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053864" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="2.519557 0.792958 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037887" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="2.519557 0.792958 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037887" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="1.135441 9.214413 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041659" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="1.135441 9.214413 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041659" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="3.311738 0.884467 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029781" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="3.311738 0.884467 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029781" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="0.736903 2.939608 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047355" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="0.736903 2.939608 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047355" length="0.5"/></geometry></collision>
  </link>
</robot>
