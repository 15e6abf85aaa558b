<?xml version="1.0"?>
<!-- scenebench scene train-010 (small-obstacles-v0, seed 10, hash 73d95e89390bee0f) -->
<robot name="scene_train-010">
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
    <visual name="box_004"><origin xyz="1.432012 6.852558 0.25" rpy="0 0 3.006272"/><geometry><box size="0.905049 0.655305 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.432012 6.852558 0.25" rpy="0 0 3.006272"/><geometry><box size="0.905049 0.655305 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="8.188262 3.41451 0.25" rpy="0 0 2.598424"/><geometry><box size="0.745456 0.851981 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="8.188262 3.41451 0.25" rpy="0 0 2.598424"/><geometry><box size="0.745456 0.851981 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="9.247697 1.520948 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062279" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="9.247697 1.520948 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062279" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="1.465644 8.983982 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036306" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="1.465644 8.983982 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036306" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="5.174775 3.260251 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039122" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="5.174775 3.260251 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039122" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="6.037477 3.370892 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058932" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="6.037477 3.370892 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058932" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="1.613366 2.5478 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068495" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="1.613366 2.5478 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068495" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="5.983605 2.667434 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032471" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="5.983605 2.667434 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032471" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="6.460975 8.308125 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063802" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="6.460975 8.308125 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063802" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="3.427253 1.555974 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047851" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="3.427253 1.555974 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047851" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="4.391071 5.727332 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043663" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="4.391071 5.727332 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043663" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="6.311486 1.223515 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036655" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="6.311486 1.223515 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036655" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="8.361063 7.89769 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047842" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="8.361063 7.89769 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047842" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="7.338973 5.768859 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047537" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="7.338973 5.768859 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047537" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="2.756039 8.573111 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028433" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="2.756039 8.573111 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028433" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="8.103998 8.741983 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046176" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="8.103998 8.741983 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046176" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="5.482223 1.990196 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041661" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="5.482223 1.990196 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041661" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="2.819741 4.584078 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058742" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="2.819741 4.584078 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058742" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="6.801546 5.231409 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048219" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="6.801546 5.231409 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048219" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="3.033468 6.455959 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028236" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="3.033468 6.455959 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028236" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="7.053698 7.857882 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027216" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="7.053698 7.857882 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027216" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="7.847032 5.309697 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025652" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="7.847032 5.309697 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025652" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="4.015017 3.754139 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046449" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="4.015017 3.754139 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046449" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="1.186361 8.235538 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069423" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="1.186361 8.235538 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069423" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="3.780701 7.207816 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062084" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="3.780701 7.207816 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062084" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="4.411001 8.486422 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07394" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="4.411001 8.486422 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07394" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="7.809792 9.361572 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050815" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="7.809792 9.361572 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050815" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="7.730889 1.903311 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035311" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="7.730889 1.903311 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035311" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="8.376621 1.431495 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067783" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="8.376621 1.431495 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067783" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="5.75702 3.882841 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049087" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="5.75702 3.882841 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049087" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="3.984873 3.021092 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0732" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="3.984873 3.021092 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0732" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="4.137311 4.975148 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067335" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="4.137311 4.975148 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067335" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="0.855942 1.098816 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073705" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="0.855942 1.098816 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073705" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="6.759582 3.671665 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073962" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="6.759582 3.671665 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073962" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="5.001749 4.553792 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03594" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="5.001749 4.553792 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03594" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="3.691605 9.357305 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054052" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="3.691605 9.357305 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054052" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="1.327738 5.35482 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042923" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="1.327738 5.35482 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042923" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="1.153161 3.540975 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035556" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="1.153161 3.540975 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035556" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="8.010984 7.050765 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039835" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="8.010984 7.050765 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039835" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="2.240394 3.329901 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050893" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="2.240394 3.329901 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050893" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="9.35943 3.991705 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069486" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="9.35943 3.991705 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069486" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="0.810126 2.695962 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071545" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="0.810126 2.695962 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071545" length="0.5"/></geometry></collision>
  </link>
</robot>
