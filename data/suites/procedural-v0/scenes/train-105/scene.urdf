<?xml version="1.0"?>
<!-- scenebench scene train-105 (clutter-v0, seed 105, hash 27309ee87b7c68de) -->
<robot name="scene_train-105">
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
    <visual name="box_004"><origin xyz="3.985102 2.118959 0.25" rpy="0 0 0"/><geometry><box size="0.728543 0.499753 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="3.985102 2.118959 0.25" rpy="0 0 0"/><geometry><box size="0.728543 0.499753 0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="5.549378 7.290023 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.216191" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="5.549378 7.290023 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.216191" length="0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="3.289513 5.140406 0.25" rpy="0 0 0"/><geometry><box size="0.721051 0.850626 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="3.289513 5.140406 0.25" rpy="0 0 0"/><geometry><box size="0.721051 0.850626 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="7.303967 6.036248 0.25" rpy="0 0 0"/><geometry><box size="0.546147 0.453624 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="7.303967 6.036248 0.25" rpy="0 0 0"/><geometry><box size="0.546147 0.453624 0.5"/></geometry></collision>
    <visual name="cylinder_008"><origin xyz="7.194221 3.794545 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.309735" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_008"><origin xyz="7.194221 3.794545 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.309735" length="0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="3.514443 6.741657 0.25" rpy="0 0 0"/><geometry><box size="0.748911 0.743216 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="3.514443 6.741657 0.25" rpy="0 0 0"/><geometry><box size="0.748911 0.743216 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="5.554672 1.732717 0.25" rpy="0 0 0"/><geometry><box size="0.897944 0.523618 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="5.554672 1.732717 0.25" rpy="0 0 0"/><geometry><box size="0.897944 0.523618 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="1.628579 2.74333 0.25" rpy="0 0 0"/><geometry><box size="0.68125 0.860577 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="1.628579 2.74333 0.25" rpy="0 0 0"/><geometry><box size="0.68125 0.860577 0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="8.357089 3.15903 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.155295" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="8.357089 3.15903 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.155295" length="0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="2.954268 8.61178 0.25" rpy="0 0 0.273466"/><geometry><box size="0.484562 0.839798 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="2.954268 8.61178 0.25" rpy="0 0 0.273466"/><geometry><box size="0.484562 0.839798 0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="1.169933 8.765972 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.377337" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="1.169933 8.765972 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.377337" length="0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="1.926613 0.984481 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.299806" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="1.926613 0.984481 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.299806" length="0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="0.918436 5.792175 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.257166" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="0.918436 5.792175 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.257166" length="0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="5.175741 3.602496 0.25" rpy="0 0 0"/><geometry><box size="0.681701 0.69236 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="5.175741 3.602496 0.25" rpy="0 0 0"/><geometry><box size="0.681701 0.69236 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="8.602254 6.775336 0.25" rpy="0 0 2.5939"/><geometry><box size="0.798335 0.509255 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="8.602254 6.775336 0.25" rpy="0 0 2.5939"/><geometry><box size="0.798335 0.509255 0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="7.522028 1.257961 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.350414" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="7.522028 1.257961 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.350414" length="0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="7.810979 8.449276 0.25" rpy="0 0 0"/><geometry><box size="0.873022 0.307234 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="7.810979 8.449276 0.25" rpy="0 0 0"/><geometry><box size="0.873022 0.307234 0.5"/></geometry></collision>
    <visual name="cylinder_021"><origin xyz="6.688016 4.811473 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.171835" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_021"><origin xyz="6.688016 4.811473 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.171835" length="0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="3.560333 3.244252 0.25" rpy="0 0 0"/><geometry><box size="0.655376 0.365077 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="3.560333 3.244252 0.25" rpy="0 0 0"/><geometry><box size="0.655376 0.365077 0.5"/></geometry></collision>
    <visual name="cylinder_023"><origin xyz="5.195947 4.862839 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.282912" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_023"><origin xyz="5.195947 4.862839 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.282912" length="0.5"/></geometry></collision>
    <visual name="cylinder_024"><origin xyz="7.379027 7.074041 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.218382" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_024"><origin xyz="7.379027 7.074041 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.218382" length="0.5"/></geometry></collision>
    <visual name="box_025"><origin xyz="2.015126 7.369572 0.25" rpy="0 0 0"/><geometry><box size="0.792785 0.900088 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_025"><origin xyz="2.015126 7.369572 0.25" rpy="0 0 0"/><geometry><box size="0.792785 0.900088 0.5"/></geometry></collision>
    <visual name="box_026"><origin xyz="1.623474 4.607682 0.25" rpy="0 0 0"/><geometry><box size="0.827863 0.839979 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_026"><origin xyz="1.623474 4.607682 0.25" rpy="0 0 0"/><geometry><box size="0.827863 0.839979 0.5"/></geometry></collision>
    <visual name="cylinder_027"><origin xyz="5.46844 5.987286 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.300493" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_027"><origin xyz="5.46844 5.987286 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.300493" length="0.5"/></geometry></collision>
    <visual name="cylinder_028"><origin xyz="3.938503 8.552363 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.184474" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_028"><origin xyz="3.938503 8.552363 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.184474" length="0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="0.973198 1.501882 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.246047" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="0.973198 1.501882 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.246047" length="0.5"/></geometry></collision>
    <visual name="cylinder_030"><origin xyz="7.875551 4.916283 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.168478" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_030"><origin xyz="7.875551 4.916283 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.168478" length="0.5"/></geometry></collision>
    <visual name="cylinder_031"><origin xyz="6.045428 8.479984 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.350021" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_031"><origin xyz="6.045428 8.479984 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.350021" length="0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="6.5532 2.756485 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.299195" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="6.5532 2.756485 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.299195" length="0.5"/></geometry></collision>
  </link>
</robot>
