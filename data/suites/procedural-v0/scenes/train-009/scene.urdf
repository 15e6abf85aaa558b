<?xml version="1.0"?>
<!-- scenebench scene train-009 (clutter-v0, seed 9, hash 8dbee8dfe29f9f3d) -->
<robot name="scene_train-009">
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
    <visual name="box_004"><origin xyz="8.628442 2.910809 0.25" rpy="0 0 0"/><geometry><box size="0.801252 0.940766 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="8.628442 2.910809 0.25" rpy="0 0 0"/><geometry><box size="0.801252 0.940766 0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="8.531858 9.098729 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.259312" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="8.531858 9.098729 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.259312" length="0.5"/></geometry></collision>
    <visual name="cylinder_006"><origin xyz="3.031975 7.359335 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.345648" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_006"><origin xyz="3.031975 7.359335 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.345648" length="0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="4.781753 7.870007 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.165563" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="4.781753 7.870007 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.165563" length="0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="3.795152 6.209532 0.25" rpy="0 0 2.925569"/><geometry><box size="0.833954 0.524675 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="3.795152 6.209532 0.25" rpy="0 0 2.925569"/><geometry><box size="0.833954 0.524675 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="1.955454 5.940338 0.25" rpy="0 0 0.532163"/><geometry><box size="0.836527 0.770873 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="1.955454 5.940338 0.25" rpy="0 0 0.532163"/><geometry><box size="0.836527 0.770873 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="5.392681 6.143709 0.25" rpy="0 0 0"/><geometry><box size="0.526034 0.804422 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="5.392681 6.143709 0.25" rpy="0 0 0"/><geometry><box size="0.526034 0.804422 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="8.96496 6.004941 0.25" rpy="0 0 0"/><geometry><box size="0.700324 0.856476 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="8.96496 6.004941 0.25" rpy="0 0 0"/><geometry><box size="0.700324 0.856476 0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="6.06624 8.151679 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.288405" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="6.06624 8.151679 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.288405" length="0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="6.458574 2.415213 0.25" rpy="0 0 0.418361"/><geometry><box size="0.488701 0.866947 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="6.458574 2.415213 0.25" rpy="0 0 0.418361"/><geometry><box size="0.488701 0.866947 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="1.521496 3.729977 0.25" rpy="0 0 0"/><geometry><box size="0.582804 0.395193 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="1.521496 3.729977 0.25" rpy="0 0 0"/><geometry><box size="0.582804 0.395193 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="4.231012 3.740352 0.25" rpy="0 0 1.326744"/><geometry><box size="0.757839 0.587079 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="4.231012 3.740352 0.25" rpy="0 0 1.326744"/><geometry><box size="0.757839 0.587079 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="1.196785 8.980235 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.185792" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="1.196785 8.980235 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.185792" length="0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="4.080247 1.763884 0.25" rpy="0 0 2.350572"/><geometry><box size="0.516799 0.336256 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="4.080247 1.763884 0.25" rpy="0 0 2.350572"/><geometry><box size="0.516799 0.336256 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="8.304504 7.577987 0.25" rpy="0 0 0"/><geometry><box size="0.466451 0.54493 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="8.304504 7.577987 0.25" rpy="0 0 0"/><geometry><box size="0.466451 0.54493 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="1.295457 0.931202 0.25" rpy="0 0 0.023257"/><geometry><box size="0.752086 0.371452 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="1.295457 0.931202 0.25" rpy="0 0 0.023257"/><geometry><box size="0.752086 0.371452 0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="5.202637 4.797457 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.225827" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="5.202637 4.797457 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.225827" length="0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="7.432588 5.846078 0.25" rpy="0 0 0"/><geometry><box size="0.617036 0.645432 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="7.432588 5.846078 0.25" rpy="0 0 0"/><geometry><box size="0.617036 0.645432 0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="1.196972 7.512444 0.25" rpy="0 0 2.387949"/><geometry><box size="0.477711 0.652199 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="1.196972 7.512444 0.25" rpy="0 0 2.387949"/><geometry><box size="0.477711 0.652199 0.5"/></geometry></collision>
    <visual name="cylinder_023"><origin xyz="7.0845 3.834983 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.290278" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_023"><origin xyz="7.0845 3.834983 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.290278" length="0.5"/></geometry></collision>
    <visual name="cylinder_024"><origin xyz="7.319885 8.560974 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.253954" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_024"><origin xyz="7.319885 8.560974 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.253954" length="0.5"/></geometry></collision>
    <visual name="cylinder_025"><origin xyz="7.094788 1.105949 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.373035" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_025"><origin xyz="7.094788 1.105949 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.373035" length="0.5"/></geometry></collision>
    <visual name="box_026"><origin xyz="3.651774 8.428335 0.25" rpy="0 0 0"/><geometry><box size="0.985162 0.448164 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_026"><origin xyz="3.651774 8.428335 0.25" rpy="0 0 0"/><geometry><box size="0.985162 0.448164 0.5"/></geometry></collision>
    <visual name="box_027"><origin xyz="6.232456 4.712095 0.25" rpy="0 0 0"/><geometry><box size="0.371205 0.426759 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_027"><origin xyz="6.232456 4.712095 0.25" rpy="0 0 0"/><geometry><box size="0.371205 0.426759 0.5"/></geometry></collision>
    <visual name="cylinder_028"><origin xyz="2.350648 8.79079 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.213538" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_028"><origin xyz="2.350648 8.79079 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.213538" length="0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="2.725403 2.561095 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.359786" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="2.725403 2.561095 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.359786" length="0.5"/></geometry></collision>
    <visual name="cylinder_030"><origin xyz="8.734089 1.328856 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.29571" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_030"><origin xyz="8.734089 1.328856 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.29571" length="0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="3.037927 3.752965 0.25" rpy="0 0 0"/><geometry><box size="0.634027 0.563595 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="3.037927 3.752965 0.25" rpy="0 0 0"/><geometry><box size="0.634027 0.563595 0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="5.111488 2.241516 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.318519" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="5.111488 2.241516 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.318519" length="0.5"/></geometry></collision>
    <visual name="box_033"><origin xyz="8.715398 4.509696 0.25" rpy="0 0 0"/><geometry><box size="0.600468 0.451669 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_033"><origin xyz="8.715398 4.509696 0.25" rpy="0 0 0"/><geometry><box size="0.600468 0.451669 0.5"/></geometry></collision>
  </link>
</robot>
