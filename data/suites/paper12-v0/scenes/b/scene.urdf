<?xml version="1.0"?>
<!-- scenebench scene b (clutter-v0, seed 1201, hash af642325fb5a89a6) -->
<robot name="scene_b">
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
    <visual name="cylinder_004"><origin xyz="4.459799 2.041187 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.252866" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_004"><origin xyz="4.459799 2.041187 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.252866" length="0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="5.241991 5.853862 0.25" rpy="0 0 0"/><geometry><box size="0.529735 0.426791 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="5.241991 5.853862 0.25" rpy="0 0 0"/><geometry><box size="0.529735 0.426791 0.5"/></geometry></collision>
    <visual name="cylinder_006"><origin xyz="7.574672 7.56302 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.292184" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_006"><origin xyz="7.574672 7.56302 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.292184" length="0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="2.619681 3.441304 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.166857" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="2.619681 3.441304 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.166857" length="0.5"/></geometry></collision>
    <visual name="cylinder_008"><origin xyz="4.006596 2.95836 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.1747" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_008"><origin xyz="4.006596 2.95836 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.1747" length="0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.64468 1.846814 0.25" rpy="0 0 0"/><geometry><box size="0.633788 0.67933 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.64468 1.846814 0.25" rpy="0 0 0"/><geometry><box size="0.633788 0.67933 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="8.594556 6.061449 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.16432" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="8.594556 6.061449 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.16432" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="1.079456 2.611575 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.173153" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="1.079456 2.611575 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.173153" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="7.529198 3.493828 0.25" rpy="0 0 0.636197"/><geometry><box size="0.591018 0.549959 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="7.529198 3.493828 0.25" rpy="0 0 0.636197"/><geometry><box size="0.591018 0.549959 0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="7.42079 1.945903 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.268412" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="7.42079 1.945903 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.268412" length="0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="6.951829 4.899917 0.25" rpy="0 0 0"/><geometry><box size="0.684109 0.403616 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="6.951829 4.899917 0.25" rpy="0 0 0"/><geometry><box size="0.684109 0.403616 0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="1.337427 7.633273 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.333498" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="1.337427 7.633273 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.333498" length="0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="3.374075 4.284687 0.25" rpy="0 0 0.772785"/><geometry><box size="0.593625 0.689275 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="3.374075 4.284687 0.25" rpy="0 0 0.772785"/><geometry><box size="0.593625 0.689275 0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="1.367044 4.325953 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.191282" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="1.367044 4.325953 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.191282" length="0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="5.041807 0.954464 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.204834" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="5.041807 0.954464 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.204834" length="0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="2.610201 0.996744 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.353466" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="2.610201 0.996744 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.353466" length="0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="2.120395 8.944839 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.234972" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="2.120395 8.944839 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.234972" length="0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="9.091188 4.213876 0.25" rpy="0 0 0"/><geometry><box size="0.483761 0.702125 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="9.091188 4.213876 0.25" rpy="0 0 0"/><geometry><box size="0.483761 0.702125 0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="3.299151 7.947927 0.25" rpy="0 0 1.194237"/><geometry><box size="0.390225 0.662577 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="3.299151 7.947927 0.25" rpy="0 0 1.194237"/><geometry><box size="0.390225 0.662577 0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="6.182952 1.033404 0.25" rpy="0 0 0"/><geometry><box size="0.695312 0.76045 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="6.182952 1.033404 0.25" rpy="0 0 0"/><geometry><box size="0.695312 0.76045 0.5"/></geometry></collision>
    <visual name="cylinder_024"><origin xyz="6.195553 3.575349 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.167976" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_024"><origin xyz="6.195553 3.575349 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.167976" length="0.5"/></geometry></collision>
    <visual name="cylinder_025"><origin xyz="5.697808 6.916334 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.329865" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_025"><origin xyz="5.697808 6.916334 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.329865" length="0.5"/></geometry></collision>
    <visual name="cylinder_026"><origin xyz="3.437312 6.807142 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.306004" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_026"><origin xyz="3.437312 6.807142 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.306004" length="0.5"/></geometry></collision>
    <visual name="cylinder_027"><origin xyz="6.866386 8.800653 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.351919" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_027"><origin xyz="6.866386 8.800653 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.351919" length="0.5"/></geometry></collision>
    <visual name="cylinder_028"><origin xyz="4.209153 9.114048 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.1716" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_028"><origin xyz="4.209153 9.114048 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.1716" length="0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="4.280653 5.271379 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.194034" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="4.280653 5.271379 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.194034" length="0.5"/></geometry></collision>
    <visual name="cylinder_030"><origin xyz="5.329327 2.735393 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.198839" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_030"><origin xyz="5.329327 2.735393 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.198839" length="0.5"/></geometry></collision>
    <visual name="cylinder_031"><origin xyz="5.348918 3.881275 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.181843" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_031"><origin xyz="5.348918 3.881275 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.181843" length="0.5"/></geometry></collision>
    <visual name="box_032"><origin xyz="8.834238 7.093459 0.25" rpy="0 0 2.069557"/><geometry><box size="0.589481 0.487288 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_032"><origin xyz="8.834238 7.093459 0.25" rpy="0 0 2.069557"/><geometry><box size="0.589481 0.487288 0.5"/></geometry></collision>
    <visual name="box_033"><origin xyz="2.479922 6.03588 0.25" rpy="0 0 0"/><geometry><box size="0.376549 0.564723 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_033"><origin xyz="2.479922 6.03588 0.25" rpy="0 0 0"/><geometry><box size="0.376549 0.564723 0.5"/></geometry></collision>
    <visual name="cylinder_034"><origin xyz="1.165531 5.236163 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.22502" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_034"><origin xyz="1.165531 5.236163 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.22502" length="0.5"/></geometry></collision>
    <visual name="cylinder_035"><origin xyz="1.105981 1.05141 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.187953" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_035"><origin xyz="1.105981 1.05141 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.187953" length="0.5"/></geometry></collision>
    <visual name="box_036"><origin xyz="5.534326 8.50748 0.25" rpy="0 0 0"/><geometry><box size="0.875412 0.704519 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_036"><origin xyz="5.534326 8.50748 0.25" rpy="0 0 0"/><geometry><box size="0.875412 0.704519 0.5"/></geometry></collision>
    <visual name="box_037"><origin xyz="9.188091 8.448884 0.25" rpy="0 0 0"/><geometry><box size="0.306862 0.807644 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_037"><origin xyz="9.188091 8.448884 0.25" rpy="0 0 0"/><geometry><box size="0.306862 0.807644 0.5"/></geometry></collision>
    <visual name="box_038"><origin xyz="7.652198 6.41965 0.25" rpy="0 0 0"/><geometry><box size="0.505008 0.64005 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_038"><origin xyz="7.652198 6.41965 0.25" rpy="0 0 0"/><geometry><box size="0.505008 0.64005 0.5"/></geometry></collision>
    <visual name="cylinder_039"><origin xyz="8.258955 5.197988 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.194226" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_039"><origin xyz="8.258955 5.197988 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.194226" length="0.5"/></geometry></collision>
    <visual name="cylinder_040"><origin xyz="7.286287 0.77818 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.16321" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_040"><origin xyz="7.286287 0.77818 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.16321" length="0.5"/></geometry></collision>
    <visual name="box_041"><origin xyz="1.210027 6.180537 0.25" rpy="0 0 0"/><geometry><box size="0.627796 0.343633 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_041"><origin xyz="1.210027 6.180537 0.25" rpy="0 0 0"/><geometry><box size="0.627796 0.343633 0.5"/></geometry></collision>
    <visual name="cylinder_042"><origin xyz="8.244906 8.381865 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.240777" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_042"><origin xyz="8.244906 8.381865 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.240777" length="0.5"/></geometry></collision>
    <visual name="box_043"><origin xyz="3.354693 2.165134 0.25" rpy="0 0 0"/><geometry><box size="0.324389 0.365628 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_043"><origin xyz="3.354693 2.165134 0.25" rpy="0 0 0"/><geometry><box size="0.324389 0.365628 0.5"/></geometry></collision>
    <visual name="box_044"><origin xyz="1.962947 2.435483 0.25" rpy="0 0 0"/><geometry><box size="0.377453 0.719441 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_044"><origin xyz="1.962947 2.435483 0.25" rpy="0 0 0"/><geometry><box size="0.377453 0.719441 0.5"/></geometry></collision>
    <visual name="cylinder_045"><origin xyz="8.474595 2.957572 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.224914" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_045"><origin xyz="8.474595 2.957572 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.224914" length="0.5"/></geometry></collision>
  </link>
</robot>
