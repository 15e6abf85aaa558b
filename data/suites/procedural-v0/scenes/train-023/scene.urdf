<?xml version="1.0"?>
<!-- scenebench scene train-023 (mixed-v0, seed 23, hash 50b8e1be848d9524) -->
<robot name="scene_train-023">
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
    <visual name="wall_004"><origin xyz="0.851712 5.415887 0.25" rpy="0 0 0"/><geometry><box size="1.503425 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="0.851712 5.415887 0.25" rpy="0 0 0"/><geometry><box size="1.503425 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="6.251712 5.415887 0.25" rpy="0 0 0"/><geometry><box size="7.296575 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="6.251712 5.415887 0.25" rpy="0 0 0"/><geometry><box size="7.296575 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="7.446554 1.044354 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.167542" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="7.446554 1.044354 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.167542" length="0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="5.019558 8.184152 0.25" rpy="0 0 0"/><geometry><box size="0.61561 0.310563 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="5.019558 8.184152 0.25" rpy="0 0 0"/><geometry><box size="0.61561 0.310563 0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="0.924246 3.127897 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.270729" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="0.924246 3.127897 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.270729" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="1.958681 2.169527 0.25" rpy="0 0 1.514043"/><geometry><box size="0.785725 0.310951 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="1.958681 2.169527 0.25" rpy="0 0 1.514043"/><geometry><box size="0.785725 0.310951 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="8.766573 7.493775 0.25" rpy="0 0 0"/><geometry><box size="0.972817 0.400934 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="8.766573 7.493775 0.25" rpy="0 0 0"/><geometry><box size="0.972817 0.400934 0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="6.211849 9.156809 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.238026" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="6.211849 9.156809 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.238026" length="0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="7.54475 3.515987 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.194857" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="7.54475 3.515987 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.194857" length="0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="2.848855 6.782351 0.25" rpy="0 0 0"/><geometry><box size="0.789212 0.490524 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="2.848855 6.782351 0.25" rpy="0 0 0"/><geometry><box size="0.789212 0.490524 0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="1.776487 8.215036 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.201473" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="1.776487 8.215036 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.201473" length="0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="6.333784 2.267229 0.25" rpy="0 0 0"/><geometry><box size="0.88184 0.626992 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="6.333784 2.267229 0.25" rpy="0 0 0"/><geometry><box size="0.88184 0.626992 0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="3.979577 6.909738 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.213094" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="3.979577 6.909738 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.213094" length="0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="7.750091 8.94147 0.25" rpy="0 0 0"/><geometry><box size="0.428517 0.716169 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="7.750091 8.94147 0.25" rpy="0 0 0"/><geometry><box size="0.428517 0.716169 0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="2.844519 2.923235 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051518" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="2.844519 2.923235 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051518" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="4.629614 1.941435 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062293" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="4.629614 1.941435 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062293" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="1.547094 0.720847 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026021" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="1.547094 0.720847 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026021" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="7.493272 7.420151 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04567" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="7.493272 7.420151 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04567" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="8.234974 2.510401 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069558" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="8.234974 2.510401 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069558" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="6.071346 4.762003 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051865" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="6.071346 4.762003 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051865" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="8.132486 6.458226 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056663" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="8.132486 6.458226 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056663" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="8.561187 8.413099 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058374" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="8.561187 8.413099 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058374" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="2.783502 8.202083 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036417" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="2.783502 8.202083 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036417" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="5.021667 3.838654 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027014" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="5.021667 3.838654 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027014" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="8.076721 4.800247 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065369" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="8.076721 4.800247 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065369" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="0.915262 8.543282 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06026" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="0.915262 8.543282 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06026" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="2.583349 1.328706 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053211" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="2.583349 1.328706 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053211" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="1.88254 7.085131 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048633" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="1.88254 7.085131 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048633" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="8.280643 3.742087 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068288" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="8.280643 3.742087 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068288" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="0.674862 0.896835 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04149" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="0.674862 0.896835 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04149" length="0.5"/></geometry></collision>
  </link>
</robot>
