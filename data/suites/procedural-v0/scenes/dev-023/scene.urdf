<?xml version="1.0"?>
<!-- scenebench scene dev-023 (mixed-v0, seed 10023, hash 2eb2b6be5389d699) -->
<robot name="scene_dev-023">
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
    <visual name="wall_004"><origin xyz="3.286314 5.691133 0.25" rpy="0 0 0"/><geometry><box size="6.372629 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.286314 5.691133 0.25" rpy="0 0 0"/><geometry><box size="6.372629 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="8.686314 5.691133 0.25" rpy="0 0 0"/><geometry><box size="2.427371 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="8.686314 5.691133 0.25" rpy="0 0 0"/><geometry><box size="2.427371 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="3.706718 8.217275 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.222817" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="3.706718 8.217275 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.222817" length="0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.744217 8.714549 0.25" rpy="0 0 0"/><geometry><box size="0.369931 0.88792 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.744217 8.714549 0.25" rpy="0 0 0"/><geometry><box size="0.369931 0.88792 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="6.995828 3.826276 0.25" rpy="0 0 0"/><geometry><box size="0.422378 0.350808 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="6.995828 3.826276 0.25" rpy="0 0 0"/><geometry><box size="0.422378 0.350808 0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="6.484119 2.079739 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.355138" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="6.484119 2.079739 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.355138" length="0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="5.445427 7.938216 0.25" rpy="0 0 0"/><geometry><box size="0.964881 0.961884 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="5.445427 7.938216 0.25" rpy="0 0 0"/><geometry><box size="0.964881 0.961884 0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="1.091471 6.945728 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.27483" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="1.091471 6.945728 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.27483" length="0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="1.869658 8.344477 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.338808" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="1.869658 8.344477 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.338808" length="0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="5.754233 6.605331 0.25" rpy="0 0 0"/><geometry><box size="0.954041 0.319227 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="5.754233 6.605331 0.25" rpy="0 0 0"/><geometry><box size="0.954041 0.319227 0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="7.557435 9.014872 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.290442" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="7.557435 9.014872 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.290442" length="0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="8.114847 4.332139 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.384559" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="8.114847 4.332139 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.384559" length="0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="3.254329 1.541896 0.25" rpy="0 0 0"/><geometry><box size="0.44064 0.756682 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="3.254329 1.541896 0.25" rpy="0 0 0"/><geometry><box size="0.44064 0.756682 0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="4.95126 0.942384 0.25" rpy="0 0 0"/><geometry><box size="0.952633 0.461071 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="4.95126 0.942384 0.25" rpy="0 0 0"/><geometry><box size="0.952633 0.461071 0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="9.350378 2.685588 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045977" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="9.350378 2.685588 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045977" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="2.449574 9.086753 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045134" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="2.449574 9.086753 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045134" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="7.12316 7.799349 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073581" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="7.12316 7.799349 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073581" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="6.058801 0.933939 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054978" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="6.058801 0.933939 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054978" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="5.055329 2.53978 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067341" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="5.055329 2.53978 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067341" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="1.137715 2.281607 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063305" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="1.137715 2.281607 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063305" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="0.772729 3.188127 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046541" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="0.772729 3.188127 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046541" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="5.441664 3.250591 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058229" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="5.441664 3.250591 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058229" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="1.33777 1.662279 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073281" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="1.33777 1.662279 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073281" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="6.027014 3.041505 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031985" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="6.027014 3.041505 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031985" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="9.155821 6.75355 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047689" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="9.155821 6.75355 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047689" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="1.016159 0.979167 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0688" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="1.016159 0.979167 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0688" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="3.355918 9.274671 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063854" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="3.355918 9.274671 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063854" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="8.356911 2.39551 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059212" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="8.356911 2.39551 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059212" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="3.021514 4.15945 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062936" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="3.021514 4.15945 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062936" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="9.286488 7.628026 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060813" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="9.286488 7.628026 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060813" length="0.5"/></geometry></collision>
  </link>
</robot>
