<?xml version="1.0"?>
<!-- scenebench scene dev-033 (clutter-v0, seed 10033, hash a53dd1aaeb2c63ea) -->
<robot name="scene_dev-033">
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
    <visual name="box_004"><origin xyz="1.237161 7.036227 0.25" rpy="0 0 0"/><geometry><box size="0.860928 0.532999 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.237161 7.036227 0.25" rpy="0 0 0"/><geometry><box size="0.860928 0.532999 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="3.389202 8.503436 0.25" rpy="0 0 0.785048"/><geometry><box size="0.386614 0.710382 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="3.389202 8.503436 0.25" rpy="0 0 0.785048"/><geometry><box size="0.386614 0.710382 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.604165 2.968554 0.25" rpy="0 0 1.83141"/><geometry><box size="0.47093 0.873527 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.604165 2.968554 0.25" rpy="0 0 1.83141"/><geometry><box size="0.47093 0.873527 0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="5.647044 5.300459 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.350288" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="5.647044 5.300459 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.350288" length="0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="8.501151 8.090554 0.25" rpy="0 0 2.954056"/><geometry><box size="0.913802 0.528691 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="8.501151 8.090554 0.25" rpy="0 0 2.954056"/><geometry><box size="0.913802 0.528691 0.5"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="4.268195 4.086008 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.195462" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="4.268195 4.086008 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.195462" length="0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="4.230974 6.086574 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.186644" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="4.230974 6.086574 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.186644" length="0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="6.335174 0.885398 0.25" rpy="0 0 0"/><geometry><box size="0.934795 0.364229 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="6.335174 0.885398 0.25" rpy="0 0 0"/><geometry><box size="0.934795 0.364229 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="6.88238 3.771623 0.25" rpy="0 0 0"/><geometry><box size="0.800609 0.907647 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="6.88238 3.771623 0.25" rpy="0 0 0"/><geometry><box size="0.800609 0.907647 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="8.027935 1.719747 0.25" rpy="0 0 0"/><geometry><box size="0.767849 0.37604 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="8.027935 1.719747 0.25" rpy="0 0 0"/><geometry><box size="0.767849 0.37604 0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="6.213738 9.002086 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.255399" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="6.213738 9.002086 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.255399" length="0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="8.332707 3.606738 0.25" rpy="0 0 0"/><geometry><box size="0.380952 0.602469 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="8.332707 3.606738 0.25" rpy="0 0 0"/><geometry><box size="0.380952 0.602469 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="1.886578 8.385431 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.164267" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="1.886578 8.385431 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.164267" length="0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="1.342322 1.089069 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.379019" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="1.342322 1.089069 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.379019" length="0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="2.248306 5.307531 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.361798" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="2.248306 5.307531 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.361798" length="0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="2.964528 6.46568 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.181604" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="2.964528 6.46568 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.181604" length="0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="0.799923 9.03055 0.25" rpy="0 0 0"/><geometry><box size="0.367968 0.710664 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="0.799923 9.03055 0.25" rpy="0 0 0"/><geometry><box size="0.367968 0.710664 0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="8.969514 4.784479 0.25" rpy="0 0 1.375704"/><geometry><box size="0.395609 0.488874 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="8.969514 4.784479 0.25" rpy="0 0 1.375704"/><geometry><box size="0.395609 0.488874 0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="4.958107 2.494183 0.25" rpy="0 0 0.184259"/><geometry><box size="0.776109 0.921519 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="4.958107 2.494183 0.25" rpy="0 0 0.184259"/><geometry><box size="0.776109 0.921519 0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="3.609407 5.186628 0.25" rpy="0 0 2.869421"/><geometry><box size="0.874591 0.351688 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="3.609407 5.186628 0.25" rpy="0 0 2.869421"/><geometry><box size="0.874591 0.351688 0.5"/></geometry></collision>
    <visual name="box_024"><origin xyz="7.163494 6.108876 0.25" rpy="0 0 0"/><geometry><box size="0.655405 0.628682 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_024"><origin xyz="7.163494 6.108876 0.25" rpy="0 0 0"/><geometry><box size="0.655405 0.628682 0.5"/></geometry></collision>
    <visual name="box_025"><origin xyz="5.162414 7.579605 0.25" rpy="0 0 0"/><geometry><box size="0.9948 0.910243 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_025"><origin xyz="5.162414 7.579605 0.25" rpy="0 0 0"/><geometry><box size="0.9948 0.910243 0.5"/></geometry></collision>
    <visual name="cylinder_026"><origin xyz="5.030342 8.978205 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.185985" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_026"><origin xyz="5.030342 8.978205 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.185985" length="0.5"/></geometry></collision>
    <visual name="cylinder_027"><origin xyz="6.803544 8.038111 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.186314" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_027"><origin xyz="6.803544 8.038111 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.186314" length="0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="3.215808 3.537047 0.25" rpy="0 0 0"/><geometry><box size="0.418774 0.310697 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="3.215808 3.537047 0.25" rpy="0 0 0"/><geometry><box size="0.418774 0.310697 0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="3.981506 1.032168 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.203975" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="3.981506 1.032168 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.203975" length="0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="2.90226 2.118865 0.25" rpy="0 0 2.298862"/><geometry><box size="0.667949 0.600456 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="2.90226 2.118865 0.25" rpy="0 0 2.298862"/><geometry><box size="0.667949 0.600456 0.5"/></geometry></collision>
    <visual name="cylinder_031"><origin xyz="3.032674 7.354281 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.1767" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_031"><origin xyz="3.032674 7.354281 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.1767" length="0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="8.850714 6.20159 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.283084" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="8.850714 6.20159 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.283084" length="0.5"/></geometry></collision>
    <visual name="cylinder_033"><origin xyz="8.814773 9.130283 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.216095" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_033"><origin xyz="8.814773 9.130283 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.216095" length="0.5"/></geometry></collision>
    <visual name="cylinder_034"><origin xyz="9.129607 0.863625 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.211579" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_034"><origin xyz="9.129607 0.863625 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.211579" length="0.5"/></geometry></collision>
    <visual name="cylinder_035"><origin xyz="6.735988 2.391082 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.357443" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_035"><origin xyz="6.735988 2.391082 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.357443" length="0.5"/></geometry></collision>
  </link>
</robot>
