<?xml version="1.0"?>
<!-- scenebench scene train-135 (mixed-v0, seed 135, hash 32e65ec5955872e5) -->
<robot name="scene_train-135">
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
    <visual name="wall_004"><origin xyz="3.862936 4.355402 0.25" rpy="0 0 0"/><geometry><box size="7.525873 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.862936 4.355402 0.25" rpy="0 0 0"/><geometry><box size="7.525873 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="9.262936 4.355402 0.25" rpy="0 0 0"/><geometry><box size="1.274127 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="9.262936 4.355402 0.25" rpy="0 0 0"/><geometry><box size="1.274127 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="7.794382 1.854036 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.323469" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="7.794382 1.854036 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.323469" length="0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="3.506714 8.739625 0.25" rpy="0 0 0"/><geometry><box size="0.597145 0.600326 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="3.506714 8.739625 0.25" rpy="0 0 0"/><geometry><box size="0.597145 0.600326 0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="6.230635 0.980324 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.372696" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="6.230635 0.980324 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.372696" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="5.133434 7.422988 0.25" rpy="0 0 0.230638"/><geometry><box size="0.90888 0.494326 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="5.133434 7.422988 0.25" rpy="0 0 0.230638"/><geometry><box size="0.90888 0.494326 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="5.472466 5.861737 0.25" rpy="0 0 3.123968"/><geometry><box size="0.5792 0.689977 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="5.472466 5.861737 0.25" rpy="0 0 3.123968"/><geometry><box size="0.5792 0.689977 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="4.578157 2.42631 0.25" rpy="0 0 0.142189"/><geometry><box size="0.989109 0.738217 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="4.578157 2.42631 0.25" rpy="0 0 0.142189"/><geometry><box size="0.989109 0.738217 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="2.356486 3.192245 0.25" rpy="0 0 0.9468"/><geometry><box size="0.304007 0.981957 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="2.356486 3.192245 0.25" rpy="0 0 0.9468"/><geometry><box size="0.304007 0.981957 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="0.859881 2.549941 0.25" rpy="0 0 0"/><geometry><box size="0.49685 0.347617 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="0.859881 2.549941 0.25" rpy="0 0 0"/><geometry><box size="0.49685 0.347617 0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="2.310106 5.16468 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038309" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="2.310106 5.16468 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038309" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="6.448745 8.637562 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052258" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="6.448745 8.637562 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052258" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="0.94462 5.311896 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037335" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="0.94462 5.311896 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037335" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="8.177647 0.801225 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074818" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="8.177647 0.801225 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074818" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="7.243355 7.343468 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025708" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="7.243355 7.343468 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025708" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="1.489407 6.697672 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035142" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="1.489407 6.697672 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035142" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="9.300184 8.666608 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070326" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="9.300184 8.666608 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070326" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="7.382042 6.22785 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074629" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="7.382042 6.22785 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074629" length="0.5"/></geometry></collision>
  </link>
</robot>
