<?xml version="1.0"?>
<!-- scenebench scene dev-047 (mixed-v0, seed 10047, hash 3f845453f41f1e8c) -->
<robot name="scene_dev-047">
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
    <visual name="wall_004"><origin xyz="1.243209 3.717491 0.25" rpy="0 0 0"/><geometry><box size="2.286418 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="1.243209 3.717491 0.25" rpy="0 0 0"/><geometry><box size="2.286418 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="6.643209 3.717491 0.25" rpy="0 0 0"/><geometry><box size="6.513582 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="6.643209 3.717491 0.25" rpy="0 0 0"/><geometry><box size="6.513582 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="7.842304 2.114102 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.284341" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="7.842304 2.114102 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.284341" length="0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="6.163347 1.496603 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.288501" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="6.163347 1.496603 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.288501" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="6.379585 5.914321 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.341821" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="6.379585 5.914321 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.341821" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="3.651738 7.571793 0.25" rpy="0 0 2.989718"/><geometry><box size="0.910505 0.523507 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="3.651738 7.571793 0.25" rpy="0 0 2.989718"/><geometry><box size="0.910505 0.523507 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="1.309511 8.218362 0.25" rpy="0 0 0"/><geometry><box size="0.391 0.335637 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="1.309511 8.218362 0.25" rpy="0 0 0"/><geometry><box size="0.391 0.335637 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="1.036095 6.475442 0.25" rpy="0 0 0"/><geometry><box size="0.716351 0.960514 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="1.036095 6.475442 0.25" rpy="0 0 0"/><geometry><box size="0.716351 0.960514 0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="3.979404 0.991728 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.334329" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="3.979404 0.991728 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.334329" length="0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="3.035046 2.232952 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.172312" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="3.035046 2.232952 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.172312" length="0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="5.854347 8.99381 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.173366" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="5.854347 8.99381 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.173366" length="0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="9.019219 8.675874 0.25" rpy="0 0 0"/><geometry><box size="0.444447 0.829733 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="9.019219 8.675874 0.25" rpy="0 0 0"/><geometry><box size="0.444447 0.829733 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="6.427894 4.753884 0.25" rpy="0 0 0"/><geometry><box size="0.75085 0.387811 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="6.427894 4.753884 0.25" rpy="0 0 0"/><geometry><box size="0.75085 0.387811 0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="4.021144 8.977184 0.25" rpy="0 0 0"/><geometry><box size="0.396126 0.654191 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="4.021144 8.977184 0.25" rpy="0 0 0"/><geometry><box size="0.396126 0.654191 0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="2.692498 4.411914 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057126" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="2.692498 4.411914 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057126" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="4.074198 4.740318 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073038" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="4.074198 4.740318 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073038" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="2.018373 4.475941 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058999" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="2.018373 4.475941 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058999" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="5.576573 8.113183 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031295" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="5.576573 8.113183 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031295" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="8.159455 4.914084 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035472" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="8.159455 4.914084 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035472" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="2.885717 1.212497 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060552" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="2.885717 1.212497 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060552" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="4.722723 4.818555 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050474" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="4.722723 4.818555 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050474" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="2.368453 5.201769 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05777" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="2.368453 5.201769 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05777" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="7.331843 1.342195 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029286" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="7.331843 1.342195 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029286" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="8.837603 1.562033 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04473" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="8.837603 1.562033 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04473" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="3.270852 8.466695 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060505" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="3.270852 8.466695 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060505" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="2.65709 3.002001 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053202" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="2.65709 3.002001 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053202" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="8.139285 8.18056 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028426" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="8.139285 8.18056 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028426" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="5.394444 6.185465 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03826" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="5.394444 6.185465 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03826" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="4.853942 7.635224 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033312" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="4.853942 7.635224 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033312" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="6.221828 7.920074 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064684" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="6.221828 7.920074 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064684" length="0.5"/></geometry></collision>
  </link>
</robot>
