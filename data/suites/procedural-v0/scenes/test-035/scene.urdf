<?xml version="1.0"?>
<!-- scenebench scene test-035 (rooms-v0, seed 20035, hash 4a6942bac4d54ca3) -->
<robot name="scene_test-035">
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
    <visual name="wall_004"><origin xyz="5.202969 0.280928 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.361856 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="5.202969 0.280928 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.361856 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="5.202969 3.012336 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.300959 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="5.202969 3.012336 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.300959 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="5.202969 5.000692 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.675753 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="5.202969 5.000692 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.675753 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="5.202969 8.069284 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.661432 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="5.202969 8.069284 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.661432 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="0.997869 4.662815 0.25" rpy="0 0 0"/><geometry><box size="1.795739 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="0.997869 4.662815 0.25" rpy="0 0 0"/><geometry><box size="1.795739 0.1 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.999354 4.662815 0.25" rpy="0 0 0"/><geometry><box size="2.40723 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.999354 4.662815 0.25" rpy="0 0 0"/><geometry><box size="2.40723 0.1 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="6.174684 4.662815 0.25" rpy="0 0 0"/><geometry><box size="1.94343 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="6.174684 4.662815 0.25" rpy="0 0 0"/><geometry><box size="1.94343 0.1 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="8.973199 4.662815 0.25" rpy="0 0 0"/><geometry><box size="1.853601 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="8.973199 4.662815 0.25" rpy="0 0 0"/><geometry><box size="1.853601 0.1 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="3.226737 3.050986 0.25" rpy="0 0 0"/><geometry><box size="0.495641 0.795236 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="3.226737 3.050986 0.25" rpy="0 0 0"/><geometry><box size="0.495641 0.795236 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="8.75841 0.891533 0.25" rpy="0 0 0"/><geometry><box size="0.760635 0.478515 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="8.75841 0.891533 0.25" rpy="0 0 0"/><geometry><box size="0.760635 0.478515 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="2.825741 5.800738 0.25" rpy="0 0 0"/><geometry><box size="0.803163 0.379913 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="2.825741 5.800738 0.25" rpy="0 0 0"/><geometry><box size="0.803163 0.379913 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="1.282557 7.425015 0.25" rpy="0 0 0"/><geometry><box size="0.344104 0.723986 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="1.282557 7.425015 0.25" rpy="0 0 0"/><geometry><box size="0.344104 0.723986 0.5"/></geometry></collision>
  </link>
</robot>
