<?xml version="1.0"?>
<!-- scenebench scene train-067 (rooms-v0, seed 67, hash 6d698d9b93582bd7) -->
<robot name="scene_train-067">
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
    <visual name="wall_004"><origin xyz="3.282712 0.851972 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.503943 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.282712 0.851972 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.503943 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="3.282712 2.842158 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.076429 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="3.282712 2.842158 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.076429 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="3.282712 3.901779 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.042814 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="3.282712 3.901779 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.042814 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="3.282712 5.778909 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.311445 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="3.282712 5.778909 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.311445 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="3.282712 6.899246 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.92923 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="3.282712 6.899246 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.92923 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.282712 8.98193 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.836139 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.282712 8.98193 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.836139 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="6.267733 0.587344 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.974688 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="6.267733 0.587344 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.974688 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="6.267733 2.57753 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.605684 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="6.267733 2.57753 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.605684 0.5"/></geometry></collision>
    <visual name="wall_012"><origin xyz="6.267733 3.566864 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.372984 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_012"><origin xyz="6.267733 3.566864 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.372984 0.5"/></geometry></collision>
    <visual name="wall_013"><origin xyz="6.267733 5.443994 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.981275 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_013"><origin xyz="6.267733 5.443994 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.981275 0.5"/></geometry></collision>
    <visual name="wall_014"><origin xyz="6.267733 7.613508 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.357755 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_014"><origin xyz="6.267733 7.613508 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.357755 0.5"/></geometry></collision>
    <visual name="wall_015"><origin xyz="6.267733 9.696193 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.407614 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_015"><origin xyz="6.267733 9.696193 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.407614 0.5"/></geometry></collision>
    <visual name="wall_016"><origin xyz="0.432646 3.380372 0.25" rpy="0 0 0"/><geometry><box size="0.665293 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_016"><origin xyz="0.432646 3.380372 0.25" rpy="0 0 0"/><geometry><box size="0.665293 0.1 0.5"/></geometry></collision>
    <visual name="wall_017"><origin xyz="2.374002 3.380372 0.25" rpy="0 0 0"/><geometry><box size="1.817419 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_017"><origin xyz="2.374002 3.380372 0.25" rpy="0 0 0"/><geometry><box size="1.817419 0.1 0.5"/></geometry></collision>
    <visual name="wall_018"><origin xyz="3.394035 3.380372 0.25" rpy="0 0 0"/><geometry><box size="0.222646 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_018"><origin xyz="3.394035 3.380372 0.25" rpy="0 0 0"/><geometry><box size="0.222646 0.1 0.5"/></geometry></collision>
    <visual name="wall_019"><origin xyz="5.236545 3.380372 0.25" rpy="0 0 0"/><geometry><box size="2.062375 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_019"><origin xyz="5.236545 3.380372 0.25" rpy="0 0 0"/><geometry><box size="2.062375 0.1 0.5"/></geometry></collision>
    <visual name="wall_020"><origin xyz="7.40248 3.380372 0.25" rpy="0 0 0"/><geometry><box size="2.269495 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_020"><origin xyz="7.40248 3.380372 0.25" rpy="0 0 0"/><geometry><box size="2.269495 0.1 0.5"/></geometry></collision>
    <visual name="wall_021"><origin xyz="9.568614 3.380372 0.25" rpy="0 0 0"/><geometry><box size="0.662772 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_021"><origin xyz="9.568614 3.380372 0.25" rpy="0 0 0"/><geometry><box size="0.662772 0.1 0.5"/></geometry></collision>
    <visual name="wall_022"><origin xyz="1.088709 6.434631 0.25" rpy="0 0 0"/><geometry><box size="1.977418 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_022"><origin xyz="1.088709 6.434631 0.25" rpy="0 0 0"/><geometry><box size="1.977418 0.1 0.5"/></geometry></collision>
    <visual name="wall_023"><origin xyz="3.030065 6.434631 0.25" rpy="0 0 0"/><geometry><box size="0.505294 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_023"><origin xyz="3.030065 6.434631 0.25" rpy="0 0 0"/><geometry><box size="0.505294 0.1 0.5"/></geometry></collision>
    <visual name="wall_024"><origin xyz="4.295479 6.434631 0.25" rpy="0 0 0"/><geometry><box size="2.025534 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_024"><origin xyz="4.295479 6.434631 0.25" rpy="0 0 0"/><geometry><box size="2.025534 0.1 0.5"/></geometry></collision>
    <visual name="wall_025"><origin xyz="6.137989 6.434631 0.25" rpy="0 0 0"/><geometry><box size="0.259487 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_025"><origin xyz="6.137989 6.434631 0.25" rpy="0 0 0"/><geometry><box size="0.259487 0.1 0.5"/></geometry></collision>
    <visual name="wall_026"><origin xyz="7.277741 6.434631 0.25" rpy="0 0 0"/><geometry><box size="2.020016 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_026"><origin xyz="7.277741 6.434631 0.25" rpy="0 0 0"/><geometry><box size="2.020016 0.1 0.5"/></geometry></collision>
    <visual name="wall_027"><origin xyz="9.443875 6.434631 0.25" rpy="0 0 0"/><geometry><box size="0.912251 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_027"><origin xyz="9.443875 6.434631 0.25" rpy="0 0 0"/><geometry><box size="0.912251 0.1 0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="7.961611 1.114627 0.25" rpy="0 0 0"/><geometry><box size="0.403162 0.632468 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="7.961611 1.114627 0.25" rpy="0 0 0"/><geometry><box size="0.403162 0.632468 0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="1.579128 7.739916 0.25" rpy="0 0 0"/><geometry><box size="0.540837 0.489691 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="1.579128 7.739916 0.25" rpy="0 0 0"/><geometry><box size="0.540837 0.489691 0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="5.244402 8.689935 0.25" rpy="0 0 0"/><geometry><box size="0.421987 0.356665 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="5.244402 8.689935 0.25" rpy="0 0 0"/><geometry><box size="0.421987 0.356665 0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="1.286636 2.249044 0.25" rpy="0 0 0"/><geometry><box size="0.786763 0.344956 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="1.286636 2.249044 0.25" rpy="0 0 0"/><geometry><box size="0.786763 0.344956 0.5"/></geometry></collision>
  </link>
</robot>
