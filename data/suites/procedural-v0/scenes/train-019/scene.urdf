<?xml version="1.0"?>
<!-- scenebench scene train-019 (rooms-v0, seed 19, hash 0ec2409dddba1ba7) -->
<robot name="scene_train-019">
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
    <visual name="wall_004"><origin xyz="3.288638 0.502013 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.804025 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.288638 0.502013 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.804025 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="3.288638 2.374542 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.541034 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="3.288638 2.374542 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.541034 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="3.288638 3.947847 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.605576 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="3.288638 3.947847 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.605576 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="3.288638 5.826408 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.751546 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="3.288638 5.826408 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.751546 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="3.288638 7.316585 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.228807 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="3.288638 7.316585 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.228807 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.288638 9.515494 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.769012 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.288638 9.515494 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.769012 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="7.050685 0.723902 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.247803 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="7.050685 0.723902 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.247803 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="7.050685 2.596431 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.097256 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="7.050685 2.596431 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.097256 0.5"/></geometry></collision>
    <visual name="wall_012"><origin xyz="7.050685 3.550043 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.809967 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_012"><origin xyz="7.050685 3.550043 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.809967 0.5"/></geometry></collision>
    <visual name="wall_013"><origin xyz="7.050685 5.428604 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.547155 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_013"><origin xyz="7.050685 5.428604 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.547155 0.5"/></geometry></collision>
    <visual name="wall_014"><origin xyz="7.050685 7.492436 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.580511 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_014"><origin xyz="7.050685 7.492436 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.580511 0.5"/></geometry></collision>
    <visual name="wall_015"><origin xyz="7.050685 9.691346 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.417308 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_015"><origin xyz="7.050685 9.691346 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.417308 0.5"/></geometry></collision>
    <visual name="wall_016"><origin xyz="1.169207 3.145059 0.25" rpy="0 0 0"/><geometry><box size="2.138414 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_016"><origin xyz="1.169207 3.145059 0.25" rpy="0 0 0"/><geometry><box size="2.138414 0.1 0.5"/></geometry></collision>
    <visual name="wall_017"><origin xyz="3.113526 3.145059 0.25" rpy="0 0 0"/><geometry><box size="0.350224 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_017"><origin xyz="3.113526 3.145059 0.25" rpy="0 0 0"/><geometry><box size="0.350224 0.1 0.5"/></geometry></collision>
    <visual name="wall_018"><origin xyz="3.969658 3.145059 0.25" rpy="0 0 0"/><geometry><box size="1.36204 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_018"><origin xyz="3.969658 3.145059 0.25" rpy="0 0 0"/><geometry><box size="1.36204 0.1 0.5"/></geometry></collision>
    <visual name="wall_019"><origin xyz="6.200681 3.145059 0.25" rpy="0 0 0"/><geometry><box size="1.700008 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_019"><origin xyz="6.200681 3.145059 0.25" rpy="0 0 0"/><geometry><box size="1.700008 0.1 0.5"/></geometry></collision>
    <visual name="wall_020"><origin xyz="7.509026 3.145059 0.25" rpy="0 0 0"/><geometry><box size="0.916681 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_020"><origin xyz="7.509026 3.145059 0.25" rpy="0 0 0"/><geometry><box size="0.916681 0.1 0.5"/></geometry></collision>
    <visual name="wall_021"><origin xyz="9.283683 3.145059 0.25" rpy="0 0 0"/><geometry><box size="1.232633 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_021"><origin xyz="9.283683 3.145059 0.25" rpy="0 0 0"/><geometry><box size="1.232633 0.1 0.5"/></geometry></collision>
    <visual name="wall_022"><origin xyz="0.840424 6.202181 0.25" rpy="0 0 0"/><geometry><box size="1.480847 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_022"><origin xyz="0.840424 6.202181 0.25" rpy="0 0 0"/><geometry><box size="1.480847 0.1 0.5"/></geometry></collision>
    <visual name="wall_023"><origin xyz="2.784743 6.202181 0.25" rpy="0 0 0"/><geometry><box size="1.007791 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_023"><origin xyz="2.784743 6.202181 0.25" rpy="0 0 0"/><geometry><box size="1.007791 0.1 0.5"/></geometry></collision>
    <visual name="wall_024"><origin xyz="4.338474 6.202181 0.25" rpy="0 0 0"/><geometry><box size="2.099672 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_024"><origin xyz="4.338474 6.202181 0.25" rpy="0 0 0"/><geometry><box size="2.099672 0.1 0.5"/></geometry></collision>
    <visual name="wall_025"><origin xyz="6.569497 6.202181 0.25" rpy="0 0 0"/><geometry><box size="0.962376 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_025"><origin xyz="6.569497 6.202181 0.25" rpy="0 0 0"/><geometry><box size="0.962376 0.1 0.5"/></geometry></collision>
    <visual name="wall_026"><origin xyz="7.693076 6.202181 0.25" rpy="0 0 0"/><geometry><box size="1.284781 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_026"><origin xyz="7.693076 6.202181 0.25" rpy="0 0 0"/><geometry><box size="1.284781 0.1 0.5"/></geometry></collision>
    <visual name="wall_027"><origin xyz="9.467733 6.202181 0.25" rpy="0 0 0"/><geometry><box size="0.864533 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_027"><origin xyz="9.467733 6.202181 0.25" rpy="0 0 0"/><geometry><box size="0.864533 0.1 0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="5.426063 1.187905 0.25" rpy="0 0 0"/><geometry><box size="0.521027 0.688209 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="5.426063 1.187905 0.25" rpy="0 0 0"/><geometry><box size="0.521027 0.688209 0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="8.449758 4.319096 0.25" rpy="0 0 0"/><geometry><box size="0.572362 0.809878 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="8.449758 4.319096 0.25" rpy="0 0 0"/><geometry><box size="0.572362 0.809878 0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="1.495694 7.170831 0.25" rpy="0 0 0"/><geometry><box size="0.337651 0.796471 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="1.495694 7.170831 0.25" rpy="0 0 0"/><geometry><box size="0.337651 0.796471 0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="8.372181 2.137001 0.25" rpy="0 0 0"/><geometry><box size="0.870418 0.662459 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="8.372181 2.137001 0.25" rpy="0 0 0"/><geometry><box size="0.870418 0.662459 0.5"/></geometry></collision>
  </link>
</robot>
