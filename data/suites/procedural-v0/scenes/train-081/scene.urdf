<?xml version="1.0"?>
<!-- scenebench scene train-081 (clutter-v0, seed 81, hash 4ac5620d8cb0ca17) -->
<robot name="scene_train-081">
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
    <visual name="box_004"><origin xyz="4.35431 2.173958 0.25" rpy="0 0 0"/><geometry><box size="0.611182 0.65215 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="4.35431 2.173958 0.25" rpy="0 0 0"/><geometry><box size="0.611182 0.65215 0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="4.660647 1.054256 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.161265" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="4.660647 1.054256 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.161265" length="0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="9.076709 7.128644 0.25" rpy="0 0 0"/><geometry><box size="0.53108 0.787209 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="9.076709 7.128644 0.25" rpy="0 0 0"/><geometry><box size="0.53108 0.787209 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="7.58232 2.130031 0.25" rpy="0 0 1.261262"/><geometry><box size="0.599204 0.436061 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="7.58232 2.130031 0.25" rpy="0 0 1.261262"/><geometry><box size="0.599204 0.436061 0.5"/></geometry></collision>
    <visual name="cylinder_008"><origin xyz="1.193238 9.146944 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.218469" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_008"><origin xyz="1.193238 9.146944 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.218469" length="0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="3.126144 1.30522 0.25" rpy="0 0 0"/><geometry><box size="0.836355 0.956662 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="3.126144 1.30522 0.25" rpy="0 0 0"/><geometry><box size="0.836355 0.956662 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="1.490291 2.931876 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.34117" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="1.490291 2.931876 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.34117" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="7.371859 7.175769 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.398006" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="7.371859 7.175769 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.398006" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="3.649031 6.562964 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.356158" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="3.649031 6.562964 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.356158" length="0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="5.394482 6.548319 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.187826" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="5.394482 6.548319 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.187826" length="0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="2.980819 4.173293 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.164064" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="2.980819 4.173293 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.164064" length="0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="4.699188 7.616518 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.296207" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="4.699188 7.616518 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.296207" length="0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="2.084905 4.529229 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.294693" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="2.084905 4.529229 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.294693" length="0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="7.076952 5.989658 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.287079" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="7.076952 5.989658 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.287079" length="0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="1.398756 1.680443 0.25" rpy="0 0 0"/><geometry><box size="0.626962 0.559114 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="1.398756 1.680443 0.25" rpy="0 0 0"/><geometry><box size="0.626962 0.559114 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="2.977466 9.12689 0.25" rpy="0 0 0"/><geometry><box size="0.650765 0.411638 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="2.977466 9.12689 0.25" rpy="0 0 0"/><geometry><box size="0.650765 0.411638 0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="6.44811 3.218671 0.25" rpy="0 0 0"/><geometry><box size="0.516964 0.90281 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="6.44811 3.218671 0.25" rpy="0 0 0"/><geometry><box size="0.516964 0.90281 0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="6.1617 4.726692 0.25" rpy="0 0 0"/><geometry><box size="0.749746 0.433552 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="6.1617 4.726692 0.25" rpy="0 0 0"/><geometry><box size="0.749746 0.433552 0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="3.663458 5.526224 0.25" rpy="0 0 0"/><geometry><box size="0.52561 0.306031 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="3.663458 5.526224 0.25" rpy="0 0 0"/><geometry><box size="0.52561 0.306031 0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="2.569439 5.869307 0.25" rpy="0 0 0"/><geometry><box size="0.316538 0.928698 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="2.569439 5.869307 0.25" rpy="0 0 0"/><geometry><box size="0.316538 0.928698 0.5"/></geometry></collision>
    <visual name="box_024"><origin xyz="4.145125 3.294532 0.25" rpy="0 0 3.081591"/><geometry><box size="0.849593 0.434449 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_024"><origin xyz="4.145125 3.294532 0.25" rpy="0 0 3.081591"/><geometry><box size="0.849593 0.434449 0.5"/></geometry></collision>
    <visual name="box_025"><origin xyz="8.364596 4.667153 0.25" rpy="0 0 0"/><geometry><box size="0.945649 0.579297 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_025"><origin xyz="8.364596 4.667153 0.25" rpy="0 0 0"/><geometry><box size="0.945649 0.579297 0.5"/></geometry></collision>
    <visual name="box_026"><origin xyz="1.975032 7.818325 0.25" rpy="0 0 0"/><geometry><box size="0.825412 0.722854 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_026"><origin xyz="1.975032 7.818325 0.25" rpy="0 0 0"/><geometry><box size="0.825412 0.722854 0.5"/></geometry></collision>
    <visual name="box_027"><origin xyz="7.565628 8.632966 0.25" rpy="0 0 0"/><geometry><box size="0.378259 0.51427 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_027"><origin xyz="7.565628 8.632966 0.25" rpy="0 0 0"/><geometry><box size="0.378259 0.51427 0.5"/></geometry></collision>
    <visual name="cylinder_028"><origin xyz="4.98568 5.008255 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.282676" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_028"><origin xyz="4.98568 5.008255 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.282676" length="0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="5.709641 8.062732 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.289634" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="5.709641 8.062732 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.289634" length="0.5"/></geometry></collision>
    <visual name="cylinder_030"><origin xyz="8.530523 5.70583 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.210201" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_030"><origin xyz="8.530523 5.70583 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.210201" length="0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="6.215691 1.131396 0.25" rpy="0 0 0"/><geometry><box size="0.557048 0.424987 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="6.215691 1.131396 0.25" rpy="0 0 0"/><geometry><box size="0.557048 0.424987 0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="8.887432 2.526832 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.223062" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="8.887432 2.526832 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.223062" length="0.5"/></geometry></collision>
    <visual name="box_033"><origin xyz="4.434604 8.837897 0.25" rpy="0 0 0"/><geometry><box size="0.672405 0.355541 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_033"><origin xyz="4.434604 8.837897 0.25" rpy="0 0 0"/><geometry><box size="0.672405 0.355541 0.5"/></geometry></collision>
    <visual name="cylinder_034"><origin xyz="7.848663 3.404161 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.250282" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_034"><origin xyz="7.848663 3.404161 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.250282" length="0.5"/></geometry></collision>
    <visual name="cylinder_035"><origin xyz="8.464524 0.954601 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.328666" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_035"><origin xyz="8.464524 0.954601 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.328666" length="0.5"/></geometry></collision>
  </link>
</robot>
