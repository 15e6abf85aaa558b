<?xml version="1.0"?>
<!-- scenebench scene train-043 (rooms-v0, seed 43, hash 2d86a80c096b1958) -->
<robot name="scene_train-043">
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
    <visual name="wall_004"><origin xyz="3.51592 0.697984 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.195968 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.51592 0.697984 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.195968 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="3.51592 2.446132 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.900327 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="3.51592 2.446132 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.900327 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="3.51592 3.329923 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.867255 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="3.51592 3.329923 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.867255 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="3.51592 5.714656 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.502211 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="3.51592 5.714656 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.502211 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="3.51592 7.755245 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.578966 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="3.51592 7.755245 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.578966 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.51592 9.572364 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.655272 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.51592 9.572364 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.655272 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="6.186233 0.42365 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.6473 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="6.186233 0.42365 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.6473 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="6.186233 2.171798 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.448996 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="6.186233 2.171798 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.448996 0.5"/></geometry></collision>
    <visual name="wall_012"><origin xyz="6.186233 3.619851 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.44711 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_012"><origin xyz="6.186233 3.619851 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.44711 0.5"/></geometry></collision>
    <visual name="wall_013"><origin xyz="6.186233 6.004584 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.922356 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_013"><origin xyz="6.186233 6.004584 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.922356 0.5"/></geometry></collision>
    <visual name="wall_014"><origin xyz="6.186233 7.479411 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.027299 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_014"><origin xyz="6.186233 7.479411 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.027299 0.5"/></geometry></collision>
    <visual name="wall_015"><origin xyz="6.186233 9.29653 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.206939 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_015"><origin xyz="6.186233 9.29653 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.206939 0.5"/></geometry></collision>
    <visual name="wall_016"><origin xyz="1.306216 2.896296 0.25" rpy="0 0 0"/><geometry><box size="2.412432 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_016"><origin xyz="1.306216 2.896296 0.25" rpy="0 0 0"/><geometry><box size="2.412432 0.1 0.5"/></geometry></collision>
    <visual name="wall_017"><origin xyz="3.364176 2.896296 0.25" rpy="0 0 0"/><geometry><box size="0.303488 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_017"><origin xyz="3.364176 2.896296 0.25" rpy="0 0 0"/><geometry><box size="0.303488 0.1 0.5"/></geometry></collision>
    <visual name="wall_018"><origin xyz="4.316202 2.896296 0.25" rpy="0 0 0"/><geometry><box size="1.600565 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_018"><origin xyz="4.316202 2.896296 0.25" rpy="0 0 0"/><geometry><box size="1.600565 0.1 0.5"/></geometry></collision>
    <visual name="wall_019"><origin xyz="6.001359 2.896296 0.25" rpy="0 0 0"/><geometry><box size="0.369748 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_019"><origin xyz="6.001359 2.896296 0.25" rpy="0 0 0"/><geometry><box size="0.369748 0.1 0.5"/></geometry></collision>
    <visual name="wall_020"><origin xyz="6.650374 2.896296 0.25" rpy="0 0 0"/><geometry><box size="0.928282 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_020"><origin xyz="6.650374 2.896296 0.25" rpy="0 0 0"/><geometry><box size="0.928282 0.1 0.5"/></geometry></collision>
    <visual name="wall_021"><origin xyz="8.857257 2.896296 0.25" rpy="0 0 0"/><geometry><box size="2.085485 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_021"><origin xyz="8.857257 2.896296 0.25" rpy="0 0 0"/><geometry><box size="2.085485 0.1 0.5"/></geometry></collision>
    <visual name="wall_022"><origin xyz="0.522532 6.965762 0.25" rpy="0 0 0"/><geometry><box size="0.845063 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_022"><origin xyz="0.522532 6.965762 0.25" rpy="0 0 0"/><geometry><box size="0.845063 0.1 0.5"/></geometry></collision>
    <visual name="wall_023"><origin xyz="2.580492 6.965762 0.25" rpy="0 0 0"/><geometry><box size="1.870857 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_023"><origin xyz="2.580492 6.965762 0.25" rpy="0 0 0"/><geometry><box size="1.870857 0.1 0.5"/></geometry></collision>
    <visual name="wall_024"><origin xyz="3.947256 6.965762 0.25" rpy="0 0 0"/><geometry><box size="0.862672 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_024"><origin xyz="3.947256 6.965762 0.25" rpy="0 0 0"/><geometry><box size="0.862672 0.1 0.5"/></geometry></collision>
    <visual name="wall_025"><origin xyz="5.632412 6.965762 0.25" rpy="0 0 0"/><geometry><box size="1.107642 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_025"><origin xyz="5.632412 6.965762 0.25" rpy="0 0 0"/><geometry><box size="1.107642 0.1 0.5"/></geometry></collision>
    <visual name="wall_026"><origin xyz="6.291562 6.965762 0.25" rpy="0 0 0"/><geometry><box size="0.210658 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_026"><origin xyz="6.291562 6.965762 0.25" rpy="0 0 0"/><geometry><box size="0.210658 0.1 0.5"/></geometry></collision>
    <visual name="wall_027"><origin xyz="8.498446 6.965762 0.25" rpy="0 0 0"/><geometry><box size="2.803109 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_027"><origin xyz="8.498446 6.965762 0.25" rpy="0 0 0"/><geometry><box size="2.803109 0.1 0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="8.314407 5.344257 0.25" rpy="0 0 0"/><geometry><box size="0.485354 0.871052 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="8.314407 5.344257 0.25" rpy="0 0 0"/><geometry><box size="0.485354 0.871052 0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="1.302372 5.005651 0.25" rpy="0 0 0"/><geometry><box size="0.796667 0.597921 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="1.302372 5.005651 0.25" rpy="0 0 0"/><geometry><box size="0.796667 0.597921 0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="2.292315 1.662364 0.25" rpy="0 0 0"/><geometry><box size="0.305978 0.808883 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="2.292315 1.662364 0.25" rpy="0 0 0"/><geometry><box size="0.305978 0.808883 0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="4.351839 3.939528 0.25" rpy="0 0 0"/><geometry><box size="0.420994 0.404935 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="4.351839 3.939528 0.25" rpy="0 0 0"/><geometry><box size="0.420994 0.404935 0.5"/></geometry></collision>
  </link>
</robot>
