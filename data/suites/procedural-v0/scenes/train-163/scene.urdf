<?xml version="1.0"?>
<!-- scenebench scene train-163 (rooms-v0, seed 163, hash b28a931bd2ef03fd) -->
<robot name="scene_train-163">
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
    <visual name="wall_004"><origin xyz="3.667175 0.477664 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.755328 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.667175 0.477664 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.755328 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="3.667175 2.494292 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.87793 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="3.667175 2.494292 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.87793 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="3.667175 4.135018 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.403522 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="3.667175 4.135018 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.403522 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="3.667175 6.231214 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.388871 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="3.667175 6.231214 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.388871 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="3.667175 7.371279 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.891259 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="3.667175 7.371279 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.891259 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.667175 9.208454 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.383091 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.667175 9.208454 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.383091 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="6.170077 0.292754 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.385507 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="6.170077 0.292754 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.385507 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="6.170077 2.309382 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.24775 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="6.170077 2.309382 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.24775 0.5"/></geometry></collision>
    <visual name="wall_012"><origin xyz="6.170077 4.140381 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.414247 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_012"><origin xyz="6.170077 4.140381 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.414247 0.5"/></geometry></collision>
    <visual name="wall_013"><origin xyz="6.170077 6.236577 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.378145 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_013"><origin xyz="6.170077 6.236577 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.378145 0.5"/></geometry></collision>
    <visual name="wall_014"><origin xyz="6.170077 7.857322 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.863345 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_014"><origin xyz="6.170077 7.857322 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.863345 0.5"/></geometry></collision>
    <visual name="wall_015"><origin xyz="6.170077 9.694497 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.411006 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_015"><origin xyz="6.170077 9.694497 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.411006 0.5"/></geometry></collision>
    <visual name="wall_016"><origin xyz="1.04886 3.433257 0.25" rpy="0 0 0"/><geometry><box size="1.897719 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_016"><origin xyz="1.04886 3.433257 0.25" rpy="0 0 0"/><geometry><box size="1.897719 0.1 0.5"/></geometry></collision>
    <visual name="wall_017"><origin xyz="3.182447 3.433257 0.25" rpy="0 0 0"/><geometry><box size="0.969456 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_017"><origin xyz="3.182447 3.433257 0.25" rpy="0 0 0"/><geometry><box size="0.969456 0.1 0.5"/></geometry></collision>
    <visual name="wall_018"><origin xyz="4.40831 3.433257 0.25" rpy="0 0 0"/><geometry><box size="1.48227 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_018"><origin xyz="4.40831 3.433257 0.25" rpy="0 0 0"/><geometry><box size="1.48227 0.1 0.5"/></geometry></collision>
    <visual name="wall_019"><origin xyz="6.009761 3.433257 0.25" rpy="0 0 0"/><geometry><box size="0.320632 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_019"><origin xyz="6.009761 3.433257 0.25" rpy="0 0 0"/><geometry><box size="0.320632 0.1 0.5"/></geometry></collision>
    <visual name="wall_020"><origin xyz="6.841443 3.433257 0.25" rpy="0 0 0"/><geometry><box size="1.342731 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_020"><origin xyz="6.841443 3.433257 0.25" rpy="0 0 0"/><geometry><box size="1.342731 0.1 0.5"/></geometry></collision>
    <visual name="wall_021"><origin xyz="9.056404 3.433257 0.25" rpy="0 0 0"/><geometry><box size="1.687192 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_021"><origin xyz="9.056404 3.433257 0.25" rpy="0 0 0"/><geometry><box size="1.687192 0.1 0.5"/></geometry></collision>
    <visual name="wall_022"><origin xyz="0.611245 6.92565 0.25" rpy="0 0 0"/><geometry><box size="1.022491 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_022"><origin xyz="0.611245 6.92565 0.25" rpy="0 0 0"/><geometry><box size="1.022491 0.1 0.5"/></geometry></collision>
    <visual name="wall_023"><origin xyz="2.744833 6.92565 0.25" rpy="0 0 0"/><geometry><box size="1.844684 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_023"><origin xyz="2.744833 6.92565 0.25" rpy="0 0 0"/><geometry><box size="1.844684 0.1 0.5"/></geometry></collision>
    <visual name="wall_024"><origin xyz="4.18938 6.92565 0.25" rpy="0 0 0"/><geometry><box size="1.044411 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_024"><origin xyz="4.18938 6.92565 0.25" rpy="0 0 0"/><geometry><box size="1.044411 0.1 0.5"/></geometry></collision>
    <visual name="wall_025"><origin xyz="5.790831 6.92565 0.25" rpy="0 0 0"/><geometry><box size="0.758491 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_025"><origin xyz="5.790831 6.92565 0.25" rpy="0 0 0"/><geometry><box size="0.758491 0.1 0.5"/></geometry></collision>
    <visual name="wall_026"><origin xyz="7.292619 6.92565 0.25" rpy="0 0 0"/><geometry><box size="2.245084 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_026"><origin xyz="7.292619 6.92565 0.25" rpy="0 0 0"/><geometry><box size="2.245084 0.1 0.5"/></geometry></collision>
    <visual name="wall_027"><origin xyz="9.507581 6.92565 0.25" rpy="0 0 0"/><geometry><box size="0.784839 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_027"><origin xyz="9.507581 6.92565 0.25" rpy="0 0 0"/><geometry><box size="0.784839 0.1 0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="8.422306 4.562669 0.25" rpy="0 0 0"/><geometry><box size="0.83688 0.758654 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="8.422306 4.562669 0.25" rpy="0 0 0"/><geometry><box size="0.83688 0.758654 0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="2.673495 2.279183 0.25" rpy="0 0 0"/><geometry><box size="0.552809 0.699846 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="2.673495 2.279183 0.25" rpy="0 0 0"/><geometry><box size="0.552809 0.699846 0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="4.87944 5.530413 0.25" rpy="0 0 0"/><geometry><box size="0.655139 0.522439 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="4.87944 5.530413 0.25" rpy="0 0 0"/><geometry><box size="0.655139 0.522439 0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="1.595001 5.799792 0.25" rpy="0 0 0"/><geometry><box size="0.612279 0.3406 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="1.595001 5.799792 0.25" rpy="0 0 0"/><geometry><box size="0.612279 0.3406 0.5"/></geometry></collision>
  </link>
</robot>
