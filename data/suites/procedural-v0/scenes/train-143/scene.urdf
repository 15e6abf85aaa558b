<?xml version="1.0"?>
<!-- scenebench scene train-143 (mixed-v0, seed 143, hash 998599c4b719e420) -->
<robot name="scene_train-143">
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
    <visual name="wall_004"><origin xyz="6.401769 2.32205 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.4441 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="6.401769 2.32205 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.4441 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="6.401769 7.72205 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.3559 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="6.401769 7.72205 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.3559 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="4.811221 6.773679 0.25" rpy="0 0 1.786086"/><geometry><box size="0.555759 0.371285 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="4.811221 6.773679 0.25" rpy="0 0 1.786086"/><geometry><box size="0.555759 0.371285 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="2.503564 6.879369 0.25" rpy="0 0 0"/><geometry><box size="0.37691 0.78252 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="2.503564 6.879369 0.25" rpy="0 0 0"/><geometry><box size="0.37691 0.78252 0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="4.148305 4.950187 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.210442" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="4.148305 4.950187 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.210442" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="5.086571 1.39928 0.25" rpy="0 0 0"/><geometry><box size="0.34191 0.803972 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="5.086571 1.39928 0.25" rpy="0 0 0"/><geometry><box size="0.34191 0.803972 0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="1.044608 4.471194 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.150677" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="1.044608 4.471194 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.150677" length="0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="4.88605 4.30061 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.194183" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="4.88605 4.30061 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.194183" length="0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="9.035267 2.78697 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.321696" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="9.035267 2.78697 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.321696" length="0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="7.889336 2.207877 0.25" rpy="0 0 0"/><geometry><box size="0.618681 0.978509 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="7.889336 2.207877 0.25" rpy="0 0 0"/><geometry><box size="0.618681 0.978509 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="2.29344 2.485312 0.25" rpy="0 0 0"/><geometry><box size="0.395534 0.384767 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="2.29344 2.485312 0.25" rpy="0 0 0"/><geometry><box size="0.395534 0.384767 0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="2.614555 8.004414 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18946" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="2.614555 8.004414 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18946" length="0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="1.336245 2.687132 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.196728" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="1.336245 2.687132 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.196728" length="0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="8.837586 6.153213 0.25" rpy="0 0 0"/><geometry><box size="0.451565 0.576445 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="8.837586 6.153213 0.25" rpy="0 0 0"/><geometry><box size="0.451565 0.576445 0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="0.806681 7.068037 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068339" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="0.806681 7.068037 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068339" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="3.825576 3.971811 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027819" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="3.825576 3.971811 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027819" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="1.341952 8.398944 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030391" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="1.341952 8.398944 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030391" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="2.846311 4.524851 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032172" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="2.846311 4.524851 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032172" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="1.629449 6.262128 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036784" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="1.629449 6.262128 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036784" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="5.130134 7.745688 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048396" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="5.130134 7.745688 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048396" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="1.706927 3.770694 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03716" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="1.706927 3.770694 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03716" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="1.544205 6.834311 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035948" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="1.544205 6.834311 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035948" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="8.682717 9.226843 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070942" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="8.682717 9.226843 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070942" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="3.524658 1.153256 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028804" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="3.524658 1.153256 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028804" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="3.710483 7.329474 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07056" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="3.710483 7.329474 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07056" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="4.731706 8.214505 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044467" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="4.731706 8.214505 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044467" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="2.948879 0.845395 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063582" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="2.948879 0.845395 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063582" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="7.277302 5.269082 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05932" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="7.277302 5.269082 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05932" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="8.899103 1.37739 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068259" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="8.899103 1.37739 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068259" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="7.296962 8.266659 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056326" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="7.296962 8.266659 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056326" length="0.5"/></geometry></collision>
  </link>
</robot>
