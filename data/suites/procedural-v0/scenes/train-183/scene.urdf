<?xml version="1.0"?>
<!-- scenebench scene train-183 (mixed-v0, seed 183, hash b7890c4f712f71af) -->
<robot name="scene_train-183">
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
    <visual name="wall_004"><origin xyz="3.035953 6.183738 0.25" rpy="0 0 0"/><geometry><box size="5.871905 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.035953 6.183738 0.25" rpy="0 0 0"/><geometry><box size="5.871905 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="8.435953 6.183738 0.25" rpy="0 0 0"/><geometry><box size="2.928095 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="8.435953 6.183738 0.25" rpy="0 0 0"/><geometry><box size="2.928095 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="3.327102 0.962626 0.25" rpy="0 0 2.688587"/><geometry><box size="0.372056 0.323361 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="3.327102 0.962626 0.25" rpy="0 0 2.688587"/><geometry><box size="0.372056 0.323361 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="8.937774 5.334634 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.150741" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="8.937774 5.334634 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.150741" length="0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="4.921417 7.281179 0.25" rpy="0 0 0"/><geometry><box size="0.977395 0.915262 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="4.921417 7.281179 0.25" rpy="0 0 0"/><geometry><box size="0.977395 0.915262 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="3.537706 4.605848 0.25" rpy="0 0 1.906823"/><geometry><box size="0.718052 0.476336 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="3.537706 4.605848 0.25" rpy="0 0 1.906823"/><geometry><box size="0.718052 0.476336 0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="1.448114 5.370972 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.238944" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="1.448114 5.370972 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.238944" length="0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="2.798031 7.763615 0.25" rpy="0 0 0"/><geometry><box size="0.735509 0.651263 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="2.798031 7.763615 0.25" rpy="0 0 0"/><geometry><box size="0.735509 0.651263 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="1.955033 3.881102 0.25" rpy="0 0 0"/><geometry><box size="0.715475 0.728133 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="1.955033 3.881102 0.25" rpy="0 0 0"/><geometry><box size="0.715475 0.728133 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="4.759912 3.235866 0.25" rpy="0 0 0"/><geometry><box size="0.303884 0.930318 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="4.759912 3.235866 0.25" rpy="0 0 0"/><geometry><box size="0.303884 0.930318 0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="1.306852 8.844395 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05712" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="1.306852 8.844395 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05712" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="7.794959 9.030094 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04171" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="7.794959 9.030094 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04171" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="3.849148 2.776999 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047271" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="3.849148 2.776999 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047271" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="9.054467 8.185129 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030251" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="9.054467 8.185129 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030251" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="8.834553 7.141274 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030814" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="8.834553 7.141274 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030814" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="7.16176 5.015267 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072279" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="7.16176 5.015267 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072279" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="1.349805 7.858422 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048634" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="1.349805 7.858422 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048634" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="6.205091 4.260166 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03473" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="6.205091 4.260166 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03473" length="0.5"/></geometry></collision>
  </link>
</robot>
