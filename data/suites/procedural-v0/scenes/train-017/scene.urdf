<?xml version="1.0"?>
<!-- scenebench scene train-017 (clutter-v0, seed 17, hash 65c962e85f301eb9) -->
<robot name="scene_train-017">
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
    <visual name="box_004"><origin xyz="8.381733 1.677536 0.25" rpy="0 0 0"/><geometry><box size="0.450459 0.570077 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="8.381733 1.677536 0.25" rpy="0 0 0"/><geometry><box size="0.450459 0.570077 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="4.296012 6.091162 0.25" rpy="0 0 0.798093"/><geometry><box size="0.722902 0.358616 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="4.296012 6.091162 0.25" rpy="0 0 0.798093"/><geometry><box size="0.722902 0.358616 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.090983 3.61159 0.25" rpy="0 0 0"/><geometry><box size="0.993746 0.696038 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.090983 3.61159 0.25" rpy="0 0 0"/><geometry><box size="0.993746 0.696038 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="2.421089 6.555234 0.25" rpy="0 0 0"/><geometry><box size="0.495365 0.740943 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="2.421089 6.555234 0.25" rpy="0 0 0"/><geometry><box size="0.495365 0.740943 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="8.34668 3.509917 0.25" rpy="0 0 0"/><geometry><box size="0.315439 0.459585 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="8.34668 3.509917 0.25" rpy="0 0 0"/><geometry><box size="0.315439 0.459585 0.5"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="0.919841 2.538434 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.223302" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="0.919841 2.538434 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.223302" length="0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="2.361126 2.049466 0.25" rpy="0 0 0"/><geometry><box size="0.715294 0.789525 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="2.361126 2.049466 0.25" rpy="0 0 0"/><geometry><box size="0.715294 0.789525 0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="7.256198 6.1884 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.260426" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="7.256198 6.1884 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.260426" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="2.652449 8.554313 0.25" rpy="0 0 0"/><geometry><box size="0.932696 0.681484 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="2.652449 8.554313 0.25" rpy="0 0 0"/><geometry><box size="0.932696 0.681484 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="5.185408 0.862029 0.25" rpy="0 0 0"/><geometry><box size="0.610697 0.487284 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="5.185408 0.862029 0.25" rpy="0 0 0"/><geometry><box size="0.610697 0.487284 0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="3.67907 7.566388 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.36471" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="3.67907 7.566388 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.36471" length="0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="6.980215 7.473344 0.25" rpy="0 0 0.030386"/><geometry><box size="0.58493 0.625977 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="6.980215 7.473344 0.25" rpy="0 0 0.030386"/><geometry><box size="0.58493 0.625977 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="3.873759 1.113366 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.369406" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="3.873759 1.113366 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.369406" length="0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="6.895781 3.678021 0.25" rpy="0 0 0"/><geometry><box size="0.447524 0.524218 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="6.895781 3.678021 0.25" rpy="0 0 0"/><geometry><box size="0.447524 0.524218 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="0.725208 6.21201 0.25" rpy="0 0 0"/><geometry><box size="0.419052 0.676669 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="0.725208 6.21201 0.25" rpy="0 0 0"/><geometry><box size="0.419052 0.676669 0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="5.224632 5.700816 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.182943" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="5.224632 5.700816 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.182943" length="0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="8.745519 8.389868 0.25" rpy="0 0 0"/><geometry><box size="0.95206 0.773434 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="8.745519 8.389868 0.25" rpy="0 0 0"/><geometry><box size="0.95206 0.773434 0.5"/></geometry></collision>
    <visual name="cylinder_021"><origin xyz="5.99479 1.554746 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.204777" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_021"><origin xyz="5.99479 1.554746 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.204777" length="0.5"/></geometry></collision>
    <visual name="cylinder_022"><origin xyz="5.737899 7.614354 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.189752" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_022"><origin xyz="5.737899 7.614354 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.189752" length="0.5"/></geometry></collision>
    <visual name="cylinder_023"><origin xyz="1.373735 1.474854 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.21791" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_023"><origin xyz="1.373735 1.474854 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.21791" length="0.5"/></geometry></collision>
    <visual name="box_024"><origin xyz="5.913015 4.397948 0.25" rpy="0 0 2.206363"/><geometry><box size="0.404043 0.873865 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_024"><origin xyz="5.913015 4.397948 0.25" rpy="0 0 2.206363"/><geometry><box size="0.404043 0.873865 0.5"/></geometry></collision>
    <visual name="cylinder_025"><origin xyz="5.028948 3.368546 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.387741" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_025"><origin xyz="5.028948 3.368546 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.387741" length="0.5"/></geometry></collision>
    <visual name="cylinder_026"><origin xyz="3.155699 4.758167 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.355325" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_026"><origin xyz="3.155699 4.758167 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.355325" length="0.5"/></geometry></collision>
    <visual name="box_027"><origin xyz="4.229195 8.805138 0.25" rpy="0 0 0"/><geometry><box size="0.482085 0.926469 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_027"><origin xyz="4.229195 8.805138 0.25" rpy="0 0 0"/><geometry><box size="0.482085 0.926469 0.5"/></geometry></collision>
    <visual name="cylinder_028"><origin xyz="0.932719 3.684806 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.251752" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_028"><origin xyz="0.932719 3.684806 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.251752" length="0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="5.909376 8.888146 0.25" rpy="0 0 0"/><geometry><box size="0.376997 0.766969 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="5.909376 8.888146 0.25" rpy="0 0 0"/><geometry><box size="0.376997 0.766969 0.5"/></geometry></collision>
    <visual name="cylinder_030"><origin xyz="8.345429 5.65155 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.294871" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_030"><origin xyz="8.345429 5.65155 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.294871" length="0.5"/></geometry></collision>
    <visual name="cylinder_031"><origin xyz="8.804576 4.570145 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.281165" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_031"><origin xyz="8.804576 4.570145 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.281165" length="0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="7.052361 8.5125 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.151086" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="7.052361 8.5125 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.151086" length="0.5"/></geometry></collision>
    <visual name="cylinder_033"><origin xyz="7.557292 9.201529 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.292657" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_033"><origin xyz="7.557292 9.201529 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.292657" length="0.5"/></geometry></collision>
    <visual name="box_034"><origin xyz="5.315833 2.259328 0.25" rpy="0 0 0.350125"/><geometry><box size="0.429273 0.331318 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_034"><origin xyz="5.315833 2.259328 0.25" rpy="0 0 0.350125"/><geometry><box size="0.429273 0.331318 0.5"/></geometry></collision>
    <visual name="cylinder_035"><origin xyz="5.277913 6.622477 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.238525" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_035"><origin xyz="5.277913 6.622477 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.238525" length="0.5"/></geometry></collision>
    <visual name="box_036"><origin xyz="1.842179 4.88825 0.25" rpy="0 0 0"/><geometry><box size="0.916966 0.541912 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_036"><origin xyz="1.842179 4.88825 0.25" rpy="0 0 0"/><geometry><box size="0.916966 0.541912 0.5"/></geometry></collision>
    <visual name="box_037"><origin xyz="1.198288 7.878626 0.25" rpy="0 0 0"/><geometry><box size="0.884938 0.344408 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_037"><origin xyz="1.198288 7.878626 0.25" rpy="0 0 0"/><geometry><box size="0.884938 0.344408 0.5"/></geometry></collision>
    <visual name="cylinder_038"><origin xyz="6.051593 6.248917 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.167541" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_038"><origin xyz="6.051593 6.248917 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.167541" length="0.5"/></geometry></collision>
    <visual name="box_039"><origin xyz="3.981226 2.661326 0.25" rpy="0 0 0"/><geometry><box size="0.682893 0.501528 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_039"><origin xyz="3.981226 2.661326 0.25" rpy="0 0 0"/><geometry><box size="0.682893 0.501528 0.5"/></geometry></collision>
    <visual name="box_040"><origin xyz="6.870477 0.752836 0.25" rpy="0 0 0"/><geometry><box size="0.746937 0.428933 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_040"><origin xyz="6.870477 0.752836 0.25" rpy="0 0 0"/><geometry><box size="0.746937 0.428933 0.5"/></geometry></collision>
    <visual name="cylinder_041"><origin xyz="7.286071 2.673712 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.267777" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_041"><origin xyz="7.286071 2.673712 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.267777" length="0.5"/></geometry></collision>
  </link>
</robot>
