<?xml version="1.0"?>
<!-- scenebench scene dev-049 (clutter-v0, seed 10049, hash a6f7922e55db8189) -->
<robot name="scene_dev-049">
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
    <visual name="box_004"><origin xyz="5.393376 6.098169 0.25" rpy="0 0 0"/><geometry><box size="0.738562 0.598557 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.393376 6.098169 0.25" rpy="0 0 0"/><geometry><box size="0.738562 0.598557 0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="5.910197 2.829941 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.261702" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="5.910197 2.829941 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.261702" length="0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="3.463843 5.487167 0.25" rpy="0 0 0"/><geometry><box size="0.692226 0.936736 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="3.463843 5.487167 0.25" rpy="0 0 0"/><geometry><box size="0.692226 0.936736 0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="4.937319 3.16072 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.239137" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="4.937319 3.16072 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.239137" length="0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="1.324637 4.815192 0.25" rpy="0 0 0"/><geometry><box size="0.466708 0.669996 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="1.324637 4.815192 0.25" rpy="0 0 0"/><geometry><box size="0.466708 0.669996 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="6.415249 7.015175 0.25" rpy="0 0 1.302683"/><geometry><box size="0.456408 0.874428 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="6.415249 7.015175 0.25" rpy="0 0 1.302683"/><geometry><box size="0.456408 0.874428 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="1.785273 2.832409 0.25" rpy="0 0 1.3986"/><geometry><box size="0.479717 0.63122 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="1.785273 2.832409 0.25" rpy="0 0 1.3986"/><geometry><box size="0.479717 0.63122 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="1.401377 1.528452 0.25" rpy="0 0 0"/><geometry><box size="0.970729 0.824388 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="1.401377 1.528452 0.25" rpy="0 0 0"/><geometry><box size="0.970729 0.824388 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="1.638908 7.662468 0.25" rpy="0 0 2.347608"/><geometry><box size="0.389457 0.829787 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="1.638908 7.662468 0.25" rpy="0 0 2.347608"/><geometry><box size="0.389457 0.829787 0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="6.468321 5.316103 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.235499" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="6.468321 5.316103 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.235499" length="0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="3.614578 8.476214 0.25" rpy="0 0 0"/><geometry><box size="0.606274 0.582699 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="3.614578 8.476214 0.25" rpy="0 0 0"/><geometry><box size="0.606274 0.582699 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="8.549323 6.547462 0.25" rpy="0 0 0"/><geometry><box size="0.328824 0.737474 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="8.549323 6.547462 0.25" rpy="0 0 0"/><geometry><box size="0.328824 0.737474 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="6.887534 8.202667 0.25" rpy="0 0 0"/><geometry><box size="0.673791 0.478884 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="6.887534 8.202667 0.25" rpy="0 0 0"/><geometry><box size="0.673791 0.478884 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="5.418049 8.765091 0.25" rpy="0 0 0"/><geometry><box size="0.967944 0.874285 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="5.418049 8.765091 0.25" rpy="0 0 0"/><geometry><box size="0.967944 0.874285 0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="6.884361 3.808587 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.176556" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="6.884361 3.808587 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.176556" length="0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="5.189015 4.316913 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.394496" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="5.189015 4.316913 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.394496" length="0.5"/></geometry></collision>
  </link>
</robot>
