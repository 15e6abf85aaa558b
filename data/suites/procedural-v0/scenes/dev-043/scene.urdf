<?xml version="1.0"?>
<!-- scenebench scene dev-043 (rooms-v0, seed 10043, hash d373b84ee00ce098) -->
<robot name="scene_dev-043">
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
    <visual name="wall_004"><origin xyz="3.640994 0.485815 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.771629 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.640994 0.485815 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.771629 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="3.640994 2.255823 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.368389 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="3.640994 2.255823 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.368389 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="3.640994 3.252546 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.625057 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="3.640994 3.252546 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.625057 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="3.640994 5.687003 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.843857 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="3.640994 5.687003 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.843857 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="3.640994 7.971928 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.725993 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="3.640994 7.971928 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.725993 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.640994 9.717462 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.365076 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.640994 9.717462 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.365076 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="6.692571 0.298654 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.397308 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="6.692571 0.298654 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.397308 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="6.692571 2.068663 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.74271 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="6.692571 2.068663 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.74271 0.5"/></geometry></collision>
    <visual name="wall_012"><origin xyz="6.692571 4.428796 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.977556 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_012"><origin xyz="6.692571 4.428796 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.977556 0.5"/></geometry></collision>
    <visual name="wall_013"><origin xyz="6.692571 6.863253 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.491358 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_013"><origin xyz="6.692571 6.863253 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.491358 0.5"/></geometry></collision>
    <visual name="wall_014"><origin xyz="6.692571 7.242078 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.266294 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_014"><origin xyz="6.692571 7.242078 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.266294 0.5"/></geometry></collision>
    <visual name="wall_015"><origin xyz="6.692571 8.987613 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.824775 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_015"><origin xyz="6.692571 8.987613 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.824775 0.5"/></geometry></collision>
    <visual name="wall_016"><origin xyz="0.234849 2.940018 0.25" rpy="0 0 0"/><geometry><box size="0.269698 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_016"><origin xyz="0.234849 2.940018 0.25" rpy="0 0 0"/><geometry><box size="0.269698 0.1 0.5"/></geometry></collision>
    <visual name="wall_017"><origin xyz="2.355346 2.940018 0.25" rpy="0 0 0"/><geometry><box size="2.571296 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_017"><origin xyz="2.355346 2.940018 0.25" rpy="0 0 0"/><geometry><box size="2.571296 0.1 0.5"/></geometry></collision>
    <visual name="wall_018"><origin xyz="4.548482 2.940018 0.25" rpy="0 0 0"/><geometry><box size="1.814978 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_018"><origin xyz="4.548482 2.940018 0.25" rpy="0 0 0"/><geometry><box size="1.814978 0.1 0.5"/></geometry></collision>
    <visual name="wall_019"><origin xyz="6.424271 2.940018 0.25" rpy="0 0 0"/><geometry><box size="0.5366 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_019"><origin xyz="6.424271 2.940018 0.25" rpy="0 0 0"/><geometry><box size="0.5366 0.1 0.5"/></geometry></collision>
    <visual name="wall_020"><origin xyz="6.857968 2.940018 0.25" rpy="0 0 0"/><geometry><box size="0.330795 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_020"><origin xyz="6.857968 2.940018 0.25" rpy="0 0 0"/><geometry><box size="0.330795 0.1 0.5"/></geometry></collision>
    <visual name="wall_021"><origin xyz="8.811683 2.940018 0.25" rpy="0 0 0"/><geometry><box size="2.176634 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_021"><origin xyz="8.811683 2.940018 0.25" rpy="0 0 0"/><geometry><box size="2.176634 0.1 0.5"/></geometry></collision>
    <visual name="wall_022"><origin xyz="0.553476 7.108932 0.25" rpy="0 0 0"/><geometry><box size="0.906952 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_022"><origin xyz="0.553476 7.108932 0.25" rpy="0 0 0"/><geometry><box size="0.906952 0.1 0.5"/></geometry></collision>
    <visual name="wall_023"><origin xyz="2.673973 7.108932 0.25" rpy="0 0 0"/><geometry><box size="1.934042 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_023"><origin xyz="2.673973 7.108932 0.25" rpy="0 0 0"/><geometry><box size="1.934042 0.1 0.5"/></geometry></collision>
    <visual name="wall_024"><origin xyz="4.294995 7.108932 0.25" rpy="0 0 0"/><geometry><box size="1.308002 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_024"><origin xyz="4.294995 7.108932 0.25" rpy="0 0 0"/><geometry><box size="1.308002 0.1 0.5"/></geometry></collision>
    <visual name="wall_025"><origin xyz="6.170783 7.108932 0.25" rpy="0 0 0"/><geometry><box size="1.043575 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_025"><origin xyz="6.170783 7.108932 0.25" rpy="0 0 0"/><geometry><box size="1.043575 0.1 0.5"/></geometry></collision>
    <visual name="wall_026"><origin xyz="7.250004 7.108932 0.25" rpy="0 0 0"/><geometry><box size="1.114865 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_026"><origin xyz="7.250004 7.108932 0.25" rpy="0 0 0"/><geometry><box size="1.114865 0.1 0.5"/></geometry></collision>
    <visual name="wall_027"><origin xyz="9.203718 7.108932 0.25" rpy="0 0 0"/><geometry><box size="1.392564 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_027"><origin xyz="9.203718 7.108932 0.25" rpy="0 0 0"/><geometry><box size="1.392564 0.1 0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="5.213954 1.415701 0.25" rpy="0 0 0"/><geometry><box size="0.870385 0.797328 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="5.213954 1.415701 0.25" rpy="0 0 0"/><geometry><box size="0.870385 0.797328 0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="5.253962 9.066658 0.25" rpy="0 0 0"/><geometry><box size="0.656872 0.319727 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="5.253962 9.066658 0.25" rpy="0 0 0"/><geometry><box size="0.656872 0.319727 0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="0.887894 0.96625 0.25" rpy="0 0 0"/><geometry><box size="0.407218 0.555226 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="0.887894 0.96625 0.25" rpy="0 0 0"/><geometry><box size="0.407218 0.555226 0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="2.169047 4.487603 0.25" rpy="0 0 0"/><geometry><box size="0.475672 0.872773 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="2.169047 4.487603 0.25" rpy="0 0 0"/><geometry><box size="0.475672 0.872773 0.5"/></geometry></collision>
  </link>
</robot>
