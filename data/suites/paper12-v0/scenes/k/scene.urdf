<?xml version="1.0"?>
<!-- scenebench scene k (mixed-v0, seed 1210, hash 98b25f696977c942) -->
<robot name="scene_k">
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
    <visual name="wall_004"><origin xyz="4.500772 2.532519 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.865038 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.500772 2.532519 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.865038 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.500772 7.932519 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.934962 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.500772 7.932519 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.934962 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="1.524531 2.319492 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.39296" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="1.524531 2.319492 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.39296" length="0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="5.438391 1.311745 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.38071" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="5.438391 1.311745 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.38071" length="0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="3.587262 4.462519 0.25" rpy="0 0 3.064819"/><geometry><box size="0.302684 0.47005 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="3.587262 4.462519 0.25" rpy="0 0 3.064819"/><geometry><box size="0.302684 0.47005 0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="7.478292 7.360143 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.158818" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="7.478292 7.360143 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.158818" length="0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="1.083453 6.939278 0.25" rpy="0 0 0"/><geometry><box size="0.640151 0.646794 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="1.083453 6.939278 0.25" rpy="0 0 0"/><geometry><box size="0.640151 0.646794 0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="2.962768 8.988758 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.391019" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="2.962768 8.988758 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.391019" length="0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="8.299436 8.64481 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.252982" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="8.299436 8.64481 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.252982" length="0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="6.316649 6.90467 0.25" rpy="0 0 0"/><geometry><box size="0.822783 0.667456 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="6.316649 6.90467 0.25" rpy="0 0 0"/><geometry><box size="0.822783 0.667456 0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="7.308731 6.213041 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041977" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="7.308731 6.213041 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041977" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="3.045523 2.721122 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058529" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="3.045523 2.721122 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058529" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="5.576637 5.242175 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068455" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="5.576637 5.242175 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068455" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="1.377557 7.929772 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049671" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="1.377557 7.929772 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049671" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="2.741509 7.900673 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046762" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="2.741509 7.900673 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046762" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="8.665151 2.516367 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074219" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="8.665151 2.516367 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074219" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="0.803301 5.369073 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041278" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="0.803301 5.369073 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041278" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="8.880897 3.945506 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025483" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="8.880897 3.945506 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025483" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="6.816578 9.110245 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040012" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="6.816578 9.110245 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040012" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="2.542943 5.949235 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044515" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="2.542943 5.949235 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044515" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="7.601518 1.920201 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063509" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="7.601518 1.920201 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063509" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="2.636045 4.118421 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028357" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="2.636045 4.118421 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028357" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="7.451613 4.971746 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02991" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="7.451613 4.971746 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02991" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="3.567108 1.348767 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031926" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="3.567108 1.348767 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031926" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="3.54552 5.745822 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028431" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="3.54552 5.745822 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028431" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="1.465684 8.929205 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="1.465684 8.929205 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058" length="0.5"/></geometry></collision>
  </link>
</robot>
