<?xml version="1.0"?>
<!-- scenebench scene test-039 (mixed-v0, seed 20039, hash dee619ebfdc5aa24) -->
<robot name="scene_test-039">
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
    <visual name="wall_004"><origin xyz="2.801209 5.072937 0.25" rpy="0 0 0"/><geometry><box size="5.402418 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="2.801209 5.072937 0.25" rpy="0 0 0"/><geometry><box size="5.402418 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="8.201209 5.072937 0.25" rpy="0 0 0"/><geometry><box size="3.397582 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="8.201209 5.072937 0.25" rpy="0 0 0"/><geometry><box size="3.397582 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="5.330556 7.117114 0.25" rpy="0 0 0"/><geometry><box size="0.526807 0.450704 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="5.330556 7.117114 0.25" rpy="0 0 0"/><geometry><box size="0.526807 0.450704 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="4.245885 7.076874 0.25" rpy="0 0 0"/><geometry><box size="0.565217 0.808167 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="4.245885 7.076874 0.25" rpy="0 0 0"/><geometry><box size="0.565217 0.808167 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="1.588036 4.033936 0.25" rpy="0 0 0"/><geometry><box size="0.740926 0.611393 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="1.588036 4.033936 0.25" rpy="0 0 0"/><geometry><box size="0.740926 0.611393 0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="1.446247 8.782239 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.318919" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="1.446247 8.782239 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.318919" length="0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="1.845704 7.014131 0.25" rpy="0 0 0"/><geometry><box size="0.527715 0.632009 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="1.845704 7.014131 0.25" rpy="0 0 0"/><geometry><box size="0.527715 0.632009 0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="3.229167 7.463315 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.199613" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="3.229167 7.463315 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.199613" length="0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="6.97838 2.194619 0.25" rpy="0 0 2.888175"/><geometry><box size="0.341922 0.559899 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="6.97838 2.194619 0.25" rpy="0 0 2.888175"/><geometry><box size="0.341922 0.559899 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="6.087383 6.059984 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.241943" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="6.087383 6.059984 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.241943" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="7.925842 8.870974 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063929" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="7.925842 8.870974 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063929" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="3.470398 8.704085 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064493" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="3.470398 8.704085 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064493" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="4.993515 1.889814 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043749" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="4.993515 1.889814 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043749" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="7.132258 8.450769 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027988" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="7.132258 8.450769 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027988" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="7.331288 7.24445 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039485" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="7.331288 7.24445 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039485" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="8.314112 0.995101 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068158" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="8.314112 0.995101 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068158" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="4.700129 6.113999 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026255" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="4.700129 6.113999 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026255" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="3.09162 3.022021 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060393" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="3.09162 3.022021 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060393" length="0.5"/></geometry></collision>
  </link>
</robot>
