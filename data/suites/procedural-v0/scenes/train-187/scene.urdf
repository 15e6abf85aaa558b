<?xml version="1.0"?>
<!-- scenebench scene train-187 (rooms-v0, seed 187, hash a56b3b47c076755c) -->
<robot name="scene_train-187">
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
    <visual name="wall_004"><origin xyz="3.125789 1.12567 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.051341 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.125789 1.12567 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.051341 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="3.125789 3.11144 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.520199 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="3.125789 3.11144 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.520199 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="3.125789 4.039659 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.336238 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="3.125789 4.039659 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.336238 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="3.125789 5.924398 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.033241 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="3.125789 5.924398 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.033241 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="3.125789 7.347306 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.812574 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="3.125789 7.347306 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.812574 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.125789 9.426797 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.946407 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.125789 9.426797 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.946407 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="6.486433 0.364511 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.529021 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="6.486433 0.364511 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.529021 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="6.486433 2.35028 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.042519 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="6.486433 2.35028 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.042519 0.5"/></geometry></collision>
    <visual name="wall_012"><origin xyz="6.486433 3.958596 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.174112 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_012"><origin xyz="6.486433 3.958596 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.174112 0.5"/></geometry></collision>
    <visual name="wall_013"><origin xyz="6.486433 5.843335 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.195367 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_013"><origin xyz="6.486433 5.843335 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.195367 0.5"/></geometry></collision>
    <visual name="wall_014"><origin xyz="6.486433 6.594021 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.306004 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_014"><origin xyz="6.486433 6.594021 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.306004 0.5"/></geometry></collision>
    <visual name="wall_015"><origin xyz="6.486433 8.673511 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.452977 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_015"><origin xyz="6.486433 8.673511 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.452977 0.5"/></geometry></collision>
    <visual name="wall_016"><origin xyz="0.85634 3.37154 0.25" rpy="0 0 0"/><geometry><box size="1.51268 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_016"><origin xyz="0.85634 3.37154 0.25" rpy="0 0 0"/><geometry><box size="1.51268 0.1 0.5"/></geometry></collision>
    <visual name="wall_017"><origin xyz="2.719234 3.37154 0.25" rpy="0 0 0"/><geometry><box size="0.813109 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_017"><origin xyz="2.719234 3.37154 0.25" rpy="0 0 0"/><geometry><box size="0.813109 0.1 0.5"/></geometry></collision>
    <visual name="wall_018"><origin xyz="3.780149 3.37154 0.25" rpy="0 0 0"/><geometry><box size="1.308722 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_018"><origin xyz="3.780149 3.37154 0.25" rpy="0 0 0"/><geometry><box size="1.308722 0.1 0.5"/></geometry></collision>
    <visual name="wall_019"><origin xyz="5.810472 3.37154 0.25" rpy="0 0 0"/><geometry><box size="1.351922 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_019"><origin xyz="5.810472 3.37154 0.25" rpy="0 0 0"/><geometry><box size="1.351922 0.1 0.5"/></geometry></collision>
    <visual name="wall_020"><origin xyz="7.667883 3.37154 0.25" rpy="0 0 0"/><geometry><box size="2.362899 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_020"><origin xyz="7.667883 3.37154 0.25" rpy="0 0 0"/><geometry><box size="2.362899 0.1 0.5"/></geometry></collision>
    <visual name="wall_021"><origin xyz="9.724666 3.37154 0.25" rpy="0 0 0"/><geometry><box size="0.350668 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_021"><origin xyz="9.724666 3.37154 0.25" rpy="0 0 0"/><geometry><box size="0.350668 0.1 0.5"/></geometry></collision>
    <visual name="wall_022"><origin xyz="1.04247 6.441019 0.25" rpy="0 0 0"/><geometry><box size="1.88494 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_022"><origin xyz="1.04247 6.441019 0.25" rpy="0 0 0"/><geometry><box size="1.88494 0.1 0.5"/></geometry></collision>
    <visual name="wall_023"><origin xyz="2.905364 6.441019 0.25" rpy="0 0 0"/><geometry><box size="0.440848 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_023"><origin xyz="2.905364 6.441019 0.25" rpy="0 0 0"/><geometry><box size="0.440848 0.1 0.5"/></geometry></collision>
    <visual name="wall_024"><origin xyz="3.423244 6.441019 0.25" rpy="0 0 0"/><geometry><box size="0.594911 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_024"><origin xyz="3.423244 6.441019 0.25" rpy="0 0 0"/><geometry><box size="0.594911 0.1 0.5"/></geometry></collision>
    <visual name="wall_025"><origin xyz="5.453566 6.441019 0.25" rpy="0 0 0"/><geometry><box size="2.065733 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_025"><origin xyz="5.453566 6.441019 0.25" rpy="0 0 0"/><geometry><box size="2.065733 0.1 0.5"/></geometry></collision>
    <visual name="wall_026"><origin xyz="7.411835 6.441019 0.25" rpy="0 0 0"/><geometry><box size="1.850803 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_026"><origin xyz="7.411835 6.441019 0.25" rpy="0 0 0"/><geometry><box size="1.850803 0.1 0.5"/></geometry></collision>
    <visual name="wall_027"><origin xyz="9.468618 6.441019 0.25" rpy="0 0 0"/><geometry><box size="0.862764 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_027"><origin xyz="9.468618 6.441019 0.25" rpy="0 0 0"/><geometry><box size="0.862764 0.1 0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="1.763237 2.426186 0.25" rpy="0 0 0"/><geometry><box size="0.347972 0.719863 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="1.763237 2.426186 0.25" rpy="0 0 0"/><geometry><box size="0.347972 0.719863 0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="7.633241 8.163906 0.25" rpy="0 0 0"/><geometry><box size="0.654901 0.360419 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="7.633241 8.163906 0.25" rpy="0 0 0"/><geometry><box size="0.654901 0.360419 0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="4.471024 8.315111 0.25" rpy="0 0 0"/><geometry><box size="0.779665 0.627885 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="4.471024 8.315111 0.25" rpy="0 0 0"/><geometry><box size="0.779665 0.627885 0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="9.067469 1.914937 0.25" rpy="0 0 0"/><geometry><box size="0.63396 0.802026 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="9.067469 1.914937 0.25" rpy="0 0 0"/><geometry><box size="0.63396 0.802026 0.5"/></geometry></collision>
  </link>
</robot>
