<?xml version="1.0"?>
<!-- scenebench scene train-039 (mixed-v0, seed 39, hash b63936288a14dd53) -->
<robot name="scene_train-039">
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
    <visual name="wall_004"><origin xyz="0.879909 5.115646 0.25" rpy="0 0 0"/><geometry><box size="1.559819 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="0.879909 5.115646 0.25" rpy="0 0 0"/><geometry><box size="1.559819 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="6.279909 5.115646 0.25" rpy="0 0 0"/><geometry><box size="7.240181 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="6.279909 5.115646 0.25" rpy="0 0 0"/><geometry><box size="7.240181 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="1.827063 1.040427 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.169822" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="1.827063 1.040427 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.169822" length="0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="2.808959 6.679853 0.25" rpy="0 0 0"/><geometry><box size="0.784887 0.405757 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="2.808959 6.679853 0.25" rpy="0 0 0"/><geometry><box size="0.784887 0.405757 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="3.77172 3.915287 0.25" rpy="0 0 0"/><geometry><box size="0.661404 0.857828 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="3.77172 3.915287 0.25" rpy="0 0 0"/><geometry><box size="0.661404 0.857828 0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="4.590184 1.549012 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.299504" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="4.590184 1.549012 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.299504" length="0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="5.596285 3.883554 0.25" rpy="0 0 0"/><geometry><box size="0.674567 0.811194 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="5.596285 3.883554 0.25" rpy="0 0 0"/><geometry><box size="0.674567 0.811194 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="5.790982 8.757341 0.25" rpy="0 0 0"/><geometry><box size="0.378387 0.990865 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="5.790982 8.757341 0.25" rpy="0 0 0"/><geometry><box size="0.378387 0.990865 0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="7.372304 4.02668 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.194965" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="7.372304 4.02668 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.194965" length="0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="6.676954 2.795678 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.23974" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="6.676954 2.795678 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.23974" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="8.252894 7.192152 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060857" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="8.252894 7.192152 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060857" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="8.924057 8.186416 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036664" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="8.924057 8.186416 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036664" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="3.479831 2.540188 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068612" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="3.479831 2.540188 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068612" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="6.265426 6.178585 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074837" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="6.265426 6.178585 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074837" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="1.89009 7.168227 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045384" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="1.89009 7.168227 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045384" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="3.307038 1.212832 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032634" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="3.307038 1.212832 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032634" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="3.636885 7.485291 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067636" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="3.636885 7.485291 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067636" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="0.914324 7.937531 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068839" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="0.914324 7.937531 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068839" length="0.5"/></geometry></collision>
  </link>
</robot>
