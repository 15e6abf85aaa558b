<?xml version="1.0"?>
<!-- scenebench scene train-130 (small-obstacles-v0, seed 130, hash 2b636f84bea25252) -->
<robot name="scene_train-130">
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
    <visual name="box_004"><origin xyz="4.178808 7.552947 0.25" rpy="0 0 3.005445"/><geometry><box size="0.818992 0.504654 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="4.178808 7.552947 0.25" rpy="0 0 3.005445"/><geometry><box size="0.818992 0.504654 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="4.801294 4.793911 0.25" rpy="0 0 2.509649"/><geometry><box size="0.604404 0.870421 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="4.801294 4.793911 0.25" rpy="0 0 2.509649"/><geometry><box size="0.604404 0.870421 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="8.29004 3.824344 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03337" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="8.29004 3.824344 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03337" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="3.458664 1.953668 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071386" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="3.458664 1.953668 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071386" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="2.506159 2.567804 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048201" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="2.506159 2.567804 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048201" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="6.775408 8.432529 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052534" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="6.775408 8.432529 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052534" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="4.763504 1.348546 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071105" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="4.763504 1.348546 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071105" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="7.563921 0.78928 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040347" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="7.563921 0.78928 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040347" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="8.147736 1.991641 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039976" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="8.147736 1.991641 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039976" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="5.938353 2.054609 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033011" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="5.938353 2.054609 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033011" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="4.109515 2.15616 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029318" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="4.109515 2.15616 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029318" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="3.528104 5.795139 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031274" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="3.528104 5.795139 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031274" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="6.330293 6.581373 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036778" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="6.330293 6.581373 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036778" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="6.607324 7.823375 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045595" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="6.607324 7.823375 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045595" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="2.427641 1.997195 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047546" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="2.427641 1.997195 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047546" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="4.799213 8.762699 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025149" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="4.799213 8.762699 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025149" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="2.776191 7.878843 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048658" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="2.776191 7.878843 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048658" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="8.912382 1.347583 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033581" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="8.912382 1.347583 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033581" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="4.177066 0.658196 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064382" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="4.177066 0.658196 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064382" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="6.736515 2.489764 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049039" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="6.736515 2.489764 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049039" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="1.115412 3.304976 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040965" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="1.115412 3.304976 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040965" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="6.409314 1.062785 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049648" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="6.409314 1.062785 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049648" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="9.376091 3.526463 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030912" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="9.376091 3.526463 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030912" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="3.922832 4.066762 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058143" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="3.922832 4.066762 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058143" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="7.500962 8.312826 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030365" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="7.500962 8.312826 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030365" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="3.231023 7.007062 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074792" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="3.231023 7.007062 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074792" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="7.172606 2.948449 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046493" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="7.172606 2.948449 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046493" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="5.580007 8.936468 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063353" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="5.580007 8.936468 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063353" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="2.272908 3.097161 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033607" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="2.272908 3.097161 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033607" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="8.029252 2.917082 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045115" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="8.029252 2.917082 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045115" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="5.494468 5.575729 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050522" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="5.494468 5.575729 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050522" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="9.231038 6.308599 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029877" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="9.231038 6.308599 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029877" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="5.486096 3.762701 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028154" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="5.486096 3.762701 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028154" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="8.364597 7.598851 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031546" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="8.364597 7.598851 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031546" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="4.07263 3.195954 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067993" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="4.07263 3.195954 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067993" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="0.955879 5.193233 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035981" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="0.955879 5.193233 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035981" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="2.506305 5.71073 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060822" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="2.506305 5.71073 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060822" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="4.721919 5.973334 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049436" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="4.721919 5.973334 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049436" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="2.672235 8.469234 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044899" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="2.672235 8.469234 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044899" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="7.79857 9.11709 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051175" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="7.79857 9.11709 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051175" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="2.046615 1.284021 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067267" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="2.046615 1.284021 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067267" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="5.851546 2.695471 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036212" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="5.851546 2.695471 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036212" length="0.5"/></geometry></collision>
  </link>
</robot>
