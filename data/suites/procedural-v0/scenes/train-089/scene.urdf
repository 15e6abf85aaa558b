<?xml version="1.0"?>
<!-- scenebench scene train-089 (clutter-v0, seed 89, hash 535e8315e610a214) -->
<robot name="scene_train-089">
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
    <visual name="box_004"><origin xyz="5.742616 7.645401 0.25" rpy="0 0 1.696683"/><geometry><box size="0.930795 0.844764 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.742616 7.645401 0.25" rpy="0 0 1.696683"/><geometry><box size="0.930795 0.844764 0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="6.578434 2.999385 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.273702" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="6.578434 2.999385 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.273702" length="0.5"/></geometry></collision>
    <visual name="cylinder_006"><origin xyz="1.577491 7.436356 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.216379" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_006"><origin xyz="1.577491 7.436356 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.216379" length="0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="3.098709 7.37575 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.239718" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="3.098709 7.37575 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.239718" length="0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="3.871544 3.011539 0.25" rpy="0 0 2.857888"/><geometry><box size="0.635625 0.729676 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="3.871544 3.011539 0.25" rpy="0 0 2.857888"/><geometry><box size="0.635625 0.729676 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="3.535603 8.981129 0.25" rpy="0 0 1.293549"/><geometry><box size="0.508521 0.925631 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="3.535603 8.981129 0.25" rpy="0 0 1.293549"/><geometry><box size="0.508521 0.925631 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="1.971726 4.564798 0.25" rpy="0 0 0"/><geometry><box size="0.604335 0.370847 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="1.971726 4.564798 0.25" rpy="0 0 0"/><geometry><box size="0.604335 0.370847 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="3.085199 4.941241 0.25" rpy="0 0 2.446014"/><geometry><box size="0.357832 0.82987 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="3.085199 4.941241 0.25" rpy="0 0 2.446014"/><geometry><box size="0.357832 0.82987 0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="1.458686 1.617516 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.171107" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="1.458686 1.617516 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.171107" length="0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="9.109139 3.783679 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.227565" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="9.109139 3.783679 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.227565" length="0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="7.862758 4.322407 0.25" rpy="0 0 0"/><geometry><box size="0.730719 0.456571 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="7.862758 4.322407 0.25" rpy="0 0 0"/><geometry><box size="0.730719 0.456571 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="8.840325 8.335099 0.25" rpy="0 0 0"/><geometry><box size="0.861795 0.43197 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="8.840325 8.335099 0.25" rpy="0 0 0"/><geometry><box size="0.861795 0.43197 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="6.133699 1.68145 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.32943" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="6.133699 1.68145 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.32943" length="0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="4.360775 4.566723 0.25" rpy="0 0 0"/><geometry><box size="0.78016 0.75119 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="4.360775 4.566723 0.25" rpy="0 0 0"/><geometry><box size="0.78016 0.75119 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="6.990989 8.344793 0.25" rpy="0 0 2.471683"/><geometry><box size="0.795774 0.36026 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="6.990989 8.344793 0.25" rpy="0 0 2.471683"/><geometry><box size="0.795774 0.36026 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="7.559055 7.249508 0.25" rpy="0 0 1.777338"/><geometry><box size="0.473376 0.333834 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="7.559055 7.249508 0.25" rpy="0 0 1.777338"/><geometry><box size="0.473376 0.333834 0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="8.141103 5.373775 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.219907" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="8.141103 5.373775 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.219907" length="0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="4.734577 0.921916 0.25" rpy="0 0 0"/><geometry><box size="0.737637 0.530168 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="4.734577 0.921916 0.25" rpy="0 0 0"/><geometry><box size="0.737637 0.530168 0.5"/></geometry></collision>
    <visual name="cylinder_022"><origin xyz="5.270391 2.827798 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.230262" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_022"><origin xyz="5.270391 2.827798 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.230262" length="0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="1.187583 3.264977 0.25" rpy="0 0 0"/><geometry><box size="0.394323 0.341284 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="1.187583 3.264977 0.25" rpy="0 0 0"/><geometry><box size="0.394323 0.341284 0.5"/></geometry></collision>
    <visual name="box_024"><origin xyz="8.880225 0.956357 0.25" rpy="0 0 0"/><geometry><box size="0.694113 0.547429 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_024"><origin xyz="8.880225 0.956357 0.25" rpy="0 0 0"/><geometry><box size="0.694113 0.547429 0.5"/></geometry></collision>
    <visual name="cylinder_025"><origin xyz="9.077836 1.930181 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.193868" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_025"><origin xyz="9.077836 1.930181 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.193868" length="0.5"/></geometry></collision>
    <visual name="box_026"><origin xyz="1.893415 6.379529 0.25" rpy="0 0 0"/><geometry><box size="0.891605 0.35614 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_026"><origin xyz="1.893415 6.379529 0.25" rpy="0 0 0"/><geometry><box size="0.891605 0.35614 0.5"/></geometry></collision>
    <visual name="box_027"><origin xyz="0.793674 6.335094 0.25" rpy="0 0 3.085254"/><geometry><box size="0.330327 0.934989 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_027"><origin xyz="0.793674 6.335094 0.25" rpy="0 0 3.085254"/><geometry><box size="0.330327 0.934989 0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="7.795615 2.507485 0.25" rpy="0 0 0"/><geometry><box size="0.508865 0.925242 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="7.795615 2.507485 0.25" rpy="0 0 0"/><geometry><box size="0.508865 0.925242 0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="3.574313 1.030902 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.170974" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="3.574313 1.030902 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.170974" length="0.5"/></geometry></collision>
    <visual name="cylinder_030"><origin xyz="6.125295 4.344516 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.317265" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_030"><origin xyz="6.125295 4.344516 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.317265" length="0.5"/></geometry></collision>
    <visual name="cylinder_031"><origin xyz="8.630135 6.782823 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.312514" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_031"><origin xyz="8.630135 6.782823 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.312514" length="0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="7.191316 5.889048 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.174086" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="7.191316 5.889048 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.174086" length="0.5"/></geometry></collision>
    <visual name="cylinder_033"><origin xyz="2.301907 2.943211 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.23544" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_033"><origin xyz="2.301907 2.943211 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.23544" length="0.5"/></geometry></collision>
    <visual name="box_034"><origin xyz="1.387642 8.716627 0.25" rpy="0 0 0.687631"/><geometry><box size="0.58173 0.329562 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_034"><origin xyz="1.387642 8.716627 0.25" rpy="0 0 0.687631"/><geometry><box size="0.58173 0.329562 0.5"/></geometry></collision>
    <visual name="cylinder_035"><origin xyz="4.772448 6.528356 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.381831" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_035"><origin xyz="4.772448 6.528356 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.381831" length="0.5"/></geometry></collision>
    <visual name="cylinder_036"><origin xyz="3.33755 6.131737 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.243727" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_036"><origin xyz="3.33755 6.131737 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.243727" length="0.5"/></geometry></collision>
    <visual name="box_037"><origin xyz="2.60101 1.074067 0.25" rpy="0 0 0"/><geometry><box size="0.539301 0.79643 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_037"><origin xyz="2.60101 1.074067 0.25" rpy="0 0 0"/><geometry><box size="0.539301 0.79643 0.5"/></geometry></collision>
    <visual name="cylinder_038"><origin xyz="0.835145 0.885048 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.268954" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_038"><origin xyz="0.835145 0.885048 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.268954" length="0.5"/></geometry></collision>
    <visual name="box_039"><origin xyz="0.777132 4.336251 0.25" rpy="0 0 0"/><geometry><box size="0.42642 0.659698 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_039"><origin xyz="0.777132 4.336251 0.25" rpy="0 0 0"/><geometry><box size="0.42642 0.659698 0.5"/></geometry></collision>
    <visual name="cylinder_040"><origin xyz="5.604803 5.200291 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.236896" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_040"><origin xyz="5.604803 5.200291 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.236896" length="0.5"/></geometry></collision>
    <visual name="cylinder_041"><origin xyz="7.49195 9.062188 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.243355" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_041"><origin xyz="7.49195 9.062188 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.243355" length="0.5"/></geometry></collision>
    <visual name="box_042"><origin xyz="9.303999 5.064524 0.25" rpy="0 0 0"/><geometry><box size="0.312339 0.882224 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_042"><origin xyz="9.303999 5.064524 0.25" rpy="0 0 0"/><geometry><box size="0.312339 0.882224 0.5"/></geometry></collision>
    <visual name="cylinder_043"><origin xyz="4.744865 2.029104 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.226461" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_043"><origin xyz="4.744865 2.029104 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.226461" length="0.5"/></geometry></collision>
    <visual name="cylinder_044"><origin xyz="2.405179 5.450073 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.170511" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_044"><origin xyz="2.405179 5.450073 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.170511" length="0.5"/></geometry></collision>
    <visual name="cylinder_045"><origin xyz="5.722886 8.981283 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.161377" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_045"><origin xyz="5.722886 8.981283 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.161377" length="0.5"/></geometry></collision>
    <visual name="cylinder_046"><origin xyz="6.501155 6.611255 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.235273" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_046"><origin xyz="6.501155 6.611255 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.235273" length="0.5"/></geometry></collision>
    <visual name="box_047"><origin xyz="7.197973 0.905501 0.25" rpy="0 0 0"/><geometry><box size="0.392917 0.551591 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_047"><origin xyz="7.197973 0.905501 0.25" rpy="0 0 0"/><geometry><box size="0.392917 0.551591 0.5"/></geometry></collision>
  </link>
</robot>
