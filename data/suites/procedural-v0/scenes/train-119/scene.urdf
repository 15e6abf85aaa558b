<?xml version="1.0"?>
<!-- scenebench scene train-119 (mixed-v0, seed 119, hash c4d65e22290014a2) -->
<robot name="scene_train-119">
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
    <visual name="wall_004"><origin xyz="3.544168 5.68241 0.25" rpy="0 0 0"/><geometry><box size="6.888337 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.544168 5.68241 0.25" rpy="0 0 0"/><geometry><box size="6.888337 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="8.944168 5.68241 0.25" rpy="0 0 0"/><geometry><box size="1.911663 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="8.944168 5.68241 0.25" rpy="0 0 0"/><geometry><box size="1.911663 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="4.726122 4.595371 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.231202" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="4.726122 4.595371 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.231202" length="0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="6.660928 6.961323 0.25" rpy="0 0 0"/><geometry><box size="0.335169 0.535395 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="6.660928 6.961323 0.25" rpy="0 0 0"/><geometry><box size="0.335169 0.535395 0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="1.879683 3.178734 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.393207" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="1.879683 3.178734 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.393207" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="2.66644 8.472784 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.389722" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="2.66644 8.472784 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.389722" length="0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="7.76309 3.122939 0.25" rpy="0 0 2.540589"/><geometry><box size="0.47036 0.908945 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="7.76309 3.122939 0.25" rpy="0 0 2.540589"/><geometry><box size="0.47036 0.908945 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="2.816333 4.316432 0.25" rpy="0 0 2.463474"/><geometry><box size="0.380404 0.462365 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="2.816333 4.316432 0.25" rpy="0 0 2.463474"/><geometry><box size="0.380404 0.462365 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="4.823394 8.766045 0.25" rpy="0 0 0"/><geometry><box size="0.961815 0.850853 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="4.823394 8.766045 0.25" rpy="0 0 0"/><geometry><box size="0.961815 0.850853 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="4.574012 6.936301 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.346922" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="4.574012 6.936301 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.346922" length="0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="7.083938 4.29558 0.25" rpy="0 0 0"/><geometry><box size="0.867212 0.370474 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="7.083938 4.29558 0.25" rpy="0 0 0"/><geometry><box size="0.867212 0.370474 0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="3.336445 1.621307 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.383719" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="3.336445 1.621307 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.383719" length="0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="8.06062 1.296987 0.25" rpy="0 0 0"/><geometry><box size="0.403926 0.48542 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="8.06062 1.296987 0.25" rpy="0 0 0"/><geometry><box size="0.403926 0.48542 0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="8.980083 1.322888 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.16762" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="8.980083 1.322888 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.16762" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="0.831357 2.26499 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036005" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="0.831357 2.26499 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036005" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="1.130705 6.725685 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063809" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="1.130705 6.725685 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063809" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="6.704495 2.398834 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051115" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="6.704495 2.398834 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051115" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="9.311817 2.432229 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07106" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="9.311817 2.432229 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07106" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="3.62257 3.419647 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048356" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="3.62257 3.419647 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048356" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="6.970224 0.776421 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073693" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="6.970224 0.776421 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073693" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="8.294335 2.113143 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054531" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="8.294335 2.113143 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054531" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="6.05318 8.001668 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07232" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="6.05318 8.001668 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07232" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="1.977545 6.759908 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04267" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="1.977545 6.759908 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04267" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="7.926018 6.609615 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069705" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="7.926018 6.609615 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069705" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="8.914495 6.780025 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034634" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="8.914495 6.780025 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034634" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="5.87921 8.927912 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046824" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="5.87921 8.927912 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046824" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="3.167337 3.008521 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055147" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="3.167337 3.008521 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055147" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="3.535341 6.927327 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036151" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="3.535341 6.927327 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036151" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="8.580067 8.213827 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038577" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="8.580067 8.213827 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038577" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="5.877681 3.899681 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067763" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="5.877681 3.899681 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067763" length="0.5"/></geometry></collision>
  </link>
</robot>
