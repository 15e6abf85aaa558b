<?xml version="1.0"?>
<!-- scenebench scene train-131 (rooms-v0, seed 131, hash b9489567b79a2d66) -->
<robot name="scene_train-131">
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
    <visual name="wall_004"><origin xyz="5.215301 1.197777 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.195555 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="5.215301 1.197777 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.195555 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="5.215301 4.172122 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.953134 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="5.215301 4.172122 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.953134 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="5.215301 5.505885 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.714392 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="5.215301 5.505885 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.714392 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="5.215301 8.33154 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.13692 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="5.215301 8.33154 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.13692 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="0.356024 5.148689 0.25" rpy="0 0 0"/><geometry><box size="0.512048 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="0.356024 5.148689 0.25" rpy="0 0 0"/><geometry><box size="0.512048 0.1 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.363675 5.148689 0.25" rpy="0 0 0"/><geometry><box size="3.703253 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.363675 5.148689 0.25" rpy="0 0 0"/><geometry><box size="3.703253 0.1 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="6.983192 5.148689 0.25" rpy="0 0 0"/><geometry><box size="3.535781 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="6.983192 5.148689 0.25" rpy="0 0 0"/><geometry><box size="3.535781 0.1 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="9.775541 5.148689 0.25" rpy="0 0 0"/><geometry><box size="0.248918 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="9.775541 5.148689 0.25" rpy="0 0 0"/><geometry><box size="0.248918 0.1 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="6.321273 8.734504 0.25" rpy="0 0 0"/><geometry><box size="0.835504 0.646533 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="6.321273 8.734504 0.25" rpy="0 0 0"/><geometry><box size="0.835504 0.646533 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="7.164194 1.369836 0.25" rpy="0 0 0"/><geometry><box size="0.771829 0.718701 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="7.164194 1.369836 0.25" rpy="0 0 0"/><geometry><box size="0.771829 0.718701 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="8.272041 3.601538 0.25" rpy="0 0 0"/><geometry><box size="0.681945 0.772712 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="8.272041 3.601538 0.25" rpy="0 0 0"/><geometry><box size="0.681945 0.772712 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="7.754397 7.921946 0.25" rpy="0 0 0"/><geometry><box size="0.78868 0.673678 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="7.754397 7.921946 0.25" rpy="0 0 0"/><geometry><box size="0.78868 0.673678 0.5"/></geometry></collision>
  </link>
</robot>
