<?xml version="1.0"?>
<!-- scenebench scene test-025 (clutter-v0, seed 20025, hash 4f970cc5d3d4d944) -->
<robot name="scene_test-025">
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
    <visual name="box_004"><origin xyz="4.677885 1.292569 0.25" rpy="0 0 2.044179"/><geometry><box size="0.612851 0.357007 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="4.677885 1.292569 0.25" rpy="0 0 2.044179"/><geometry><box size="0.612851 0.357007 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="6.63777 6.559927 0.25" rpy="0 0 2.05929"/><geometry><box size="0.986896 0.897643 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="6.63777 6.559927 0.25" rpy="0 0 2.05929"/><geometry><box size="0.986896 0.897643 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="8.16321 1.46291 0.25" rpy="0 0 0"/><geometry><box size="0.532649 0.341387 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="8.16321 1.46291 0.25" rpy="0 0 0"/><geometry><box size="0.532649 0.341387 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="8.692486 7.919176 0.25" rpy="0 0 0.406878"/><geometry><box size="0.39616 0.982881 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="8.692486 7.919176 0.25" rpy="0 0 0.406878"/><geometry><box size="0.39616 0.982881 0.5"/></geometry></collision>
    <visual name="cylinder_008"><origin xyz="2.571239 5.831186 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.333893" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_008"><origin xyz="2.571239 5.831186 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.333893" length="0.5"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="3.197519 1.643806 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.168973" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="3.197519 1.643806 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.168973" length="0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="4.286413 3.026939 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.245066" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="4.286413 3.026939 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.245066" length="0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="5.674842 7.902071 0.25" rpy="0 0 0"/><geometry><box size="0.8646 0.75822 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="5.674842 7.902071 0.25" rpy="0 0 0"/><geometry><box size="0.8646 0.75822 0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="7.207226 3.869316 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.369387" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="7.207226 3.869316 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.369387" length="0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="3.076289 9.13096 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.194648" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="3.076289 9.13096 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.194648" length="0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="7.324791 4.961504 0.25" rpy="0 0 0"/><geometry><box size="0.653288 0.326521 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="7.324791 4.961504 0.25" rpy="0 0 0"/><geometry><box size="0.653288 0.326521 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="0.979388 5.239692 0.25" rpy="0 0 0"/><geometry><box size="0.574215 0.751617 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="0.979388 5.239692 0.25" rpy="0 0 0"/><geometry><box size="0.574215 0.751617 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="4.871216 5.993224 0.25" rpy="0 0 0"/><geometry><box size="0.717461 0.661345 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="4.871216 5.993224 0.25" rpy="0 0 0"/><geometry><box size="0.717461 0.661345 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="5.787847 2.485449 0.25" rpy="0 0 0"/><geometry><box size="0.863436 0.401724 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="5.787847 2.485449 0.25" rpy="0 0 0"/><geometry><box size="0.863436 0.401724 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="2.162813 4.34695 0.25" rpy="0 0 1.745785"/><geometry><box size="0.689613 0.358083 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="2.162813 4.34695 0.25" rpy="0 0 1.745785"/><geometry><box size="0.689613 0.358083 0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="1.208566 0.998753 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.370487" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="1.208566 0.998753 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.370487" length="0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="1.179783 2.504922 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.244898" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="1.179783 2.504922 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.244898" length="0.5"/></geometry></collision>
  </link>
</robot>
