<?xml version="1.0"?>
<!-- scenebench scene test-009 (clutter-v0, seed 20009, hash dc726453701a2685) -->
<robot name="scene_test-009">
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
    <visual name="box_004"><origin xyz="3.527889 3.888746 0.25" rpy="0 0 0.71472"/><geometry><box size="0.378321 0.359825 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="3.527889 3.888746 0.25" rpy="0 0 0.71472"/><geometry><box size="0.378321 0.359825 0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="2.970373 9.172387 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.152159" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="2.970373 9.172387 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.152159" length="0.5"/></geometry></collision>
    <visual name="cylinder_006"><origin xyz="6.951875 8.37002 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.378867" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_006"><origin xyz="6.951875 8.37002 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.378867" length="0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="7.219574 1.523895 0.25" rpy="0 0 0"/><geometry><box size="0.637005 0.454231 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="7.219574 1.523895 0.25" rpy="0 0 0"/><geometry><box size="0.637005 0.454231 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="2.180789 6.034599 0.25" rpy="0 0 3.02127"/><geometry><box size="0.954516 0.456255 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="2.180789 6.034599 0.25" rpy="0 0 3.02127"/><geometry><box size="0.954516 0.456255 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.603449 6.020251 0.25" rpy="0 0 2.940021"/><geometry><box size="0.836656 0.470401 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.603449 6.020251 0.25" rpy="0 0 2.940021"/><geometry><box size="0.836656 0.470401 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="4.566918 6.061504 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.369835" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="4.566918 6.061504 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.369835" length="0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="4.665209 3.307571 0.25" rpy="0 0 0"/><geometry><box size="0.945605 0.41397 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="4.665209 3.307571 0.25" rpy="0 0 0"/><geometry><box size="0.945605 0.41397 0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="3.74068 8.108116 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.308484" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="3.74068 8.108116 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.308484" length="0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="6.108591 6.284992 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.370382" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="6.108591 6.284992 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.370382" length="0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="8.448155 8.852916 0.25" rpy="0 0 0"/><geometry><box size="0.971621 0.492091 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="8.448155 8.852916 0.25" rpy="0 0 0"/><geometry><box size="0.971621 0.492091 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="1.275736 4.650947 0.25" rpy="0 0 0"/><geometry><box size="0.423343 0.83716 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="1.275736 4.650947 0.25" rpy="0 0 0"/><geometry><box size="0.423343 0.83716 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="2.47092 7.166179 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.306874" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="2.47092 7.166179 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.306874" length="0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="1.818405 2.736915 0.25" rpy="0 0 0.386265"/><geometry><box size="0.904205 0.422375 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="1.818405 2.736915 0.25" rpy="0 0 0.386265"/><geometry><box size="0.904205 0.422375 0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="6.855716 5.097938 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.266702" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="6.855716 5.097938 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.266702" length="0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="8.785292 1.708975 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.273993" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="8.785292 1.708975 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.273993" length="0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="8.937045 7.138261 0.25" rpy="0 0 0"/><geometry><box size="0.845482 0.672369 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="8.937045 7.138261 0.25" rpy="0 0 0"/><geometry><box size="0.845482 0.672369 0.5"/></geometry></collision>
    <visual name="cylinder_021"><origin xyz="8.281923 3.879436 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.169587" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_021"><origin xyz="8.281923 3.879436 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.169587" length="0.5"/></geometry></collision>
    <visual name="cylinder_022"><origin xyz="6.205759 3.953431 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.155558" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_022"><origin xyz="6.205759 3.953431 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.155558" length="0.5"/></geometry></collision>
    <visual name="cylinder_023"><origin xyz="2.90331 1.595443 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.182442" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_023"><origin xyz="2.90331 1.595443 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.182442" length="0.5"/></geometry></collision>
    <visual name="box_024"><origin xyz="5.191462 1.986287 0.25" rpy="0 0 0.423736"/><geometry><box size="0.471338 0.458204 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_024"><origin xyz="5.191462 1.986287 0.25" rpy="0 0 0.423736"/><geometry><box size="0.471338 0.458204 0.5"/></geometry></collision>
    <visual name="box_025"><origin xyz="3.967424 4.892519 0.25" rpy="0 0 2.938103"/><geometry><box size="0.768041 0.502936 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_025"><origin xyz="3.967424 4.892519 0.25" rpy="0 0 2.938103"/><geometry><box size="0.768041 0.502936 0.5"/></geometry></collision>
    <visual name="cylinder_026"><origin xyz="5.364022 8.721352 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.393718" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_026"><origin xyz="5.364022 8.721352 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.393718" length="0.5"/></geometry></collision>
    <visual name="box_027"><origin xyz="0.817872 7.568674 0.25" rpy="0 0 0"/><geometry><box size="0.412001 0.552045 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_027"><origin xyz="0.817872 7.568674 0.25" rpy="0 0 0"/><geometry><box size="0.412001 0.552045 0.5"/></geometry></collision>
    <visual name="cylinder_028"><origin xyz="2.034629 1.725833 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.194577" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_028"><origin xyz="2.034629 1.725833 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.194577" length="0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="6.801589 2.99046 0.25" rpy="0 0 0"/><geometry><box size="0.980019 0.437359 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="6.801589 2.99046 0.25" rpy="0 0 0"/><geometry><box size="0.980019 0.437359 0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="5.373743 7.278254 0.25" rpy="0 0 0"/><geometry><box size="0.370404 0.583686 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="5.373743 7.278254 0.25" rpy="0 0 0"/><geometry><box size="0.370404 0.583686 0.5"/></geometry></collision>
    <visual name="cylinder_031"><origin xyz="9.031198 3.062295 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.192966" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_031"><origin xyz="9.031198 3.062295 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.192966" length="0.5"/></geometry></collision>
    <visual name="box_032"><origin xyz="7.437334 7.284895 0.25" rpy="0 0 2.324603"/><geometry><box size="0.48215 0.769859 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_032"><origin xyz="7.437334 7.284895 0.25" rpy="0 0 2.324603"/><geometry><box size="0.48215 0.769859 0.5"/></geometry></collision>
    <visual name="cylinder_033"><origin xyz="2.130327 9.123863 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.187549" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_033"><origin xyz="2.130327 9.123863 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.187549" length="0.5"/></geometry></collision>
    <visual name="cylinder_034"><origin xyz="0.962412 0.996454 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.183792" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_034"><origin xyz="0.962412 0.996454 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.183792" length="0.5"/></geometry></collision>
    <visual name="cylinder_035"><origin xyz="4.332035 0.909724 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.289548" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_035"><origin xyz="4.332035 0.909724 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.289548" length="0.5"/></geometry></collision>
    <visual name="cylinder_036"><origin xyz="3.662518 2.274 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.197357" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_036"><origin xyz="3.662518 2.274 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.197357" length="0.5"/></geometry></collision>
    <visual name="cylinder_037"><origin xyz="0.933883 8.792221 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.251072" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_037"><origin xyz="0.933883 8.792221 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.251072" length="0.5"/></geometry></collision>
    <visual name="box_038"><origin xyz="9.136792 4.821761 0.25" rpy="0 0 0"/><geometry><box size="0.466176 0.300933 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_038"><origin xyz="9.136792 4.821761 0.25" rpy="0 0 0"/><geometry><box size="0.466176 0.300933 0.5"/></geometry></collision>
  </link>
</robot>
