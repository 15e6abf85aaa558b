<?xml version="1.0"?>
<!-- scenebench scene train-184 (open-v0, seed 184, hash 89eedc53bcba6ce7) -->
<robot name="scene_train-184">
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
    <visual name="box_004"><origin xyz="7.133786 7.963164 0.25" rpy="0 0 2.764651"/><geometry><box size="0.312447 0.70856 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="7.133786 7.963164 0.25" rpy="0 0 2.764651"/><geometry><box size="0.312447 0.70856 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.392497 7.048674 0.25" rpy="0 0 1.231791"/><geometry><box size="0.466126 0.574065 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.392497 7.048674 0.25" rpy="0 0 1.231791"/><geometry><box size="0.466126 0.574065 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.066628 2.943722 0.25" rpy="0 0 0.029434"/><geometry><box size="0.760705 0.735667 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.066628 2.943722 0.25" rpy="0 0 0.029434"/><geometry><box size="0.760705 0.735667 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="4.073124 5.529179 0.25" rpy="0 0 2.566698"/><geometry><box size="0.517915 0.922224 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="4.073124 5.529179 0.25" rpy="0 0 2.566698"/><geometry><box size="0.517915 0.922224 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="8.17174 3.476678 0.25" rpy="0 0 2.132222"/><geometry><box size="0.332588 0.760399 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="8.17174 3.476678 0.25" rpy="0 0 2.132222"/><geometry><box size="0.332588 0.760399 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="4.393097 3.264839 0.25" rpy="0 0 2.318383"/><geometry><box size="0.506562 0.795441 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="4.393097 3.264839 0.25" rpy="0 0 2.318383"/><geometry><box size="0.506562 0.795441 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="6.347291 3.808869 0.25" rpy="0 0 1.089881"/><geometry><box size="0.411807 0.364608 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="6.347291 3.808869 0.25" rpy="0 0 1.089881"/><geometry><box size="0.411807 0.364608 0.5"/></geometry></collision>
  </link>
</robot>
