<?xml version="1.0"?>
<!-- scenebench scene train-071 (mixed-v0, seed 71, hash 420a226d998d3919) -->
<robot name="scene_train-071">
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
    <visual name="wall_004"><origin xyz="5.080964 3.317848 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.435695 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="5.080964 3.317848 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.435695 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="5.080964 8.717848 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.364305 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="5.080964 8.717848 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.364305 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.740326 5.014271 0.25" rpy="0 0 0"/><geometry><box size="0.360303 0.78657 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.740326 5.014271 0.25" rpy="0 0 0"/><geometry><box size="0.360303 0.78657 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="7.158554 7.041711 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.276727" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="7.158554 7.041711 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.276727" length="0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="6.680443 4.118904 0.25" rpy="0 0 0"/><geometry><box size="0.74083 0.998731 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="6.680443 4.118904 0.25" rpy="0 0 0"/><geometry><box size="0.74083 0.998731 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="5.973351 8.930357 0.25" rpy="0 0 0"/><geometry><box size="0.514992 0.377674 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="5.973351 8.930357 0.25" rpy="0 0 0"/><geometry><box size="0.514992 0.377674 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="8.671738 3.594414 0.25" rpy="0 0 0"/><geometry><box size="0.922446 0.768432 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="8.671738 3.594414 0.25" rpy="0 0 0"/><geometry><box size="0.922446 0.768432 0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="1.541619 3.864073 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.192626" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="1.541619 3.864073 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.192626" length="0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="4.085542 7.440669 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.289696" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="4.085542 7.440669 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.289696" length="0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="1.29715 7.244955 0.25" rpy="0 0 1.134671"/><geometry><box size="0.731994 0.836879 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="1.29715 7.244955 0.25" rpy="0 0 1.134671"/><geometry><box size="0.731994 0.836879 0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="3.882139 2.413584 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.285608" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="3.882139 2.413584 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.285608" length="0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="3.240809 4.470088 0.25" rpy="0 0 0.790831"/><geometry><box size="0.666333 0.851135 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="3.240809 4.470088 0.25" rpy="0 0 0.790831"/><geometry><box size="0.666333 0.851135 0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="8.803804 7.117383 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.328172" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="8.803804 7.117383 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.328172" length="0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="3.970255 0.971663 0.25" rpy="0 0 0"/><geometry><box size="0.46436 0.466392 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="3.970255 0.971663 0.25" rpy="0 0 0"/><geometry><box size="0.46436 0.466392 0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="7.274402 8.687467 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060483" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="7.274402 8.687467 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060483" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="6.906999 5.588357 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049688" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="6.906999 5.588357 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049688" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="2.022904 3.141327 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028651" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="2.022904 3.141327 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028651" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="2.868259 7.528305 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073744" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="2.868259 7.528305 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073744" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="5.895712 6.549753 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044897" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="5.895712 6.549753 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044897" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="8.824804 2.60988 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033536" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="8.824804 2.60988 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033536" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="2.934735 6.911567 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038423" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="2.934735 6.911567 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038423" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="0.87412 2.659149 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057986" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="0.87412 2.659149 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057986" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="7.345766 6.125568 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025873" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="7.345766 6.125568 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025873" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="2.655954 5.609849 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05333" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="2.655954 5.609849 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05333" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="1.889086 1.410954 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061798" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="1.889086 1.410954 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061798" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="5.768196 4.405356 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032821" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="5.768196 4.405356 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032821" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="7.901271 2.676 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055782" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="7.901271 2.676 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055782" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="2.656063 3.658961 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027546" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="2.656063 3.658961 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027546" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="1.446001 1.830487 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031343" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="1.446001 1.830487 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031343" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="5.904278 7.258788 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056445" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="5.904278 7.258788 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056445" length="0.5"/></geometry></collision>
  </link>
</robot>
