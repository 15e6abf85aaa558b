<?xml version="1.0"?>
<!-- scenebench scene dev-041 (clutter-v0, seed 10041, hash d78f18afc61da705) -->
<robot name="scene_dev-041">
  <material name="wall"><color rgba="0.55 0.55 0.6 1"/></material>
  <material name="box"><color rgba="0.8 0.55 0.3 1"/></material>
  <material name="cylinder"><color rgba="0.3 0.55 0.8 1"/></material>
  <material name="post"><color rgba="0.85 0.2 0.2 1"/></material>
  <material name="polygon"><color rgba="0.4 0.7 0.4 1"/></material>
  <link name="obstacles" concave="yes">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
    <visual name="wall_000"><origin xyz="5 0.05 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_000"><origin xyz="5 0.05 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry></collision>
    <visual name="wall_001"><origin xyz="5 9.95 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_001"><origin xyz="5 9.95 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry></collision>
    <visual name="wall_002"><origin xyz="0.05 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_002"><origin xyz="0.05 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry></collision>
    <visual name="wall_003"><origin xyz="9.95 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_003"><origin xyz="9.95 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry></collision>
    <visual name="cylinder_004"><origin xyz="5.961512 1.025217 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.289938" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_004"><origin xyz="5.961512 1.025217 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.289938" length="0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="4.392644 1.496078 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.158689" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="4.392644 1.496078 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.158689" length="0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="4.1525 4.372401 0.25" rpy="0 0 0"/><geometry><box size="0.476898 0.403212 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="4.1525 4.372401 0.25" rpy="0 0 0"/><geometry><box size="0.476898 0.403212 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="3.615516 6.679472 0.25" rpy="0 0 0.790007"/><geometry><box size="0.438482 0.603575 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="3.615516 6.679472 0.25" rpy="0 0 0.790007"/><geometry><box size="0.438482 0.603575 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="2.834152 2.176505 0.25" rpy="0 0 0"/><geometry><box size="0.334013 0.765866 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="2.834152 2.176505 0.25" rpy="0 0 0"/><geometry><box size="0.334013 0.765866 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.303879 2.500297 0.25" rpy="0 0 2.518887"/><geometry><box size="0.567359 0.80134 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.303879 2.500297 0.25" rpy="0 0 2.518887"/><geometry><box size="0.567359 0.80134 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.247853 8.361933 0.25" rpy="0 0 0"/><geometry><box size="0.728606 0.411471 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.247853 8.361933 0.25" rpy="0 0 0"/><geometry><box size="0.728606 0.411471 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="1.122643 3.031818 0.25" rpy="0 0 2.151395"/><geometry><box size="0.335066 0.575575 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="1.122643 3.031818 0.25" rpy="0 0 2.151395"/><geometry><box size="0.335066 0.575575 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="1.115401 8.437378 0.25" rpy="0 0 0"/><geometry><box size="0.749451 0.356754 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="1.115401 8.437378 0.25" rpy="0 0 0"/><geometry><box size="0.749451 0.356754 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="6.23921 6.975198 0.25" rpy="0 0 0"/><geometry><box size="0.923145 0.701114 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="6.23921 6.975198 0.25" rpy="0 0 0"/><geometry><box size="0.923145 0.701114 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="6.278993 4.275885 0.25" rpy="0 0 2.850734"/><geometry><box size="0.313871 0.472197 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="6.278993 4.275885 0.25" rpy="0 0 2.850734"/><geometry><box size="0.313871 0.472197 0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="6.310337 2.134634 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.159457" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="6.310337 2.134634 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.159457" length="0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="2.552788 3.323526 0.25" rpy="0 0 0"/><geometry><box size="0.349888 0.352595 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="2.552788 3.323526 0.25" rpy="0 0 0"/><geometry><box size="0.349888 0.352595 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="0.911817 4.88782 0.25" rpy="0 0 0.201189"/><geometry><box size="0.362928 0.433191 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="0.911817 4.88782 0.25" rpy="0 0 0.201189"/><geometry><box size="0.362928 0.433191 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="4.860164 5.809965 0.25" rpy="0 0 0"/><geometry><box size="0.717752 0.478954 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="4.860164 5.809965 0.25" rpy="0 0 0"/><geometry><box size="0.717752 0.478954 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="1.311075 7.074021 0.25" rpy="0 0 0"/><geometry><box size="0.684336 0.806246 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="1.311075 7.074021 0.25" rpy="0 0 0"/><geometry><box size="0.684336 0.806246 0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="7.003875 8.136918 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.209076" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="7.003875 8.136918 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.209076" length="0.5"/></geometry></collision>
    <visual name="cylinder_021"><origin xyz="1.471364 1.518349 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.211616" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_021"><origin xyz="1.471364 1.518349 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.211616" length="0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="3.759733 8.496175 0.25" rpy="0 0 1.15392"/><geometry><box size="0.816205 0.612844 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="3.759733 8.496175 0.25" rpy="0 0 1.15392"/><geometry><box size="0.816205 0.612844 0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="2.549232 4.246916 0.25" rpy="0 0 0"/><geometry><box size="0.920716 0.469176 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="2.549232 4.246916 0.25" rpy="0 0 0"/><geometry><box size="0.920716 0.469176 0.5"/></geometry></collision>
    <visual name="box_024"><origin xyz="7.926406 6.390103 0.25" rpy="0 0 0"/><geometry><box size="0.396272 0.623004 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_024"><origin xyz="7.926406 6.390103 0.25" rpy="0 0 0"/><geometry><box size="0.396272 0.623004 0.5"/></geometry></collision>
    <visual name="box_025"><origin xyz="3.290274 0.961041 0.25" rpy="0 0 0"/><geometry><box size="0.481712 0.525913 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_025"><origin xyz="3.290274 0.961041 0.25" rpy="0 0 0"/><geometry><box size="0.481712 0.525913 0.5"/></geometry></collision>
    <visual name="box_026"><origin xyz="3.918285 3.384169 0.25" rpy="0 0 0.830503"/><geometry><box size="0.30497 0.473301 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_026"><origin xyz="3.918285 3.384169 0.25" rpy="0 0 0.830503"/><geometry><box size="0.30497 0.473301 0.5"/></geometry></collision>
    <visual name="box_027"><origin xyz="2.177634 8.709787 0.25" rpy="0 0 0"/><geometry><box size="0.36906 0.755962 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_027"><origin xyz="2.177634 8.709787 0.25" rpy="0 0 0"/><geometry><box size="0.36906 0.755962 0.5"/></geometry></collision>
    <visual name="cylinder_028"><origin xyz="5.363311 2.286034 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.22727" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_028"><origin xyz="5.363311 2.286034 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.22727" length="0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="6.175978 3.230128 0.25" rpy="0 0 0"/><geometry><box size="0.547887 0.490463 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="6.175978 3.230128 0.25" rpy="0 0 0"/><geometry><box size="0.547887 0.490463 0.5"/></geometry></collision>
    <visual name="cylinder_030"><origin xyz="3.397101 5.514899 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.228808" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_030"><origin xyz="3.397101 5.514899 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.228808" length="0.5"/></geometry></collision>
    <visual name="cylinder_031"><origin xyz="8.045755 4.671074 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.174364" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_031"><origin xyz="8.045755 4.671074 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.174364" length="0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="8.963587 5.737693 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.181986" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="8.963587 5.737693 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.181986" length="0.5"/></geometry></collision>
    <visual name="cylinder_033"><origin xyz="8.387125 1.001027 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.38878" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_033"><origin xyz="8.387125 1.001027 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.38878" length="0.5"/></geometry></collision>
    <visual name="box_034"><origin xyz="5.157323 4.038688 0.25" rpy="0 0 0"/><geometry><box size="0.414141 0.534908 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_034"><origin xyz="5.157323 4.038688 0.25" rpy="0 0 0"/><geometry><box size="0.414141 0.534908 0.5"/></geometry></collision>
    <visual name="box_035"><origin xyz="2.235619 5.850329 0.25" rpy="0 0 0"/><geometry><box size="0.537998 0.710498 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_035"><origin xyz="2.235619 5.850329 0.25" rpy="0 0 0"/><geometry><box size="0.537998 0.710498 0.5"/></geometry></collision>
    <visual name="cylinder_036"><origin xyz="4.724807 7.339911 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.244108" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_036"><origin xyz="4.724807 7.339911 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.244108" length="0.5"/></geometry></collision>
    <visual name="box_037"><origin xyz="6.446685 5.468886 0.25" rpy="0 0 1.71276"/><geometry><box size="0.331233 0.85929 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_037"><origin xyz="6.446685 5.468886 0.25" rpy="0 0 1.71276"/><geometry><box size="0.331233 0.85929 0.5"/></geometry></collision>
    <visual name="cylinder_038"><origin xyz="7.320844 3.538833 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.150139" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_038"><origin xyz="7.320844 3.538833 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.150139" length="0.5"/></geometry></collision>
    <visual name="cylinder_039"><origin xyz="7.027362 1.520987 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.219207" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_039"><origin xyz="7.027362 1.520987 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.219207" length="0.5"/></geometry></collision>
    <visual name="cylinder_040"><origin xyz="9.124912 6.793638 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.223329" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_040"><origin xyz="9.124912 6.793638 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.223329" length="0.5"/></geometry></collision>
    <visual name="cylinder_041"><origin xyz="5.459996 8.271456 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.201504" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_041"><origin xyz="5.459996 8.271456 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.201504" length="0.5"/></geometry></collision>
    <visual name="cylinder_042"><origin xyz="8.957215 4.179561 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.175229" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_042"><origin xyz="8.957215 4.179561 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.175229" length="0.5"/></geometry></collision>
  </link>
</robot>
