<?xml version="1.0"?>
<!-- scenebench scene dev-019 (rooms-v0, seed 10019, hash ab7c337cf23a27f2) -->
<robot name="scene_dev-019">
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
    <visual name="wall_004"><origin xyz="3.533932 0.937371 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.674742 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.533932 0.937371 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.674742 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="3.533932 2.796149 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.642814 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="3.533932 2.796149 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.642814 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="3.533932 3.529866 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.82462 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="3.533932 3.529866 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.82462 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="3.533932 5.454839 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.625328 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="3.533932 5.454839 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.625328 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="3.533932 7.510179 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.485352 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="3.533932 7.510179 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.485352 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.533932 9.676428 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.447145 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.533932 9.676428 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.447145 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="6.65909 1.047135 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.89427 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="6.65909 1.047135 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.89427 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="6.65909 2.905913 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.423286 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="6.65909 2.905913 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.423286 0.5"/></geometry></collision>
    <visual name="wall_012"><origin xyz="6.65909 3.563091 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.89107 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_012"><origin xyz="6.65909 3.563091 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.89107 0.5"/></geometry></collision>
    <visual name="wall_013"><origin xyz="6.65909 5.488064 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.558877 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_013"><origin xyz="6.65909 5.488064 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.558877 0.5"/></geometry></collision>
    <visual name="wall_014"><origin xyz="6.65909 6.661914 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.788822 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_014"><origin xyz="6.65909 6.661914 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.788822 0.5"/></geometry></collision>
    <visual name="wall_015"><origin xyz="6.65909 8.828163 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.143675 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_015"><origin xyz="6.65909 8.828163 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.143675 0.5"/></geometry></collision>
    <visual name="wall_016"><origin xyz="0.293734 3.117556 0.25" rpy="0 0 0"/><geometry><box size="0.387468 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_016"><origin xyz="0.293734 3.117556 0.25" rpy="0 0 0"/><geometry><box size="0.387468 0.1 0.5"/></geometry></collision>
    <visual name="wall_017"><origin xyz="2.3607 3.117556 0.25" rpy="0 0 0"/><geometry><box size="2.346464 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_017"><origin xyz="2.3607 3.117556 0.25" rpy="0 0 0"/><geometry><box size="2.346464 0.1 0.5"/></geometry></collision>
    <visual name="wall_018"><origin xyz="4.552724 3.117556 0.25" rpy="0 0 0"/><geometry><box size="2.037584 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_018"><origin xyz="4.552724 3.117556 0.25" rpy="0 0 0"/><geometry><box size="2.037584 0.1 0.5"/></geometry></collision>
    <visual name="wall_019"><origin xyz="6.465303 3.117556 0.25" rpy="0 0 0"/><geometry><box size="0.387573 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_019"><origin xyz="6.465303 3.117556 0.25" rpy="0 0 0"/><geometry><box size="0.387573 0.1 0.5"/></geometry></collision>
    <visual name="wall_020"><origin xyz="7.114603 3.117556 0.25" rpy="0 0 0"/><geometry><box size="0.911027 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_020"><origin xyz="7.114603 3.117556 0.25" rpy="0 0 0"/><geometry><box size="0.911027 0.1 0.5"/></geometry></collision>
    <visual name="wall_021"><origin xyz="9.085058 3.117556 0.25" rpy="0 0 0"/><geometry><box size="1.629884 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_021"><origin xyz="9.085058 3.117556 0.25" rpy="0 0 0"/><geometry><box size="1.629884 0.1 0.5"/></geometry></collision>
    <visual name="wall_022"><origin xyz="0.773808 6.267503 0.25" rpy="0 0 0"/><geometry><box size="1.347616 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_022"><origin xyz="0.773808 6.267503 0.25" rpy="0 0 0"/><geometry><box size="1.347616 0.1 0.5"/></geometry></collision>
    <visual name="wall_023"><origin xyz="2.840774 6.267503 0.25" rpy="0 0 0"/><geometry><box size="1.386316 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_023"><origin xyz="2.840774 6.267503 0.25" rpy="0 0 0"/><geometry><box size="1.386316 0.1 0.5"/></geometry></collision>
    <visual name="wall_024"><origin xyz="4.403181 6.267503 0.25" rpy="0 0 0"/><geometry><box size="1.738499 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_024"><origin xyz="4.403181 6.267503 0.25" rpy="0 0 0"/><geometry><box size="1.738499 0.1 0.5"/></geometry></collision>
    <visual name="wall_025"><origin xyz="6.31576 6.267503 0.25" rpy="0 0 0"/><geometry><box size="0.686659 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_025"><origin xyz="6.31576 6.267503 0.25" rpy="0 0 0"/><geometry><box size="0.686659 0.1 0.5"/></geometry></collision>
    <visual name="wall_026"><origin xyz="6.88061 6.267503 0.25" rpy="0 0 0"/><geometry><box size="0.443042 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_026"><origin xyz="6.88061 6.267503 0.25" rpy="0 0 0"/><geometry><box size="0.443042 0.1 0.5"/></geometry></collision>
    <visual name="wall_027"><origin xyz="8.851066 6.267503 0.25" rpy="0 0 0"/><geometry><box size="2.097869 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_027"><origin xyz="8.851066 6.267503 0.25" rpy="0 0 0"/><geometry><box size="2.097869 0.1 0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="8.785499 1.230611 0.25" rpy="0 0 0"/><geometry><box size="0.79955 0.33357 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="8.785499 1.230611 0.25" rpy="0 0 0"/><geometry><box size="0.79955 0.33357 0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="5.374791 1.853327 0.25" rpy="0 0 0"/><geometry><box size="0.349009 0.538349 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="5.374791 1.853327 0.25" rpy="0 0 0"/><geometry><box size="0.349009 0.538349 0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="1.145146 7.598787 0.25" rpy="0 0 0"/><geometry><box size="0.395587 0.341118 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="1.145146 7.598787 0.25" rpy="0 0 0"/><geometry><box size="0.395587 0.341118 0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="1.418042 1.605869 0.25" rpy="0 0 0"/><geometry><box size="0.329112 0.676305 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="1.418042 1.605869 0.25" rpy="0 0 0"/><geometry><box size="0.329112 0.676305 0.5"/></geometry></collision>
  </link>
</robot>
