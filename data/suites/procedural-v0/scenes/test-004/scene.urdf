<?xml version="1.0"?>
<!-- scenebench scene test-004 (corridors-v0, seed 20004, hash 0ecf6cd126a8952e) -->
<robot name="scene_test-004">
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
    <visual name="box_004"><origin xyz="2.065397 5.781968 0.25" rpy="0 0 0"/><geometry><box size="2.06956 0.859749 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.065397 5.781968 0.25" rpy="0 0 0"/><geometry><box size="2.06956 0.859749 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.065397 8.047315 0.25" rpy="0 0 0"/><geometry><box size="2.06956 1.859704 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.065397 8.047315 0.25" rpy="0 0 0"/><geometry><box size="2.06956 1.859704 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="5.293166 1.876973 0.25" rpy="0 0 0"/><geometry><box size="2.52958 1.912353 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="5.293166 1.876973 0.25" rpy="0 0 0"/><geometry><box size="2.52958 1.912353 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="5.293166 4.722064 0.25" rpy="0 0 0"/><geometry><box size="2.52958 2.046378 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="5.293166 4.722064 0.25" rpy="0 0 0"/><geometry><box size="2.52958 2.046378 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="5.293166 7.738267 0.25" rpy="0 0 0"/><geometry><box size="2.52958 2.32392 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="5.293166 7.738267 0.25" rpy="0 0 0"/><geometry><box size="2.52958 2.32392 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.168225 5.514711 0.25" rpy="0 0 0"/><geometry><box size="1.613827 3.796318 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.168225 5.514711 0.25" rpy="0 0 0"/><geometry><box size="1.613827 3.796318 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.168225 8.655285 0.25" rpy="0 0 0"/><geometry><box size="1.613827 0.75176 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.168225 8.655285 0.25" rpy="0 0 0"/><geometry><box size="1.613827 0.75176 0.5"/></geometry></collision>
  </link>
</robot>
