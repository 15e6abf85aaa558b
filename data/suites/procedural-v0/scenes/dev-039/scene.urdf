<?xml version="1.0"?>
<!-- scenebench scene dev-039 (mixed-v0, seed 10039, hash 78fd5394de7f4c4c) -->
<robot name="scene_dev-039">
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
    <visual name="wall_004"><origin xyz="3.928524 1.784029 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.368058 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.928524 1.784029 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.368058 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="3.928524 7.184029 0.25" rpy="0 0 0"/><geometry><box size="0.1 5.431942 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="3.928524 7.184029 0.25" rpy="0 0 0"/><geometry><box size="0.1 5.431942 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="8.930405 5.596722 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.230055" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="8.930405 5.596722 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.230055" length="0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="7.456324 2.46354 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.226426" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="7.456324 2.46354 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.226426" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="5.445786 4.057433 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.32936" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="5.445786 4.057433 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.32936" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="6.255478 6.923668 0.25" rpy="0 0 2.388891"/><geometry><box size="0.46587 0.910146 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="6.255478 6.923668 0.25" rpy="0 0 2.388891"/><geometry><box size="0.46587 0.910146 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="5.83068 1.402575 0.25" rpy="0 0 0"/><geometry><box size="0.93212 0.70016 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="5.83068 1.402575 0.25" rpy="0 0 0"/><geometry><box size="0.93212 0.70016 0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="2.103818 7.801882 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.188434" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="2.103818 7.801882 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.188434" length="0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="1.839763 6.326616 0.25" rpy="0 0 0"/><geometry><box size="0.308241 0.644104 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="1.839763 6.326616 0.25" rpy="0 0 0"/><geometry><box size="0.308241 0.644104 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="5.474439 2.460232 0.25" rpy="0 0 0"/><geometry><box size="0.969833 0.357793 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="5.474439 2.460232 0.25" rpy="0 0 0"/><geometry><box size="0.969833 0.357793 0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="2.745416 3.875652 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050387" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="2.745416 3.875652 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050387" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="8.278183 2.759693 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046297" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="8.278183 2.759693 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046297" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="8.029497 5.075811 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038887" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="8.029497 5.075811 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038887" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="1.516615 0.790804 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042039" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="1.516615 0.790804 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042039" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="2.790946 5.984605 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058179" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="2.790946 5.984605 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058179" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="2.890479 7.472587 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040209" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="2.890479 7.472587 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040209" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="0.697337 8.999851 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069624" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="0.697337 8.999851 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069624" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="8.202878 1.612999 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027006" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="8.202878 1.612999 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027006" length="0.5"/></geometry></collision>
  </link>
</robot>
