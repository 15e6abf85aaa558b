<?xml version="1.0"?>
<!-- scenebench scene train-159 (mixed-v0, seed 159, hash f56fe1f8d72c82d3) -->
<robot name="scene_train-159">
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
    <visual name="wall_004"><origin xyz="1.757752 5.224622 0.25" rpy="0 0 0"/><geometry><box size="3.315505 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="1.757752 5.224622 0.25" rpy="0 0 0"/><geometry><box size="3.315505 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="7.157752 5.224622 0.25" rpy="0 0 0"/><geometry><box size="5.484495 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="7.157752 5.224622 0.25" rpy="0 0 0"/><geometry><box size="5.484495 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="6.513777 4.192532 0.25" rpy="0 0 0"/><geometry><box size="0.351379 0.446404 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="6.513777 4.192532 0.25" rpy="0 0 0"/><geometry><box size="0.351379 0.446404 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="5.459412 1.760018 0.25" rpy="0 0 0"/><geometry><box size="0.333627 0.972552 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="5.459412 1.760018 0.25" rpy="0 0 0"/><geometry><box size="0.333627 0.972552 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="2.111727 7.716217 0.25" rpy="0 0 0"/><geometry><box size="0.750314 0.835749 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="2.111727 7.716217 0.25" rpy="0 0 0"/><geometry><box size="0.750314 0.835749 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="8.719718 8.747254 0.25" rpy="0 0 0"/><geometry><box size="0.707265 0.636841 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="8.719718 8.747254 0.25" rpy="0 0 0"/><geometry><box size="0.707265 0.636841 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="4.24219 3.242919 0.25" rpy="0 0 0"/><geometry><box size="0.336656 0.342755 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="4.24219 3.242919 0.25" rpy="0 0 0"/><geometry><box size="0.336656 0.342755 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="2.75116 2.248165 0.25" rpy="0 0 0"/><geometry><box size="0.940793 0.322347 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="2.75116 2.248165 0.25" rpy="0 0 0"/><geometry><box size="0.940793 0.322347 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="6.68343 8.300013 0.25" rpy="0 0 0"/><geometry><box size="0.846368 0.51296 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="6.68343 8.300013 0.25" rpy="0 0 0"/><geometry><box size="0.846368 0.51296 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="6.497348 2.842741 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.37374" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="6.497348 2.842741 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.37374" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="7.704918 7.998302 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062696" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="7.704918 7.998302 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062696" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="4.407924 4.217437 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067507" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="4.407924 4.217437 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067507" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="3.098163 6.175498 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062005" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="3.098163 6.175498 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062005" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="8.232165 7.087533 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073409" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="8.232165 7.087533 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073409" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="1.297126 4.428558 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069434" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="1.297126 4.428558 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069434" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="3.328306 6.953213 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026717" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="3.328306 6.953213 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026717" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="4.566703 2.316994 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036458" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="4.566703 2.316994 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036458" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="2.685664 3.482229 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074628" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="2.685664 3.482229 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074628" length="0.5"/></geometry></collision>
  </link>
</robot>
