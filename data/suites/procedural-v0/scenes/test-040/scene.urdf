<?xml version="1.0"?>
<!-- scenebench scene test-040 (open-v0, seed 20040, hash 1886123405948dc2) -->
<robot name="scene_test-040">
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
    <visual name="box_004"><origin xyz="7.501539 2.664599 0.25" rpy="0 0 0.148961"/><geometry><box size="0.902796 0.636997 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="7.501539 2.664599 0.25" rpy="0 0 0.148961"/><geometry><box size="0.902796 0.636997 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.391111 3.314843 0.25" rpy="0 0 0.177577"/><geometry><box size="0.529739 0.737907 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.391111 3.314843 0.25" rpy="0 0 0.177577"/><geometry><box size="0.529739 0.737907 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="5.786573 5.442458 0.25" rpy="0 0 2.46888"/><geometry><box size="0.877416 0.834054 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="5.786573 5.442458 0.25" rpy="0 0 2.46888"/><geometry><box size="0.877416 0.834054 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="6.624158 7.827248 0.25" rpy="0 0 1.884055"/><geometry><box size="0.357745 0.721334 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="6.624158 7.827248 0.25" rpy="0 0 1.884055"/><geometry><box size="0.357745 0.721334 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.823692 2.646268 0.25" rpy="0 0 1.50018"/><geometry><box size="0.660312 0.565714 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.823692 2.646268 0.25" rpy="0 0 1.50018"/><geometry><box size="0.660312 0.565714 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="3.847311 7.41258 0.25" rpy="0 0 2.511201"/><geometry><box size="0.330561 0.394219 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="3.847311 7.41258 0.25" rpy="0 0 2.511201"/><geometry><box size="0.330561 0.394219 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="3.753393 5.531072 0.25" rpy="0 0 2.233639"/><geometry><box size="0.714715 0.347005 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="3.753393 5.531072 0.25" rpy="0 0 2.233639"/><geometry><box size="0.714715 0.347005 0.5"/></geometry></collision>
  </link>
</robot>
