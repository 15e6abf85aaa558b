<?xml version="1.0"?>
<!-- scenebench scene dev-009 (clutter-v0, seed 10009, hash 65bf7dd05b204622) -->
<robot name="scene_dev-009">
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
    <visual name="box_004"><origin xyz="5.218929 5.599607 0.25" rpy="0 0 0"/><geometry><box size="0.832446 0.610557 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.218929 5.599607 0.25" rpy="0 0 0"/><geometry><box size="0.832446 0.610557 0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="2.476447 7.881449 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.313691" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="2.476447 7.881449 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.313691" length="0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.476279 8.507836 0.25" rpy="0 0 0"/><geometry><box size="0.320821 0.799508 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.476279 8.507836 0.25" rpy="0 0 0"/><geometry><box size="0.320821 0.799508 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="4.220956 3.147941 0.25" rpy="0 0 0"/><geometry><box size="0.497581 0.401001 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="4.220956 3.147941 0.25" rpy="0 0 0"/><geometry><box size="0.497581 0.401001 0.5"/></geometry></collision>
    <visual name="cylinder_008"><origin xyz="8.202082 1.994618 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.337642" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_008"><origin xyz="8.202082 1.994618 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.337642" length="0.5"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="4.315738 2.198003 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.234989" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="4.315738 2.198003 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.234989" length="0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="3.656253 6.885427 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.323402" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="3.656253 6.885427 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.323402" length="0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="8.381482 9.041668 0.25" rpy="0 0 0"/><geometry><box size="0.614424 0.643168 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="8.381482 9.041668 0.25" rpy="0 0 0"/><geometry><box size="0.614424 0.643168 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="6.720291 7.17535 0.25" rpy="0 0 1.551642"/><geometry><box size="0.529722 0.743549 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="6.720291 7.17535 0.25" rpy="0 0 1.551642"/><geometry><box size="0.529722 0.743549 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="7.535958 4.742211 0.25" rpy="0 0 0"/><geometry><box size="0.86668 0.589343 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="7.535958 4.742211 0.25" rpy="0 0 0"/><geometry><box size="0.86668 0.589343 0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="3.63429 8.986902 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.299966" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="3.63429 8.986902 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.299966" length="0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="2.012944 5.906741 0.25" rpy="0 0 0"/><geometry><box size="0.302007 0.579158 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="2.012944 5.906741 0.25" rpy="0 0 0"/><geometry><box size="0.302007 0.579158 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="2.867389 2.606724 0.25" rpy="0 0 0"/><geometry><box size="0.3929 0.917828 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="2.867389 2.606724 0.25" rpy="0 0 0"/><geometry><box size="0.3929 0.917828 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="6.29121 1.664927 0.25" rpy="0 0 0"/><geometry><box size="0.408147 0.384246 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="6.29121 1.664927 0.25" rpy="0 0 0"/><geometry><box size="0.408147 0.384246 0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="4.994533 4.15116 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.202236" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="4.994533 4.15116 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.202236" length="0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="6.437747 8.959535 0.25" rpy="0 0 0"/><geometry><box size="0.812583 0.601322 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="6.437747 8.959535 0.25" rpy="0 0 0"/><geometry><box size="0.812583 0.601322 0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="3.425807 1.226508 0.25" rpy="0 0 2.46775"/><geometry><box size="0.674439 0.328993 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="3.425807 1.226508 0.25" rpy="0 0 2.46775"/><geometry><box size="0.674439 0.328993 0.5"/></geometry></collision>
    <visual name="cylinder_021"><origin xyz="5.374162 2.939457 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.344216" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_021"><origin xyz="5.374162 2.939457 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.344216" length="0.5"/></geometry></collision>
    <visual name="cylinder_022"><origin xyz="8.724844 3.083377 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.160664" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_022"><origin xyz="8.724844 3.083377 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.160664" length="0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="2.128413 3.993808 0.25" rpy="0 0 0.363475"/><geometry><box size="0.379139 0.570506 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="2.128413 3.993808 0.25" rpy="0 0 0.363475"/><geometry><box size="0.379139 0.570506 0.5"/></geometry></collision>
    <visual name="cylinder_024"><origin xyz="7.706518 8.123801 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.161927" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_024"><origin xyz="7.706518 8.123801 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.161927" length="0.5"/></geometry></collision>
    <visual name="box_025"><origin xyz="2.991986 5.139683 0.25" rpy="0 0 0"/><geometry><box size="0.521427 0.444418 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_025"><origin xyz="2.991986 5.139683 0.25" rpy="0 0 0"/><geometry><box size="0.521427 0.444418 0.5"/></geometry></collision>
    <visual name="box_026"><origin xyz="4.510409 8.058069 0.25" rpy="0 0 0"/><geometry><box size="0.554715 0.543617 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_026"><origin xyz="4.510409 8.058069 0.25" rpy="0 0 0"/><geometry><box size="0.554715 0.543617 0.5"/></geometry></collision>
    <visual name="box_027"><origin xyz="8.975862 6.612523 0.25" rpy="0 0 0"/><geometry><box size="0.678452 0.579238 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_027"><origin xyz="8.975862 6.612523 0.25" rpy="0 0 0"/><geometry><box size="0.678452 0.579238 0.5"/></geometry></collision>
    <visual name="cylinder_028"><origin xyz="6.652214 3.597336 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.264066" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_028"><origin xyz="6.652214 3.597336 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.264066" length="0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="6.784215 5.888821 0.25" rpy="0 0 0.804242"/><geometry><box size="0.690351 0.329527 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="6.784215 5.888821 0.25" rpy="0 0 0.804242"/><geometry><box size="0.690351 0.329527 0.5"/></geometry></collision>
    <visual name="cylinder_030"><origin xyz="7.773761 6.586345 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.188987" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_030"><origin xyz="7.773761 6.586345 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.188987" length="0.5"/></geometry></collision>
    <visual name="cylinder_031"><origin xyz="1.119411 5.01234 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.363389" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_031"><origin xyz="1.119411 5.01234 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.363389" length="0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="4.668793 6.783812 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.193504" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="4.668793 6.783812 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.193504" length="0.5"/></geometry></collision>
    <visual name="box_033"><origin xyz="1.744568 1.620059 0.25" rpy="0 0 0"/><geometry><box size="0.305525 0.539098 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_033"><origin xyz="1.744568 1.620059 0.25" rpy="0 0 0"/><geometry><box size="0.305525 0.539098 0.5"/></geometry></collision>
    <visual name="cylinder_034"><origin xyz="9.044387 4.526088 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.293797" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_034"><origin xyz="9.044387 4.526088 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.293797" length="0.5"/></geometry></collision>
    <visual name="cylinder_035"><origin xyz="1.085573 3.007841 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.152043" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_035"><origin xyz="1.085573 3.007841 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.152043" length="0.5"/></geometry></collision>
    <visual name="box_036"><origin xyz="8.926845 7.901726 0.25" rpy="0 0 1.223616"/><geometry><box size="0.640216 0.310504 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_036"><origin xyz="8.926845 7.901726 0.25" rpy="0 0 1.223616"/><geometry><box size="0.640216 0.310504 0.5"/></geometry></collision>
    <visual name="cylinder_037"><origin xyz="8.965102 1.194896 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.163657" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_037"><origin xyz="8.965102 1.194896 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.163657" length="0.5"/></geometry></collision>
    <visual name="cylinder_038"><origin xyz="5.173642 1.681326 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.259846" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_038"><origin xyz="5.173642 1.681326 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.259846" length="0.5"/></geometry></collision>
    <visual name="box_039"><origin xyz="1.106266 6.49755 0.25" rpy="0 0 0"/><geometry><box size="0.508391 0.889613 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_039"><origin xyz="1.106266 6.49755 0.25" rpy="0 0 0"/><geometry><box size="0.508391 0.889613 0.5"/></geometry></collision>
    <visual name="box_040"><origin xyz="7.698011 0.875107 0.25" rpy="0 0 0"/><geometry><box size="0.686491 0.473379 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_040"><origin xyz="7.698011 0.875107 0.25" rpy="0 0 0"/><geometry><box size="0.686491 0.473379 0.5"/></geometry></collision>
  </link>
</robot>
