<?xml version="1.0"?>
<!-- scenebench scene test-015 (mixed-v0, seed 20015, hash 859b89a729d0b742) -->
<robot name="scene_test-015">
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
    <visual name="wall_004"><origin xyz="0.955891 5.965664 0.25" rpy="0 0 0"/><geometry><box size="1.711782 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="0.955891 5.965664 0.25" rpy="0 0 0"/><geometry><box size="1.711782 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="6.355891 5.965664 0.25" rpy="0 0 0"/><geometry><box size="7.088218 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="6.355891 5.965664 0.25" rpy="0 0 0"/><geometry><box size="7.088218 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="4.6019 8.318572 0.25" rpy="0 0 2.531724"/><geometry><box size="0.489747 0.774884 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="4.6019 8.318572 0.25" rpy="0 0 2.531724"/><geometry><box size="0.489747 0.774884 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="4.923673 1.112706 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.299971" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="4.923673 1.112706 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.299971" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="4.066713 2.06321 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.21636" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="4.066713 2.06321 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.21636" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="4.817573 3.470481 0.25" rpy="0 0 0"/><geometry><box size="0.488592 0.851565 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="4.817573 3.470481 0.25" rpy="0 0 0"/><geometry><box size="0.488592 0.851565 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="1.839104 3.473481 0.25" rpy="0 0 0.766202"/><geometry><box size="0.441216 0.680169 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="1.839104 3.473481 0.25" rpy="0 0 0.766202"/><geometry><box size="0.441216 0.680169 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="8.659801 5.158944 0.25" rpy="0 0 1.394038"/><geometry><box size="0.401333 0.627977 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="8.659801 5.158944 0.25" rpy="0 0 1.394038"/><geometry><box size="0.401333 0.627977 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="2.431494 4.636738 0.25" rpy="0 0 0.716662"/><geometry><box size="0.922022 0.502561 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="2.431494 4.636738 0.25" rpy="0 0 0.716662"/><geometry><box size="0.922022 0.502561 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="8.009941 7.555892 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.16836" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="8.009941 7.555892 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.16836" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="7.937238 3.946597 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032337" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="7.937238 3.946597 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032337" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="1.071785 2.382368 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029459" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="1.071785 2.382368 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029459" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="3.520732 3.074889 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064859" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="3.520732 3.074889 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064859" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="4.295438 7.199617 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039456" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="4.295438 7.199617 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039456" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="1.759632 1.512512 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051562" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="1.759632 1.512512 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051562" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="7.387799 2.749778 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041525" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="7.387799 2.749778 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041525" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="6.021095 7.356773 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048308" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="6.021095 7.356773 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048308" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="6.005841 4.185893 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063232" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="6.005841 4.185893 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063232" length="0.5"/></geometry></collision>
  </link>
</robot>
