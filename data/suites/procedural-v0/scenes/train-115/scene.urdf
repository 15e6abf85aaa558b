<?xml version="1.0"?>
<!-- scenebench scene train-115 (rooms-v0, seed 115, hash 1ca0a585635a54c5) -->
<robot name="scene_train-115">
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
    <visual name="wall_004"><origin xyz="3.564958 0.200853 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.201706 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.564958 0.200853 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.201706 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="3.564958 2.205829 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.408247 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="3.564958 2.205829 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.408247 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="3.564958 3.653574 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.487244 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="3.564958 3.653574 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.487244 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="3.564958 5.772627 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.350862 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="3.564958 5.772627 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.350862 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="3.564958 7.627381 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.358647 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="3.564958 7.627381 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.358647 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.564958 9.453352 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.893295 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.564958 9.453352 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.893295 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="6.734968 0.652751 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.105503 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="6.734968 0.652751 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.105503 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="6.734968 2.657728 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.50445 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="6.734968 2.657728 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.50445 0.5"/></geometry></collision>
    <visual name="wall_012"><origin xyz="6.734968 3.774856 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.729808 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_012"><origin xyz="6.734968 3.774856 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.729808 0.5"/></geometry></collision>
    <visual name="wall_013"><origin xyz="6.734968 5.893909 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.108297 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_013"><origin xyz="6.734968 5.893909 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.108297 0.5"/></geometry></collision>
    <visual name="wall_014"><origin xyz="6.734968 7.448516 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.000917 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_014"><origin xyz="6.734968 7.448516 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.000917 0.5"/></geometry></collision>
    <visual name="wall_015"><origin xyz="6.734968 9.274487 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.251026 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_015"><origin xyz="6.734968 9.274487 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.251026 0.5"/></geometry></collision>
    <visual name="wall_016"><origin xyz="0.377837 3.409952 0.25" rpy="0 0 0"/><geometry><box size="0.555673 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_016"><origin xyz="0.377837 3.409952 0.25" rpy="0 0 0"/><geometry><box size="0.555673 0.1 0.5"/></geometry></collision>
    <visual name="wall_017"><origin xyz="2.460316 3.409952 0.25" rpy="0 0 0"/><geometry><box size="2.209285 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_017"><origin xyz="2.460316 3.409952 0.25" rpy="0 0 0"/><geometry><box size="2.209285 0.1 0.5"/></geometry></collision>
    <visual name="wall_018"><origin xyz="3.85194 3.409952 0.25" rpy="0 0 0"/><geometry><box size="0.573964 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_018"><origin xyz="3.85194 3.409952 0.25" rpy="0 0 0"/><geometry><box size="0.573964 0.1 0.5"/></geometry></collision>
    <visual name="wall_019"><origin xyz="5.786945 3.409952 0.25" rpy="0 0 0"/><geometry><box size="1.896046 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_019"><origin xyz="5.786945 3.409952 0.25" rpy="0 0 0"/><geometry><box size="1.896046 0.1 0.5"/></geometry></collision>
    <visual name="wall_020"><origin xyz="7.30804 3.409952 0.25" rpy="0 0 0"/><geometry><box size="1.146144 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_020"><origin xyz="7.30804 3.409952 0.25" rpy="0 0 0"/><geometry><box size="1.146144 0.1 0.5"/></geometry></collision>
    <visual name="wall_021"><origin xyz="9.240556 3.409952 0.25" rpy="0 0 0"/><geometry><box size="1.318887 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_021"><origin xyz="9.240556 3.409952 0.25" rpy="0 0 0"/><geometry><box size="1.318887 0.1 0.5"/></geometry></collision>
    <visual name="wall_022"><origin xyz="0.353777 6.948058 0.25" rpy="0 0 0"/><geometry><box size="0.507555 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_022"><origin xyz="0.353777 6.948058 0.25" rpy="0 0 0"/><geometry><box size="0.507555 0.1 0.5"/></geometry></collision>
    <visual name="wall_023"><origin xyz="2.436256 6.948058 0.25" rpy="0 0 0"/><geometry><box size="2.257403 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_023"><origin xyz="2.436256 6.948058 0.25" rpy="0 0 0"/><geometry><box size="2.257403 0.1 0.5"/></geometry></collision>
    <visual name="wall_024"><origin xyz="4.110314 6.948058 0.25" rpy="0 0 0"/><geometry><box size="1.090712 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_024"><origin xyz="4.110314 6.948058 0.25" rpy="0 0 0"/><geometry><box size="1.090712 0.1 0.5"/></geometry></collision>
    <visual name="wall_025"><origin xyz="6.045319 6.948058 0.25" rpy="0 0 0"/><geometry><box size="1.379298 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_025"><origin xyz="6.045319 6.948058 0.25" rpy="0 0 0"/><geometry><box size="1.379298 0.1 0.5"/></geometry></collision>
    <visual name="wall_026"><origin xyz="7.529555 6.948058 0.25" rpy="0 0 0"/><geometry><box size="1.589174 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_026"><origin xyz="7.529555 6.948058 0.25" rpy="0 0 0"/><geometry><box size="1.589174 0.1 0.5"/></geometry></collision>
    <visual name="wall_027"><origin xyz="9.462071 6.948058 0.25" rpy="0 0 0"/><geometry><box size="0.875858 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_027"><origin xyz="9.462071 6.948058 0.25" rpy="0 0 0"/><geometry><box size="0.875858 0.1 0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="2.55015 5.201197 0.25" rpy="0 0 0"/><geometry><box size="0.316442 0.839296 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="2.55015 5.201197 0.25" rpy="0 0 0"/><geometry><box size="0.316442 0.839296 0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="1.972989 1.35251 0.25" rpy="0 0 0"/><geometry><box size="0.87447 0.654359 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="1.972989 1.35251 0.25" rpy="0 0 0"/><geometry><box size="0.87447 0.654359 0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="4.584922 4.939544 0.25" rpy="0 0 0"/><geometry><box size="0.877186 0.836483 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="4.584922 4.939544 0.25" rpy="0 0 0"/><geometry><box size="0.877186 0.836483 0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="8.292458 2.14987 0.25" rpy="0 0 0"/><geometry><box size="0.676893 0.759398 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="8.292458 2.14987 0.25" rpy="0 0 0"/><geometry><box size="0.676893 0.759398 0.5"/></geometry></collision>
  </link>
</robot>
