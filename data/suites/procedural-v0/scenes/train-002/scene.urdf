<?xml version="1.0"?>
<!-- scenebench scene train-002 (small-obstacles-v0, seed 2, hash 773c07ab3eff3d4d) -->
<robot name="scene_train-002">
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
    <visual name="box_004"><origin xyz="2.663799 3.025213 0.25" rpy="0 0 1.885271"/><geometry><box size="0.888535 0.45515 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.663799 3.025213 0.25" rpy="0 0 1.885271"/><geometry><box size="0.888535 0.45515 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="7.239893 1.941431 0.25" rpy="0 0 2.065387"/><geometry><box size="0.433088 0.564982 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="7.239893 1.941431 0.25" rpy="0 0 2.065387"/><geometry><box size="0.433088 0.564982 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="5.610203 1.57061 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046632" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="5.610203 1.57061 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046632" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="6.659114 4.24329 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056659" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="6.659114 4.24329 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056659" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="8.833852 7.700527 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040907" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="8.833852 7.700527 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040907" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="9.157326 4.714917 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059688" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="9.157326 4.714917 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059688" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="1.150632 1.124527 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035095" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="1.150632 1.124527 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035095" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="8.767607 6.762152 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067462" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="8.767607 6.762152 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067462" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="5.915746 8.548756 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046909" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="5.915746 8.548756 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046909" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="8.843953 6.114426 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066468" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="8.843953 6.114426 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066468" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="4.980949 6.886678 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041951" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="4.980949 6.886678 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041951" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="5.223719 2.218989 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030035" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="5.223719 2.218989 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030035" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="8.897795 8.284795 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044255" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="8.897795 8.284795 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044255" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="4.090505 2.022465 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033589" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="4.090505 2.022465 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033589" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="1.875821 6.017294 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030632" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="1.875821 6.017294 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030632" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="4.515728 4.887286 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056014" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="4.515728 4.887286 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056014" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="5.039342 9.285963 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06252" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="5.039342 9.285963 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06252" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="5.729772 6.149267 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050328" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="5.729772 6.149267 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050328" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="4.469525 3.220251 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027451" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="4.469525 3.220251 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027451" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="3.918034 3.687183 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051174" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="3.918034 3.687183 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051174" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="2.89724 9.014403 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073093" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="2.89724 9.014403 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073093" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="0.682462 2.148785 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053151" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="0.682462 2.148785 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053151" length="0.5"/></geometry></collision>
  </link>
</robot>
