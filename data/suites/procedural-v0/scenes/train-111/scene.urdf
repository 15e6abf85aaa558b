<?xml version="1.0"?>
<!-- scenebench scene train-111 (mixed-v0, seed 111, hash 5a586a70f580f0c2) -->
<robot name="scene_train-111">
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
    <visual name="wall_004"><origin xyz="4.027752 2.323261 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.446522 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.027752 2.323261 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.446522 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.027752 7.723261 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.353478 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.027752 7.723261 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.353478 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="5.634431 1.088001 0.25" rpy="0 0 0.091158"/><geometry><box size="0.782948 0.688899 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="5.634431 1.088001 0.25" rpy="0 0 0.091158"/><geometry><box size="0.782948 0.688899 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="7.911221 6.220452 0.25" rpy="0 0 0"/><geometry><box size="0.473685 0.648696 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="7.911221 6.220452 0.25" rpy="0 0 0"/><geometry><box size="0.473685 0.648696 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="1.066012 3.871847 0.25" rpy="0 0 1.16865"/><geometry><box size="0.341007 0.815057 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="1.066012 3.871847 0.25" rpy="0 0 1.16865"/><geometry><box size="0.341007 0.815057 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="8.716727 8.719493 0.25" rpy="0 0 0"/><geometry><box size="0.981944 0.655972 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="8.716727 8.719493 0.25" rpy="0 0 0"/><geometry><box size="0.981944 0.655972 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="7.112362 0.799777 0.25" rpy="0 0 0"/><geometry><box size="0.82109 0.39894 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="7.112362 0.799777 0.25" rpy="0 0 0"/><geometry><box size="0.82109 0.39894 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="9.071868 2.054804 0.25" rpy="0 0 0"/><geometry><box size="0.475069 0.993755 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="9.071868 2.054804 0.25" rpy="0 0 0"/><geometry><box size="0.475069 0.993755 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="5.021187 8.656823 0.25" rpy="0 0 0"/><geometry><box size="0.765106 0.376318 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="5.021187 8.656823 0.25" rpy="0 0 0"/><geometry><box size="0.765106 0.376318 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="5.112392 3.50345 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.313804" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="5.112392 3.50345 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.313804" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="3.113333 6.291612 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055048" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="3.113333 6.291612 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055048" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="2.258189 3.636433 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073939" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="2.258189 3.636433 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073939" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="6.536398 3.6867 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063386" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="6.536398 3.6867 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063386" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="7.894687 7.647916 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032728" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="7.894687 7.647916 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032728" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="5.059792 2.221928 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034345" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="5.059792 2.221928 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034345" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="2.270286 2.762738 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030185" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="2.270286 2.762738 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030185" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="6.702798 5.143306 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039717" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="6.702798 5.143306 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039717" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="2.830245 3.91414 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028062" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="2.830245 3.91414 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028062" length="0.5"/></geometry></collision>
  </link>
</robot>
