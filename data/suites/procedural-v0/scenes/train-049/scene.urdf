<?xml version="1.0"?>
<!-- scenebench scene train-049 (clutter-v0, seed 49, hash 518a3929f0a658eb) -->
<robot name="scene_train-049">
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
    <visual name="cylinder_004"><origin xyz="3.655971 5.913529 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.305925" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_004"><origin xyz="3.655971 5.913529 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.305925" length="0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="8.847897 6.235554 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.329665" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="8.847897 6.235554 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.329665" length="0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="7.604317 5.211691 0.25" rpy="0 0 0"/><geometry><box size="0.733949 0.59706 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="7.604317 5.211691 0.25" rpy="0 0 0"/><geometry><box size="0.733949 0.59706 0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="6.802147 2.925352 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.398833" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="6.802147 2.925352 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.398833" length="0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="2.102455 5.513243 0.25" rpy="0 0 0"/><geometry><box size="0.590751 0.404699 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="2.102455 5.513243 0.25" rpy="0 0 0"/><geometry><box size="0.590751 0.404699 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.766169 2.937151 0.25" rpy="0 0 0"/><geometry><box size="0.386699 0.945699 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.766169 2.937151 0.25" rpy="0 0 0"/><geometry><box size="0.386699 0.945699 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="0.959648 6.002237 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.209535" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="0.959648 6.002237 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.209535" length="0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="2.884197 1.359612 0.25" rpy="0 0 0"/><geometry><box size="0.418868 0.678879 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="2.884197 1.359612 0.25" rpy="0 0 0"/><geometry><box size="0.418868 0.678879 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="7.541365 8.147278 0.25" rpy="0 0 0"/><geometry><box size="0.830139 0.406386 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="7.541365 8.147278 0.25" rpy="0 0 0"/><geometry><box size="0.830139 0.406386 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="5.224632 2.710202 0.25" rpy="0 0 1.607972"/><geometry><box size="0.773868 0.768954 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="5.224632 2.710202 0.25" rpy="0 0 1.607972"/><geometry><box size="0.773868 0.768954 0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="2.182892 3.683668 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.256583" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="2.182892 3.683668 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.256583" length="0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="3.198164 8.732116 0.25" rpy="0 0 1.929637"/><geometry><box size="0.425162 0.53151 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="3.198164 8.732116 0.25" rpy="0 0 1.929637"/><geometry><box size="0.425162 0.53151 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="4.80059 6.9617 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.207265" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="4.80059 6.9617 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.207265" length="0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="1.270625 7.032211 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.214899" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="1.270625 7.032211 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.214899" length="0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="6.043859 4.022469 0.25" rpy="0 0 0"/><geometry><box size="0.499567 0.45253 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="6.043859 4.022469 0.25" rpy="0 0 0"/><geometry><box size="0.499567 0.45253 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="6.445052 1.411743 0.25" rpy="0 0 0"/><geometry><box size="0.934803 0.856171 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="6.445052 1.411743 0.25" rpy="0 0 0"/><geometry><box size="0.934803 0.856171 0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="4.017819 3.892134 0.25" rpy="0 0 0"/><geometry><box size="0.806802 0.553552 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="4.017819 3.892134 0.25" rpy="0 0 0"/><geometry><box size="0.806802 0.553552 0.5"/></geometry></collision>
    <visual name="cylinder_021"><origin xyz="3.120828 2.977041 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.301407" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_021"><origin xyz="3.120828 2.977041 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.301407" length="0.5"/></geometry></collision>
  </link>
</robot>
