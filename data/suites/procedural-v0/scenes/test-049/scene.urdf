<?xml version="1.0"?>
<!-- scenebench scene test-049 (clutter-v0, seed 20049, hash e21e01220cfed67a) -->
<robot name="scene_test-049">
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
    <visual name="cylinder_004"><origin xyz="1.192447 5.690916 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.365325" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_004"><origin xyz="1.192447 5.690916 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.365325" length="0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.248192 2.68523 0.25" rpy="0 0 0"/><geometry><box size="0.98406 0.740635 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.248192 2.68523 0.25" rpy="0 0 0"/><geometry><box size="0.98406 0.740635 0.5"/></geometry></collision>
    <visual name="cylinder_006"><origin xyz="5.757312 7.975653 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.355332" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_006"><origin xyz="5.757312 7.975653 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.355332" length="0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="3.868159 7.832145 0.25" rpy="0 0 1.720863"/><geometry><box size="0.328421 0.495643 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="3.868159 7.832145 0.25" rpy="0 0 1.720863"/><geometry><box size="0.328421 0.495643 0.5"/></geometry></collision>
    <visual name="cylinder_008"><origin xyz="2.825264 1.128062 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.363535" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_008"><origin xyz="2.825264 1.128062 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.363535" length="0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="6.373398 1.751253 0.25" rpy="0 0 0"/><geometry><box size="0.420384 0.513102 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="6.373398 1.751253 0.25" rpy="0 0 0"/><geometry><box size="0.420384 0.513102 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="5.37286 5.52095 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.369276" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="5.37286 5.52095 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.369276" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="3.661299 3.434652 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.252731" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="3.661299 3.434652 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.252731" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="5.943183 3.937313 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.31705" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="5.943183 3.937313 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.31705" length="0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="8.548203 8.239034 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.278985" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="8.548203 8.239034 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.278985" length="0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="7.491138 6.835287 0.25" rpy="0 0 0.535825"/><geometry><box size="0.866598 0.808886 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="7.491138 6.835287 0.25" rpy="0 0 0.535825"/><geometry><box size="0.866598 0.808886 0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="1.920879 8.169293 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.221637" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="1.920879 8.169293 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.221637" length="0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="2.561746 5.111057 0.25" rpy="0 0 0"/><geometry><box size="0.396076 0.851653 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="2.561746 5.111057 0.25" rpy="0 0 0"/><geometry><box size="0.396076 0.851653 0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="8.443916 2.51297 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.171506" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="8.443916 2.51297 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.171506" length="0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="7.730591 4.251597 0.25" rpy="0 0 0"/><geometry><box size="0.44965 0.962107 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="7.730591 4.251597 0.25" rpy="0 0 0"/><geometry><box size="0.44965 0.962107 0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="6.674362 5.82503 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.157744" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="6.674362 5.82503 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.157744" length="0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="7.471706 1.298509 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.228892" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="7.471706 1.298509 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.228892" length="0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="5.742996 9.152189 0.25" rpy="0 0 0"/><geometry><box size="0.534079 0.449679 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="5.742996 9.152189 0.25" rpy="0 0 0"/><geometry><box size="0.534079 0.449679 0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="4.625354 2.88502 0.25" rpy="0 0 0.699417"/><geometry><box size="0.913905 0.305171 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="4.625354 2.88502 0.25" rpy="0 0 0.699417"/><geometry><box size="0.913905 0.305171 0.5"/></geometry></collision>
  </link>
</robot>
