<?xml version="1.0"?>
<!-- scenebench scene train-068 (corridors-v0, seed 68, hash 7213ee5b0e053f7d) -->
<robot name="scene_train-068">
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
    <visual name="box_004"><origin xyz="1.553825 1.621615 0.25" rpy="0 0 0"/><geometry><box size="1.910777 2.142696 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.553825 1.621615 0.25" rpy="0 0 0"/><geometry><box size="1.910777 2.142696 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.553825 4.474812 0.25" rpy="0 0 0"/><geometry><box size="1.910777 2.579422 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.553825 4.474812 0.25" rpy="0 0 0"/><geometry><box size="1.910777 2.579422 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.553825 7.118171 0.25" rpy="0 0 0"/><geometry><box size="1.910777 1.692923 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.553825 7.118171 0.25" rpy="0 0 0"/><geometry><box size="1.910777 1.692923 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="1.553825 8.918586 0.25" rpy="0 0 0"/><geometry><box size="1.910777 0.878881 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="1.553825 8.918586 0.25" rpy="0 0 0"/><geometry><box size="1.910777 0.878881 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="3.802849 1.34343 0.25" rpy="0 0 0"/><geometry><box size="1.517605 1.415674 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="3.802849 1.34343 0.25" rpy="0 0 0"/><geometry><box size="1.517605 1.415674 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="3.802849 3.842125 0.25" rpy="0 0 0"/><geometry><box size="1.517605 2.522451 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="3.802849 3.842125 0.25" rpy="0 0 0"/><geometry><box size="1.517605 2.522451 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="3.802849 6.574144 0.25" rpy="0 0 0"/><geometry><box size="1.517605 1.890502 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="3.802849 6.574144 0.25" rpy="0 0 0"/><geometry><box size="1.517605 1.890502 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="3.802849 8.694472 0.25" rpy="0 0 0"/><geometry><box size="1.517605 1.409215 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="3.802849 8.694472 0.25" rpy="0 0 0"/><geometry><box size="1.517605 1.409215 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="6.050118 1.455153 0.25" rpy="0 0 0"/><geometry><box size="1.942227 1.634675 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="6.050118 1.455153 0.25" rpy="0 0 0"/><geometry><box size="1.942227 1.634675 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="6.050118 3.787738 0.25" rpy="0 0 0"/><geometry><box size="1.942227 2.01788 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="6.050118 3.787738 0.25" rpy="0 0 0"/><geometry><box size="1.942227 2.01788 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="6.050118 6.428322 0.25" rpy="0 0 0"/><geometry><box size="1.942227 2.163868 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="6.050118 6.428322 0.25" rpy="0 0 0"/><geometry><box size="1.942227 2.163868 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="6.050118 8.67737 0.25" rpy="0 0 0"/><geometry><box size="1.942227 1.373064 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="6.050118 8.67737 0.25" rpy="0 0 0"/><geometry><box size="1.942227 1.373064 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="8.443137 4.258133 0.25" rpy="0 0 0"/><geometry><box size="1.818563 2.978853 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="8.443137 4.258133 0.25" rpy="0 0 0"/><geometry><box size="1.818563 2.978853 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="8.443137 7.344756 0.25" rpy="0 0 0"/><geometry><box size="1.818563 2.165963 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="8.443137 7.344756 0.25" rpy="0 0 0"/><geometry><box size="1.818563 2.165963 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="8.443137 9.187586 0.25" rpy="0 0 0"/><geometry><box size="1.818563 0.487478 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="8.443137 9.187586 0.25" rpy="0 0 0"/><geometry><box size="1.818563 0.487478 0.5"/></geometry></collision>
  </link>
</robot>
