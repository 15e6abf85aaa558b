<?xml version="1.0"?>
<!-- scenebench scene dev-001 (clutter-v0, seed 10001, hash e00368b4a43b5e20) -->
<robot name="scene_dev-001">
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
    <visual name="cylinder_004"><origin xyz="7.105103 6.268808 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.240909" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_004"><origin xyz="7.105103 6.268808 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.240909" length="0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="3.071183 2.79605 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.397946" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="3.071183 2.79605 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.397946" length="0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="6.509292 7.795858 0.25" rpy="0 0 0"/><geometry><box size="0.905431 0.808612 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="6.509292 7.795858 0.25" rpy="0 0 0"/><geometry><box size="0.905431 0.808612 0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="5.302488 2.055134 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.250183" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="5.302488 2.055134 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.250183" length="0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="1.389749 8.76178 0.25" rpy="0 0 0"/><geometry><box size="0.377487 0.334522 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="1.389749 8.76178 0.25" rpy="0 0 0"/><geometry><box size="0.377487 0.334522 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="7.523945 4.667868 0.25" rpy="0 0 0"/><geometry><box size="0.985746 0.974508 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="7.523945 4.667868 0.25" rpy="0 0 0"/><geometry><box size="0.985746 0.974508 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.757022 7.564535 0.25" rpy="0 0 0"/><geometry><box size="0.340679 0.304928 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.757022 7.564535 0.25" rpy="0 0 0"/><geometry><box size="0.340679 0.304928 0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="4.330814 8.677373 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.296861" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="4.330814 8.677373 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.296861" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="2.886621 4.185148 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.395686" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="2.886621 4.185148 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.395686" length="0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="9.095363 4.59311 0.25" rpy="0 0 0"/><geometry><box size="0.350375 0.962419 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="9.095363 4.59311 0.25" rpy="0 0 0"/><geometry><box size="0.350375 0.962419 0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="2.29906 1.529305 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.30508" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="2.29906 1.529305 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.30508" length="0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="2.131667 6.006396 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.354049" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="2.131667 6.006396 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.354049" length="0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="7.786655 2.305195 0.25" rpy="0 0 0"/><geometry><box size="0.690015 0.377794 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="7.786655 2.305195 0.25" rpy="0 0 0"/><geometry><box size="0.690015 0.377794 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="1.545547 2.877827 0.25" rpy="0 0 0"/><geometry><box size="0.562928 0.363959 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="1.545547 2.877827 0.25" rpy="0 0 0"/><geometry><box size="0.562928 0.363959 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="4.602473 3.871982 0.25" rpy="0 0 0"/><geometry><box size="0.733917 0.583233 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="4.602473 3.871982 0.25" rpy="0 0 0"/><geometry><box size="0.733917 0.583233 0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="8.965985 0.839022 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.1884" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="8.965985 0.839022 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.1884" length="0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="6.22228 3.586757 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.271561" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="6.22228 3.586757 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.271561" length="0.5"/></geometry></collision>
  </link>
</robot>
