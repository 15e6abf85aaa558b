<?xml version="1.0"?>
<!-- scenebench scene i (rooms-v0, seed 1208, hash bf1770c8d16e6fb3) -->
<robot name="scene_i">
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
    <visual name="wall_004"><origin xyz="3.347501 2.251198 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.302395 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.347501 2.251198 0.25" rpy="0 0 0"/><geometry><box size="0.1 4.302395 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="3.347501 5.492142 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.379494 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="3.347501 5.492142 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.379494 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="3.347501 7.208224 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.052668 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="3.347501 7.208224 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.052668 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="3.347501 9.767279 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.265443 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="3.347501 9.767279 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.265443 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="6.875076 1.208766 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.217532 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="6.875076 1.208766 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.217532 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="6.875076 4.449711 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.464358 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="6.875076 4.449711 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.464358 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="6.875076 6.101002 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.838224 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="6.875076 6.101002 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.838224 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="6.875076 8.660057 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.479887 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="6.875076 8.660057 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.479887 0.5"/></geometry></collision>
    <visual name="wall_012"><origin xyz="0.517409 5.68189 0.25" rpy="0 0 0"/><geometry><box size="0.834818 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_012"><origin xyz="0.517409 5.68189 0.25" rpy="0 0 0"/><geometry><box size="0.834818 0.1 0.5"/></geometry></collision>
    <visual name="wall_013"><origin xyz="2.59116 5.68189 0.25" rpy="0 0 0"/><geometry><box size="1.512684 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_013"><origin xyz="2.59116 5.68189 0.25" rpy="0 0 0"/><geometry><box size="1.512684 0.1 0.5"/></geometry></collision>
    <visual name="wall_014"><origin xyz="3.475015 5.68189 0.25" rpy="0 0 0"/><geometry><box size="0.255026 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_014"><origin xyz="3.475015 5.68189 0.25" rpy="0 0 0"/><geometry><box size="0.255026 0.1 0.5"/></geometry></collision>
    <visual name="wall_015"><origin xyz="5.688802 5.68189 0.25" rpy="0 0 0"/><geometry><box size="2.372548 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_015"><origin xyz="5.688802 5.68189 0.25" rpy="0 0 0"/><geometry><box size="2.372548 0.1 0.5"/></geometry></collision>
    <visual name="wall_016"><origin xyz="7.294708 5.68189 0.25" rpy="0 0 0"/><geometry><box size="0.839265 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_016"><origin xyz="7.294708 5.68189 0.25" rpy="0 0 0"/><geometry><box size="0.839265 0.1 0.5"/></geometry></collision>
    <visual name="wall_017"><origin xyz="9.25717 5.68189 0.25" rpy="0 0 0"/><geometry><box size="1.285659 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_017"><origin xyz="9.25717 5.68189 0.25" rpy="0 0 0"/><geometry><box size="1.285659 0.1 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="1.065957 2.972802 0.25" rpy="0 0 0"/><geometry><box size="0.799918 0.319971 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="1.065957 2.972802 0.25" rpy="0 0 0"/><geometry><box size="0.799918 0.319971 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="8.182222 2.979027 0.25" rpy="0 0 0"/><geometry><box size="0.617433 0.381282 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="8.182222 2.979027 0.25" rpy="0 0 0"/><geometry><box size="0.617433 0.381282 0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="4.886216 1.533048 0.25" rpy="0 0 0"/><geometry><box size="0.742029 0.503392 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="4.886216 1.533048 0.25" rpy="0 0 0"/><geometry><box size="0.742029 0.503392 0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="1.395678 8.389277 0.25" rpy="0 0 0"/><geometry><box size="0.734949 0.522529 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="1.395678 8.389277 0.25" rpy="0 0 0"/><geometry><box size="0.734949 0.522529 0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="4.544078 3.760146 0.25" rpy="0 0 0"/><geometry><box size="0.774164 0.879792 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="4.544078 3.760146 0.25" rpy="0 0 0"/><geometry><box size="0.774164 0.879792 0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="2.294742 7.121707 0.25" rpy="0 0 0"/><geometry><box size="0.34912 0.355682 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="2.294742 7.121707 0.25" rpy="0 0 0"/><geometry><box size="0.34912 0.355682 0.5"/></geometry></collision>
  </link>
</robot>
