<?xml version="1.0"?>
<!-- scenebench scene train-139 (rooms-v0, seed 139, hash 8e720ee8514effd0) -->
<robot name="scene_train-139">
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
    <visual name="wall_004"><origin xyz="3.285094 1.062246 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.924493 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.285094 1.062246 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.924493 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="3.285094 2.870083 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.291181 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="3.285094 2.870083 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.291181 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="3.285094 3.207286 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.383226 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="3.285094 3.207286 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.383226 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="3.285094 5.157424 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.11705 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="3.285094 5.157424 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.11705 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="3.285094 7.311134 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.190368 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="3.285094 7.311134 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.190368 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.285094 9.503159 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.793682 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.285094 9.503159 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.793682 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="6.709843 0.408847 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.617695 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="6.709843 0.408847 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.617695 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="6.709843 2.216684 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.597979 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="6.709843 2.216684 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.597979 0.5"/></geometry></collision>
    <visual name="wall_012"><origin xyz="6.709843 4.029354 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.027362 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_012"><origin xyz="6.709843 4.029354 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.027362 0.5"/></geometry></collision>
    <visual name="wall_013"><origin xyz="6.709843 5.979492 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.472915 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_013"><origin xyz="6.709843 5.979492 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.472915 0.5"/></geometry></collision>
    <visual name="wall_014"><origin xyz="6.709843 7.29642 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.160941 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_014"><origin xyz="6.709843 7.29642 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.160941 0.5"/></geometry></collision>
    <visual name="wall_015"><origin xyz="6.709843 9.488445 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.82311 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_015"><origin xyz="6.709843 9.488445 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.82311 0.5"/></geometry></collision>
    <visual name="wall_016"><origin xyz="0.283324 3.015673 0.25" rpy="0 0 0"/><geometry><box size="0.366648 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_016"><origin xyz="0.283324 3.015673 0.25" rpy="0 0 0"/><geometry><box size="0.366648 0.1 0.5"/></geometry></collision>
    <visual name="wall_017"><origin xyz="2.225871 3.015673 0.25" rpy="0 0 0"/><geometry><box size="2.118446 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_017"><origin xyz="2.225871 3.015673 0.25" rpy="0 0 0"/><geometry><box size="2.118446 0.1 0.5"/></geometry></collision>
    <visual name="wall_018"><origin xyz="3.530829 3.015673 0.25" rpy="0 0 0"/><geometry><box size="0.491471 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_018"><origin xyz="3.530829 3.015673 0.25" rpy="0 0 0"/><geometry><box size="0.491471 0.1 0.5"/></geometry></collision>
    <visual name="wall_019"><origin xyz="5.593204 3.015673 0.25" rpy="0 0 0"/><geometry><box size="2.233279 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_019"><origin xyz="5.593204 3.015673 0.25" rpy="0 0 0"/><geometry><box size="2.233279 0.1 0.5"/></geometry></collision>
    <visual name="wall_020"><origin xyz="6.949755 3.015673 0.25" rpy="0 0 0"/><geometry><box size="0.479823 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_020"><origin xyz="6.949755 3.015673 0.25" rpy="0 0 0"/><geometry><box size="0.479823 0.1 0.5"/></geometry></collision>
    <visual name="wall_021"><origin xyz="8.894833 3.015673 0.25" rpy="0 0 0"/><geometry><box size="2.010334 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_021"><origin xyz="8.894833 3.015673 0.25" rpy="0 0 0"/><geometry><box size="2.010334 0.1 0.5"/></geometry></collision>
    <visual name="wall_022"><origin xyz="1.231591 6.21595 0.25" rpy="0 0 0"/><geometry><box size="2.263181 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_022"><origin xyz="1.231591 6.21595 0.25" rpy="0 0 0"/><geometry><box size="2.263181 0.1 0.5"/></geometry></collision>
    <visual name="wall_023"><origin xyz="3.174138 6.21595 0.25" rpy="0 0 0"/><geometry><box size="0.221913 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_023"><origin xyz="3.174138 6.21595 0.25" rpy="0 0 0"/><geometry><box size="0.221913 0.1 0.5"/></geometry></collision>
    <visual name="wall_024"><origin xyz="3.584313 6.21595 0.25" rpy="0 0 0"/><geometry><box size="0.598439 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_024"><origin xyz="3.584313 6.21595 0.25" rpy="0 0 0"/><geometry><box size="0.598439 0.1 0.5"/></geometry></collision>
    <visual name="wall_025"><origin xyz="5.646688 6.21595 0.25" rpy="0 0 0"/><geometry><box size="2.126311 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_025"><origin xyz="5.646688 6.21595 0.25" rpy="0 0 0"/><geometry><box size="2.126311 0.1 0.5"/></geometry></collision>
    <visual name="wall_026"><origin xyz="7.10014 6.21595 0.25" rpy="0 0 0"/><geometry><box size="0.780594 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_026"><origin xyz="7.10014 6.21595 0.25" rpy="0 0 0"/><geometry><box size="0.780594 0.1 0.5"/></geometry></collision>
    <visual name="wall_027"><origin xyz="9.045219 6.21595 0.25" rpy="0 0 0"/><geometry><box size="1.709563 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_027"><origin xyz="9.045219 6.21595 0.25" rpy="0 0 0"/><geometry><box size="1.709563 0.1 0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="1.028135 4.760435 0.25" rpy="0 0 0"/><geometry><box size="0.692589 0.888766 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="1.028135 4.760435 0.25" rpy="0 0 0"/><geometry><box size="0.692589 0.888766 0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="8.070534 4.856664 0.25" rpy="0 0 0"/><geometry><box size="0.497287 0.89819 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="8.070534 4.856664 0.25" rpy="0 0 0"/><geometry><box size="0.497287 0.89819 0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="1.743059 7.915515 0.25" rpy="0 0 0"/><geometry><box size="0.809101 0.603057 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="1.743059 7.915515 0.25" rpy="0 0 0"/><geometry><box size="0.809101 0.603057 0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="5.083255 4.275011 0.25" rpy="0 0 0"/><geometry><box size="0.614712 0.848118 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="5.083255 4.275011 0.25" rpy="0 0 0"/><geometry><box size="0.614712 0.848118 0.5"/></geometry></collision>
  </link>
</robot>
