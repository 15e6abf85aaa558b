<?xml version="1.0"?>
<!-- scenebench scene train-169 (clutter-v0, seed 169, hash 0ea7742f40e9f281) -->
<robot name="scene_train-169">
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
    <visual name="box_004"><origin xyz="4.769702 7.570444 0.25" rpy="0 0 0"/><geometry><box size="0.440005 0.442941 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="4.769702 7.570444 0.25" rpy="0 0 0"/><geometry><box size="0.440005 0.442941 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="7.771942 7.108704 0.25" rpy="0 0 2.860575"/><geometry><box size="0.520444 0.663218 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="7.771942 7.108704 0.25" rpy="0 0 2.860575"/><geometry><box size="0.520444 0.663218 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="4.145137 2.986522 0.25" rpy="0 0 0"/><geometry><box size="0.984661 0.367209 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="4.145137 2.986522 0.25" rpy="0 0 0"/><geometry><box size="0.984661 0.367209 0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="3.616663 8.814143 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.227261" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="3.616663 8.814143 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.227261" length="0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="8.117054 2.205679 0.25" rpy="0 0 0"/><geometry><box size="0.46477 0.435218 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="8.117054 2.205679 0.25" rpy="0 0 0"/><geometry><box size="0.46477 0.435218 0.5"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="7.551052 8.842089 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.24392" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="7.551052 8.842089 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.24392" length="0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="3.823591 4.237993 0.25" rpy="0 0 0"/><geometry><box size="0.443317 0.864251 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="3.823591 4.237993 0.25" rpy="0 0 0"/><geometry><box size="0.443317 0.864251 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="5.168167 6.419728 0.25" rpy="0 0 0"/><geometry><box size="0.907797 0.743542 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="5.168167 6.419728 0.25" rpy="0 0 0"/><geometry><box size="0.907797 0.743542 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="4.285134 1.233336 0.25" rpy="0 0 0"/><geometry><box size="0.796627 0.855195 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="4.285134 1.233336 0.25" rpy="0 0 0"/><geometry><box size="0.796627 0.855195 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="5.58404 2.57995 0.25" rpy="0 0 0"/><geometry><box size="0.343799 0.779997 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="5.58404 2.57995 0.25" rpy="0 0 0"/><geometry><box size="0.343799 0.779997 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="5.47304 9.054927 0.25" rpy="0 0 0"/><geometry><box size="0.999973 0.331713 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="5.47304 9.054927 0.25" rpy="0 0 0"/><geometry><box size="0.999973 0.331713 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="1.603761 6.410699 0.25" rpy="0 0 2.875018"/><geometry><box size="0.835411 0.555755 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="1.603761 6.410699 0.25" rpy="0 0 2.875018"/><geometry><box size="0.835411 0.555755 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="2.225233 3.615159 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.152025" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="2.225233 3.615159 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.152025" length="0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="2.826306 1.267376 0.25" rpy="0 0 0"/><geometry><box size="0.644783 0.519175 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="2.826306 1.267376 0.25" rpy="0 0 0"/><geometry><box size="0.644783 0.519175 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="2.525051 4.762477 0.25" rpy="0 0 0"/><geometry><box size="0.816465 0.845757 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="2.525051 4.762477 0.25" rpy="0 0 0"/><geometry><box size="0.816465 0.845757 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="8.162161 5.692894 0.25" rpy="0 0 0"/><geometry><box size="0.597647 0.493537 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="8.162161 5.692894 0.25" rpy="0 0 0"/><geometry><box size="0.597647 0.493537 0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="1.295923 8.986452 0.25" rpy="0 0 0"/><geometry><box size="0.537121 0.667678 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="1.295923 8.986452 0.25" rpy="0 0 0"/><geometry><box size="0.537121 0.667678 0.5"/></geometry></collision>
  </link>
</robot>
