<?xml version="1.0"?>
<!-- scenebench scene train-095 (mixed-v0, seed 95, hash 5b55f8bed610fd6f) -->
<robot name="scene_train-095">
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
    <visual name="wall_004"><origin xyz="1.232026 6.215124 0.25" rpy="0 0 0"/><geometry><box size="2.264052 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="1.232026 6.215124 0.25" rpy="0 0 0"/><geometry><box size="2.264052 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="6.632026 6.215124 0.25" rpy="0 0 0"/><geometry><box size="6.535948 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="6.632026 6.215124 0.25" rpy="0 0 0"/><geometry><box size="6.535948 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="3.271556 7.203253 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.173369" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="3.271556 7.203253 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.173369" length="0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="1.183771 2.481403 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.394762" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="1.183771 2.481403 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.394762" length="0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="5.983316 8.633183 0.25" rpy="0 0 1.136506"/><geometry><box size="0.965552 0.603356 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="5.983316 8.633183 0.25" rpy="0 0 1.136506"/><geometry><box size="0.965552 0.603356 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="7.275861 7.409539 0.25" rpy="0 0 1.826371"/><geometry><box size="0.794498 0.691598 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="7.275861 7.409539 0.25" rpy="0 0 1.826371"/><geometry><box size="0.794498 0.691598 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="7.930903 2.47095 0.25" rpy="0 0 0"/><geometry><box size="0.536669 0.773282 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="7.930903 2.47095 0.25" rpy="0 0 0"/><geometry><box size="0.536669 0.773282 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="6.400042 1.785976 0.25" rpy="0 0 0"/><geometry><box size="0.437921 0.665398 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="6.400042 1.785976 0.25" rpy="0 0 0"/><geometry><box size="0.437921 0.665398 0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="8.033392 3.937491 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.322092" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="8.033392 3.937491 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.322092" length="0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="4.458034 3.118007 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.192927" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="4.458034 3.118007 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.192927" length="0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="8.112591 8.660433 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.276454" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="8.112591 8.660433 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.276454" length="0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="3.615297 2.142441 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.265379" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="3.615297 2.142441 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.265379" length="0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="2.289112 9.140546 0.25" rpy="0 0 0"/><geometry><box size="0.426601 0.411767 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="2.289112 9.140546 0.25" rpy="0 0 0"/><geometry><box size="0.426601 0.411767 0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="1.595985 4.087825 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.373883" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="1.595985 4.087825 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.373883" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="9.242425 4.092473 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059327" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="9.242425 4.092473 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059327" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="4.710028 1.926462 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055717" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="4.710028 1.926462 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055717" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="9.160939 1.142273 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046538" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="9.160939 1.142273 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046538" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="5.09061 2.696276 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046947" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="5.09061 2.696276 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046947" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="5.209467 4.637835 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064352" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="5.209467 4.637835 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064352" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="6.248561 2.829556 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072485" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="6.248561 2.829556 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072485" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="4.888051 7.328442 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053893" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="4.888051 7.328442 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053893" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="2.533375 3.193768 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059309" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="2.533375 3.193768 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059309" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="2.719071 1.432555 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068232" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="2.719071 1.432555 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068232" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="1.090996 1.166564 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035386" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="1.090996 1.166564 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035386" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="4.190572 1.177589 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062046" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="4.190572 1.177589 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062046" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="7.498252 4.869761 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070831" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="7.498252 4.869761 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070831" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="9.035042 8.763966 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069843" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="9.035042 8.763966 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069843" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="2.040201 7.971007 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026961" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="2.040201 7.971007 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026961" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="7.269159 8.678425 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047301" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="7.269159 8.678425 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047301" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="5.275491 3.358609 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0453" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="5.275491 3.358609 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0453" length="0.5"/></geometry></collision>
  </link>
</robot>
