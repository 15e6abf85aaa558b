<?xml version="1.0"?>
<!-- scenebench scene test-016 (open-v0, seed 20016, hash a6106ff25f419f17) -->
<robot name="scene_test-016">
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
    <visual name="box_004"><origin xyz="5.796239 7.952548 0.25" rpy="0 0 0.637936"/><geometry><box size="0.770464 0.978478 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.796239 7.952548 0.25" rpy="0 0 0.637936"/><geometry><box size="0.770464 0.978478 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="7.023306 1.955219 0.25" rpy="0 0 0.546976"/><geometry><box size="0.497218 0.796687 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="7.023306 1.955219 0.25" rpy="0 0 0.546976"/><geometry><box size="0.497218 0.796687 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.632826 1.501376 0.25" rpy="0 0 3.064814"/><geometry><box size="0.614756 0.438794 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.632826 1.501376 0.25" rpy="0 0 3.064814"/><geometry><box size="0.614756 0.438794 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="5.727452 5.566483 0.25" rpy="0 0 3.122949"/><geometry><box size="0.814461 0.63981 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="5.727452 5.566483 0.25" rpy="0 0 3.122949"/><geometry><box size="0.814461 0.63981 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="3.728408 4.617428 0.25" rpy="0 0 2.877805"/><geometry><box size="0.621806 0.445751 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="3.728408 4.617428 0.25" rpy="0 0 2.877805"/><geometry><box size="0.621806 0.445751 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="1.456977 3.373961 0.25" rpy="0 0 2.029521"/><geometry><box size="0.395185 0.377817 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="1.456977 3.373961 0.25" rpy="0 0 2.029521"/><geometry><box size="0.395185 0.377817 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="7.82651 5.752944 0.25" rpy="0 0 2.002931"/><geometry><box size="0.595035 0.531262 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="7.82651 5.752944 0.25" rpy="0 0 2.002931"/><geometry><box size="0.595035 0.531262 0.5"/></geometry></collision>
  </link>
</robot>
