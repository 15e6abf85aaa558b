<?xml version="1.0"?>
<!-- scenebench scene train-154 (small-obstacles-v0, seed 154, hash d3c100ffacfb83cf) -->
<robot name="scene_train-154">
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
    <visual name="box_004"><origin xyz="5.821697 6.562805 0.25" rpy="0 0 2.850211"/><geometry><box size="0.522619 0.519567 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.821697 6.562805 0.25" rpy="0 0 2.850211"/><geometry><box size="0.522619 0.519567 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="8.451287 7.392914 0.25" rpy="0 0 1.610026"/><geometry><box size="0.541333 0.949016 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="8.451287 7.392914 0.25" rpy="0 0 1.610026"/><geometry><box size="0.541333 0.949016 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="6.270493 8.027926 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0716" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="6.270493 8.027926 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0716" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="0.771422 6.506319 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042114" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="0.771422 6.506319 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042114" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="4.93582 6.524403 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06726" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="4.93582 6.524403 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06726" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="1.312166 7.994453 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044174" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="1.312166 7.994453 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044174" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="4.620483 5.045483 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053396" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="4.620483 5.045483 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053396" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="2.615383 8.28328 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028008" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="2.615383 8.28328 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028008" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="2.176438 1.006387 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06116" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="2.176438 1.006387 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06116" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="4.908578 4.558821 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034607" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="4.908578 4.558821 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034607" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="6.074944 3.64907 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043195" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="6.074944 3.64907 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043195" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="4.244166 9.360452 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071149" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="4.244166 9.360452 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071149" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="3.272635 0.921287 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035417" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="3.272635 0.921287 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035417" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="5.455185 5.197311 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059658" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="5.455185 5.197311 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059658" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="6.639878 0.613491 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025847" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="6.639878 0.613491 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025847" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="8.269265 1.6751 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03428" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="8.269265 1.6751 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03428" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="8.593934 5.838451 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028858" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="8.593934 5.838451 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028858" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="1.684326 8.561735 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03539" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="1.684326 8.561735 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03539" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="6.46555 1.143849 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044045" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="6.46555 1.143849 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044045" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="7.647793 8.254756 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062563" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="7.647793 8.254756 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062563" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="6.425871 2.528723 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072714" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="6.425871 2.528723 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072714" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="6.896073 5.069084 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05719" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="6.896073 5.069084 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05719" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="4.341693 6.620985 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053253" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="4.341693 6.620985 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053253" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="2.80633 9.359689 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067859" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="2.80633 9.359689 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067859" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="1.009159 9.037605 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053637" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="1.009159 9.037605 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053637" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="3.958731 2.432516 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056681" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="3.958731 2.432516 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056681" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="4.576862 3.62079 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046331" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="4.576862 3.62079 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046331" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="4.119672 7.943032 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037718" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="4.119672 7.943032 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037718" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="1.973468 2.296685 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069955" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="1.973468 2.296685 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069955" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="6.196863 8.908861 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059323" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="6.196863 8.908861 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059323" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="3.713102 3.595517 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061609" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="3.713102 3.595517 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061609" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="3.678646 1.395566 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048992" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="3.678646 1.395566 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048992" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="5.134353 7.625762 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061429" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="5.134353 7.625762 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061429" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="6.168369 4.986194 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032944" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="6.168369 4.986194 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032944" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="0.677494 5.233527 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033263" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="0.677494 5.233527 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033263" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="1.793148 4.263136 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061659" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="1.793148 4.263136 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061659" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="8.48539 0.967177 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036573" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="8.48539 0.967177 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036573" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="7.095601 2.36194 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027425" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="7.095601 2.36194 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027425" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="7.594703 4.658925 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041209" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="7.594703 4.658925 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041209" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="9.348835 8.129908 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063811" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="9.348835 8.129908 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063811" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="8.866953 9.160219 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030396" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="8.866953 9.160219 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030396" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="1.039431 7.182122 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065158" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="1.039431 7.182122 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065158" length="0.5"/></geometry></collision>
  </link>
</robot>
