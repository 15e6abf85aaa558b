<?xml version="1.0"?>
<!-- scenebench scene train-121 (clutter-v0, seed 121, hash 8779b5dcfe6ed88d) -->
<robot name="scene_train-121">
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
    <visual name="box_004"><origin xyz="6.301595 3.019444 0.25" rpy="0 0 0"/><geometry><box size="0.715493 0.855144 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="6.301595 3.019444 0.25" rpy="0 0 0"/><geometry><box size="0.715493 0.855144 0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="4.456231 3.890958 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.157498" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="4.456231 3.890958 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.157498" length="0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="7.736581 6.684304 0.25" rpy="0 0 0"/><geometry><box size="0.87644 0.718603 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="7.736581 6.684304 0.25" rpy="0 0 0"/><geometry><box size="0.87644 0.718603 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="5.570542 5.016337 0.25" rpy="0 0 0"/><geometry><box size="0.749139 0.351641 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="5.570542 5.016337 0.25" rpy="0 0 0"/><geometry><box size="0.749139 0.351641 0.5"/></geometry></collision>
    <visual name="cylinder_008"><origin xyz="2.96363 6.286724 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.275469" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_008"><origin xyz="2.96363 6.286724 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.275469" length="0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="3.303313 2.699582 0.25" rpy="0 0 0"/><geometry><box size="0.638129 0.878909 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="3.303313 2.699582 0.25" rpy="0 0 0"/><geometry><box size="0.638129 0.878909 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="7.664579 1.001382 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.232323" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="7.664579 1.001382 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.232323" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="4.662267 7.991507 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.168565" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="4.662267 7.991507 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.168565" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="7.864046 2.278178 0.25" rpy="0 0 1.036206"/><geometry><box size="0.724501 0.60957 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="7.864046 2.278178 0.25" rpy="0 0 1.036206"/><geometry><box size="0.724501 0.60957 0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="6.440135 6.92866 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18546" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="6.440135 6.92866 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18546" length="0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="2.112895 1.139022 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.215649" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="2.112895 1.139022 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.215649" length="0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="2.006282 2.801621 0.25" rpy="0 0 0"/><geometry><box size="0.778877 0.312543 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="2.006282 2.801621 0.25" rpy="0 0 0"/><geometry><box size="0.778877 0.312543 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="1.99796 5.046117 0.25" rpy="0 0 0"/><geometry><box size="0.961009 0.932581 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="1.99796 5.046117 0.25" rpy="0 0 0"/><geometry><box size="0.961009 0.932581 0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="8.896107 3.051959 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.236677" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="8.896107 3.051959 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.236677" length="0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="4.00377 4.818688 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.34779" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="4.00377 4.818688 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.34779" length="0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="5.933022 8.480974 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.190271" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="5.933022 8.480974 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.190271" length="0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="9.122334 8.196634 0.25" rpy="0 0 0"/><geometry><box size="0.308959 0.461694 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="9.122334 8.196634 0.25" rpy="0 0 0"/><geometry><box size="0.308959 0.461694 0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="1.37283 6.773306 0.25" rpy="0 0 0"/><geometry><box size="0.339704 0.476063 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="1.37283 6.773306 0.25" rpy="0 0 0"/><geometry><box size="0.339704 0.476063 0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="5.724236 1.437163 0.25" rpy="0 0 2.044098"/><geometry><box size="0.872134 0.856955 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="5.724236 1.437163 0.25" rpy="0 0 2.044098"/><geometry><box size="0.872134 0.856955 0.5"/></geometry></collision>
  </link>
</robot>
