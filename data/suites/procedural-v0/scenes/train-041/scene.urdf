<?xml version="1.0"?>
<!-- scenebench scene train-041 (clutter-v0, seed 41, hash 65781111840e1c4d) -->
<robot name="scene_train-041">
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
    <visual name="box_004"><origin xyz="8.420906 3.527872 0.25" rpy="0 0 0"/><geometry><box size="0.537185 0.735264 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="8.420906 3.527872 0.25" rpy="0 0 0"/><geometry><box size="0.537185 0.735264 0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="7.27835 8.538665 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.257322" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="7.27835 8.538665 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.257322" length="0.5"/></geometry></collision>
    <visual name="cylinder_006"><origin xyz="5.819675 7.73809 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.381671" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_006"><origin xyz="5.819675 7.73809 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.381671" length="0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="3.514468 8.307162 0.25" rpy="0 0 0.514191"/><geometry><box size="0.914841 0.402518 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="3.514468 8.307162 0.25" rpy="0 0 0.514191"/><geometry><box size="0.914841 0.402518 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="3.548855 7.049915 0.25" rpy="0 0 0"/><geometry><box size="0.5295 0.4752 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="3.548855 7.049915 0.25" rpy="0 0 0"/><geometry><box size="0.5295 0.4752 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.440053 7.595743 0.25" rpy="0 0 0"/><geometry><box size="0.921865 0.390948 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.440053 7.595743 0.25" rpy="0 0 0"/><geometry><box size="0.921865 0.390948 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="2.576683 9.136631 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.33064" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="2.576683 9.136631 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.33064" length="0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="2.942803 3.954095 0.25" rpy="0 0 0"/><geometry><box size="0.331945 0.923016 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="2.942803 3.954095 0.25" rpy="0 0 0"/><geometry><box size="0.331945 0.923016 0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="6.923273 6.554307 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.251005" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="6.923273 6.554307 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.251005" length="0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="5.88256 4.687284 0.25" rpy="0 0 0"/><geometry><box size="0.798517 0.418761 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="5.88256 4.687284 0.25" rpy="0 0 0"/><geometry><box size="0.798517 0.418761 0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="8.199474 4.974244 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.279369" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="8.199474 4.974244 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.279369" length="0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="2.239189 2.355387 0.25" rpy="0 0 0"/><geometry><box size="0.877196 0.986586 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="2.239189 2.355387 0.25" rpy="0 0 0"/><geometry><box size="0.877196 0.986586 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="7.411459 1.927769 0.25" rpy="0 0 0"/><geometry><box size="0.828679 0.397096 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="7.411459 1.927769 0.25" rpy="0 0 0"/><geometry><box size="0.828679 0.397096 0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="4.575173 5.808327 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.25335" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="4.575173 5.808327 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.25335" length="0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="5.61963 2.978775 0.25" rpy="0 0 2.286685"/><geometry><box size="0.903407 0.665015 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="5.61963 2.978775 0.25" rpy="0 0 2.286685"/><geometry><box size="0.903407 0.665015 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="0.998069 2.740421 0.25" rpy="0 0 0"/><geometry><box size="0.762415 0.914262 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="0.998069 2.740421 0.25" rpy="0 0 0"/><geometry><box size="0.762415 0.914262 0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="1.958723 7.971063 0.25" rpy="0 0 0"/><geometry><box size="0.57368 0.71899 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="1.958723 7.971063 0.25" rpy="0 0 0"/><geometry><box size="0.57368 0.71899 0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="3.79557 4.326672 0.25" rpy="0 0 0"/><geometry><box size="0.451104 0.767993 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="3.79557 4.326672 0.25" rpy="0 0 0"/><geometry><box size="0.451104 0.767993 0.5"/></geometry></collision>
    <visual name="cylinder_022"><origin xyz="4.490309 2.805159 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.202542" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_022"><origin xyz="4.490309 2.805159 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.202542" length="0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="1.044454 8.886419 0.25" rpy="0 0 0"/><geometry><box size="0.386088 0.333985 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="1.044454 8.886419 0.25" rpy="0 0 0"/><geometry><box size="0.386088 0.333985 0.5"/></geometry></collision>
    <visual name="box_024"><origin xyz="2.156676 5.551916 0.25" rpy="0 0 0"/><geometry><box size="0.536124 0.752367 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_024"><origin xyz="2.156676 5.551916 0.25" rpy="0 0 0"/><geometry><box size="0.536124 0.752367 0.5"/></geometry></collision>
    <visual name="box_025"><origin xyz="5.513466 6.588995 0.25" rpy="0 0 0"/><geometry><box size="0.437641 0.504589 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_025"><origin xyz="5.513466 6.588995 0.25" rpy="0 0 0"/><geometry><box size="0.437641 0.504589 0.5"/></geometry></collision>
    <visual name="cylinder_026"><origin xyz="1.081428 4.263287 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.309641" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_026"><origin xyz="1.081428 4.263287 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.309641" length="0.5"/></geometry></collision>
    <visual name="box_027"><origin xyz="8.814327 8.988094 0.25" rpy="0 0 0"/><geometry><box size="0.858234 0.43026 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_027"><origin xyz="8.814327 8.988094 0.25" rpy="0 0 0"/><geometry><box size="0.858234 0.43026 0.5"/></geometry></collision>
    <visual name="cylinder_028"><origin xyz="9.146814 2.540859 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.246539" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_028"><origin xyz="9.146814 2.540859 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.246539" length="0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="1.94684 6.613534 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.162387" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="1.94684 6.613534 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.162387" length="0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="7.129278 3.311516 0.25" rpy="0 0 0"/><geometry><box size="0.416504 0.548502 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="7.129278 3.311516 0.25" rpy="0 0 0"/><geometry><box size="0.416504 0.548502 0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="4.893087 4.682086 0.25" rpy="0 0 0"/><geometry><box size="0.306235 0.375002 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="4.893087 4.682086 0.25" rpy="0 0 0"/><geometry><box size="0.306235 0.375002 0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="5.14268 1.045452 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.257962" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="5.14268 1.045452 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.257962" length="0.5"/></geometry></collision>
    <visual name="box_033"><origin xyz="8.484914 6.031841 0.25" rpy="0 0 0"/><geometry><box size="0.911 0.341498 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_033"><origin xyz="8.484914 6.031841 0.25" rpy="0 0 0"/><geometry><box size="0.911 0.341498 0.5"/></geometry></collision>
    <visual name="box_034"><origin xyz="4.359179 1.793675 0.25" rpy="0 0 0"/><geometry><box size="0.607437 0.454295 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_034"><origin xyz="4.359179 1.793675 0.25" rpy="0 0 0"/><geometry><box size="0.607437 0.454295 0.5"/></geometry></collision>
    <visual name="cylinder_035"><origin xyz="7.205985 4.467355 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.195634" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_035"><origin xyz="7.205985 4.467355 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.195634" length="0.5"/></geometry></collision>
    <visual name="cylinder_036"><origin xyz="3.465552 5.675671 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.360581" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_036"><origin xyz="3.465552 5.675671 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.360581" length="0.5"/></geometry></collision>
    <visual name="cylinder_037"><origin xyz="6.516547 0.889102 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18161" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_037"><origin xyz="6.516547 0.889102 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18161" length="0.5"/></geometry></collision>
    <visual name="box_038"><origin xyz="4.845825 9.165016 0.25" rpy="0 0 0"/><geometry><box size="0.796187 0.605611 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_038"><origin xyz="4.845825 9.165016 0.25" rpy="0 0 0"/><geometry><box size="0.796187 0.605611 0.5"/></geometry></collision>
    <visual name="box_039"><origin xyz="8.625125 1.379492 0.25" rpy="0 0 2.225523"/><geometry><box size="0.476761 0.326357 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_039"><origin xyz="8.625125 1.379492 0.25" rpy="0 0 2.225523"/><geometry><box size="0.476761 0.326357 0.5"/></geometry></collision>
    <visual name="cylinder_040"><origin xyz="6.09191 5.583846 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.264694" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_040"><origin xyz="6.09191 5.583846 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.264694" length="0.5"/></geometry></collision>
    <visual name="cylinder_041"><origin xyz="6.922179 5.243463 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.202965" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_041"><origin xyz="6.922179 5.243463 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.202965" length="0.5"/></geometry></collision>
    <visual name="box_042"><origin xyz="3.12722 1.006523 0.25" rpy="0 0 0"/><geometry><box size="0.96146 0.320065 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_042"><origin xyz="3.12722 1.006523 0.25" rpy="0 0 0"/><geometry><box size="0.96146 0.320065 0.5"/></geometry></collision>
  </link>
</robot>
