<?xml version="1.0"?>
<!-- scenebench scene dev-034 (small-obstacles-v0, seed 10034, hash b7db2ff96153bf9c) -->
<robot name="scene_dev-034">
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
    <visual name="box_004"><origin xyz="5.701637 5.080328 0.25" rpy="0 0 0.02456"/><geometry><box size="0.754034 0.803705 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.701637 5.080328 0.25" rpy="0 0 0.02456"/><geometry><box size="0.754034 0.803705 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="6.398769 8.396969 0.25" rpy="0 0 0.88896"/><geometry><box size="0.472907 0.672813 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="6.398769 8.396969 0.25" rpy="0 0 0.88896"/><geometry><box size="0.472907 0.672813 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="2.549955 6.386829 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03876" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="2.549955 6.386829 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03876" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="0.939593 7.215277 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057869" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="0.939593 7.215277 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057869" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="8.862738 0.814118 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070152" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="8.862738 0.814118 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070152" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="2.45352 8.662172 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065807" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="2.45352 8.662172 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065807" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="2.104076 5.534109 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064142" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="2.104076 5.534109 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064142" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="2.187716 7.863382 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034811" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="2.187716 7.863382 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034811" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="3.674681 2.872824 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050767" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="3.674681 2.872824 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050767" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="2.271471 3.426138 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050035" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="2.271471 3.426138 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050035" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="5.900432 7.752175 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062901" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="5.900432 7.752175 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062901" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="2.953379 2.191138 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034588" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="2.953379 2.191138 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034588" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="9.308139 7.444237 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042506" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="9.308139 7.444237 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042506" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="4.403165 6.163356 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067642" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="4.403165 6.163356 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067642" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="4.042578 8.115076 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033995" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="4.042578 8.115076 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033995" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="8.319195 5.603898 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038326" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="8.319195 5.603898 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038326" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="3.489337 4.079628 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04565" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="3.489337 4.079628 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04565" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="5.387637 0.611649 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056033" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="5.387637 0.611649 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056033" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="1.215309 3.910264 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044617" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="1.215309 3.910264 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044617" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="4.523124 1.895412 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041984" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="4.523124 1.895412 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041984" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="1.152936 1.760191 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065546" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="1.152936 1.760191 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065546" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="7.008605 3.187609 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047965" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="7.008605 3.187609 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047965" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="3.175582 0.675701 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060024" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="3.175582 0.675701 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060024" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="5.468752 8.784015 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047024" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="5.468752 8.784015 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047024" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="8.804409 4.649098 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07307" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="8.804409 4.649098 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07307" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="5.411308 2.196484 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067876" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="5.411308 2.196484 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067876" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="3.845373 7.503381 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073344" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="3.845373 7.503381 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073344" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="7.680116 7.934686 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052344" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="7.680116 7.934686 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052344" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="8.477024 7.259506 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02713" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="8.477024 7.259506 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02713" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="5.202327 6.192095 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071571" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="5.202327 6.192095 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071571" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="4.585233 8.384813 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066411" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="4.585233 8.384813 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066411" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="0.693972 4.256977 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057642" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="0.693972 4.256977 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057642" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="8.408822 2.326115 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065038" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="8.408822 2.326115 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065038" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="1.335736 7.921576 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048141" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="1.335736 7.921576 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048141" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="4.76449 5.735789 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038034" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="4.76449 5.735789 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038034" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="6.034682 3.269939 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052429" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="6.034682 3.269939 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052429" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="3.169525 5.699617 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070912" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="3.169525 5.699617 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070912" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="8.275943 8.77903 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066663" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="8.275943 8.77903 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066663" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="9.227786 3.067172 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052776" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="9.227786 3.067172 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052776" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="6.152011 7.14025 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057941" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="6.152011 7.14025 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057941" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="4.507598 5.106077 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056709" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="4.507598 5.106077 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056709" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="7.600009 2.077672 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053771" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="7.600009 2.077672 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053771" length="0.5"/></geometry></collision>
  </link>
</robot>
