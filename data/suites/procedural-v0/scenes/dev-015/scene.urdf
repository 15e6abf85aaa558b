<?xml version="1.0"?>
<!-- scenebench scene dev-015 (mixed-v0, seed 10015, hash ae287bf21879868c) -->
<robot name="scene_dev-015">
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
    <visual name="wall_004"><origin xyz="4.437215 1.198379 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.196759 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.437215 1.198379 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.196759 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.437215 6.598379 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.603241 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.437215 6.598379 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.603241 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="6.964083 8.429234 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.346593" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="6.964083 8.429234 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.346593" length="0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="8.607686 3.236016 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.390759" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="8.607686 3.236016 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.390759" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="6.824168 6.462222 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.199372" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="6.824168 6.462222 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.199372" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="6.340112 4.710392 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.17192" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="6.340112 4.710392 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.17192" length="0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="3.025322 6.319334 0.25" rpy="0 0 0"/><geometry><box size="0.352822 0.610952 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="3.025322 6.319334 0.25" rpy="0 0 0"/><geometry><box size="0.352822 0.610952 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="1.001801 8.328762 0.25" rpy="0 0 0"/><geometry><box size="0.743277 0.490875 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="1.001801 8.328762 0.25" rpy="0 0 0"/><geometry><box size="0.743277 0.490875 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="8.531696 6.186138 0.25" rpy="0 0 0.837618"/><geometry><box size="0.42702 0.309437 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="8.531696 6.186138 0.25" rpy="0 0 0.837618"/><geometry><box size="0.42702 0.309437 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="9.173144 8.27563 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.183865" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="9.173144 8.27563 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.183865" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="5.203049 8.437329 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037679" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="5.203049 8.437329 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037679" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="0.766737 4.055729 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025962" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="0.766737 4.055729 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025962" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="8.239197 5.101454 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058375" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="8.239197 5.101454 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058375" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="7.132297 3.743313 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066667" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="7.132297 3.743313 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066667" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="8.088856 1.805178 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051419" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="8.088856 1.805178 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051419" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="6.750348 7.416414 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033209" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="6.750348 7.416414 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033209" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="5.460853 1.277937 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061791" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="5.460853 1.277937 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061791" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="1.12384 3.259084 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061879" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="1.12384 3.259084 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061879" length="0.5"/></geometry></collision>
  </link>
</robot>
