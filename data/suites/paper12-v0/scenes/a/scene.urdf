<?xml version="1.0"?>
<!-- scenebench scene a (clutter-v0, seed 1200, hash 53c88f4c1c40ee0b) -->
<robot name="scene_a">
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
    <visual name="box_004"><origin xyz="5.755222 0.979218 0.25" rpy="0 0 0"/><geometry><box size="0.662194 0.68038 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.755222 0.979218 0.25" rpy="0 0 0"/><geometry><box size="0.662194 0.68038 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="3.136802 6.435985 0.25" rpy="0 0 0"/><geometry><box size="0.590631 0.714031 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="3.136802 6.435985 0.25" rpy="0 0 0"/><geometry><box size="0.590631 0.714031 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="8.805702 8.74906 0.25" rpy="0 0 0"/><geometry><box size="0.881868 0.59851 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="8.805702 8.74906 0.25" rpy="0 0 0"/><geometry><box size="0.881868 0.59851 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="7.718088 5.867256 0.25" rpy="0 0 0"/><geometry><box size="0.543507 0.637312 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="7.718088 5.867256 0.25" rpy="0 0 0"/><geometry><box size="0.543507 0.637312 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="2.197702 4.504647 0.25" rpy="0 0 0"/><geometry><box size="0.548984 0.923111 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="2.197702 4.504647 0.25" rpy="0 0 0"/><geometry><box size="0.548984 0.923111 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="2.757432 3.102379 0.25" rpy="0 0 0"/><geometry><box size="0.879251 0.624416 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="2.757432 3.102379 0.25" rpy="0 0 0"/><geometry><box size="0.879251 0.624416 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="3.368184 1.121007 0.25" rpy="0 0 0"/><geometry><box size="0.584342 0.788758 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="3.368184 1.121007 0.25" rpy="0 0 0"/><geometry><box size="0.584342 0.788758 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="5.765506 6.856286 0.25" rpy="0 0 0"/><geometry><box size="0.532643 0.889912 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="5.765506 6.856286 0.25" rpy="0 0 0"/><geometry><box size="0.532643 0.889912 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="8.777505 1.674523 0.25" rpy="0 0 0"/><geometry><box size="0.7972 0.585212 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="8.777505 1.674523 0.25" rpy="0 0 0"/><geometry><box size="0.7972 0.585212 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="6.109013 4.413276 0.25" rpy="0 0 0"/><geometry><box size="0.619236 0.827951 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="6.109013 4.413276 0.25" rpy="0 0 0"/><geometry><box size="0.619236 0.827951 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="1.814966 6.282228 0.25" rpy="0 0 0"/><geometry><box size="0.897244 0.864819 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="1.814966 6.282228 0.25" rpy="0 0 0"/><geometry><box size="0.897244 0.864819 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="6.376835 2.952707 0.25" rpy="0 0 0"/><geometry><box size="0.758889 0.850883 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="6.376835 2.952707 0.25" rpy="0 0 0"/><geometry><box size="0.758889 0.850883 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="0.98316 1.376176 0.25" rpy="0 0 0"/><geometry><box size="0.713887 0.607755 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="0.98316 1.376176 0.25" rpy="0 0 0"/><geometry><box size="0.713887 0.607755 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="4.812034 4.492449 0.25" rpy="0 0 0"/><geometry><box size="0.95882 0.763862 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="4.812034 4.492449 0.25" rpy="0 0 0"/><geometry><box size="0.95882 0.763862 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="8.693774 3.21917 0.25" rpy="0 0 0"/><geometry><box size="0.735999 0.890342 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="8.693774 3.21917 0.25" rpy="0 0 0"/><geometry><box size="0.735999 0.890342 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="1.931536 8.23149 0.25" rpy="0 0 0"/><geometry><box size="0.508654 0.82692 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="1.931536 8.23149 0.25" rpy="0 0 0"/><geometry><box size="0.508654 0.82692 0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="4.398477 8.280468 0.25" rpy="0 0 0"/><geometry><box size="0.797591 0.558201 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="4.398477 8.280468 0.25" rpy="0 0 0"/><geometry><box size="0.797591 0.558201 0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="6.549857 8.832038 0.25" rpy="0 0 0"/><geometry><box size="0.669459 0.534104 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="6.549857 8.832038 0.25" rpy="0 0 0"/><geometry><box size="0.669459 0.534104 0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="7.514397 3.435989 0.25" rpy="0 0 0"/><geometry><box size="0.507598 0.720709 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="7.514397 3.435989 0.25" rpy="0 0 0"/><geometry><box size="0.507598 0.720709 0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="1.224192 3.064371 0.25" rpy="0 0 0"/><geometry><box size="0.566074 0.97082 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="1.224192 3.064371 0.25" rpy="0 0 0"/><geometry><box size="0.566074 0.97082 0.5"/></geometry></collision>
  </link>
</robot>
