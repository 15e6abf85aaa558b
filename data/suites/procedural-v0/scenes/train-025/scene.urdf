<?xml version="1.0"?>
<!-- scenebench scene train-025 (clutter-v0, seed 25, hash 99aa13e0616e5aeb) -->
<robot name="scene_train-025">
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
    <visual name="box_004"><origin xyz="1.537849 5.40894 0.25" rpy="0 0 0"/><geometry><box size="0.495043 0.589543 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.537849 5.40894 0.25" rpy="0 0 0"/><geometry><box size="0.495043 0.589543 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="3.785494 1.451502 0.25" rpy="0 0 0"/><geometry><box size="0.654327 0.738488 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="3.785494 1.451502 0.25" rpy="0 0 0"/><geometry><box size="0.654327 0.738488 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.945538 7.163581 0.25" rpy="0 0 0"/><geometry><box size="0.311315 0.368196 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.945538 7.163581 0.25" rpy="0 0 0"/><geometry><box size="0.311315 0.368196 0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="1.859543 2.792569 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.30374" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="1.859543 2.792569 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.30374" length="0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.976441 7.654163 0.25" rpy="0 0 0"/><geometry><box size="0.82006 0.470119 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.976441 7.654163 0.25" rpy="0 0 0"/><geometry><box size="0.82006 0.470119 0.5"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="0.909362 4.549205 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.155983" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="0.909362 4.549205 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.155983" length="0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="7.145764 4.967016 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.304552" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="7.145764 4.967016 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.304552" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="4.487082 2.68713 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.344662" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="4.487082 2.68713 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.344662" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="6.469058 1.013274 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.256179" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="6.469058 1.013274 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.256179" length="0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="2.931557 4.920761 0.25" rpy="0 0 0"/><geometry><box size="0.382797 0.812767 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="2.931557 4.920761 0.25" rpy="0 0 0"/><geometry><box size="0.382797 0.812767 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="5.103558 9.030487 0.25" rpy="0 0 2.265363"/><geometry><box size="0.360224 0.697654 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="5.103558 9.030487 0.25" rpy="0 0 2.265363"/><geometry><box size="0.360224 0.697654 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="4.180208 4.489096 0.25" rpy="0 0 2.821056"/><geometry><box size="0.607111 0.978341 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="4.180208 4.489096 0.25" rpy="0 0 2.821056"/><geometry><box size="0.607111 0.978341 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="5.768325 3.708196 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.289961" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="5.768325 3.708196 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.289961" length="0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="8.449265 8.072378 0.25" rpy="0 0 0"/><geometry><box size="0.82418 0.914967 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="8.449265 8.072378 0.25" rpy="0 0 0"/><geometry><box size="0.82418 0.914967 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="6.016742 6.305252 0.25" rpy="0 0 0"/><geometry><box size="0.509064 0.662518 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="6.016742 6.305252 0.25" rpy="0 0 0"/><geometry><box size="0.509064 0.662518 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="6.134354 2.354026 0.25" rpy="0 0 2.880743"/><geometry><box size="0.823913 0.319869 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="6.134354 2.354026 0.25" rpy="0 0 2.880743"/><geometry><box size="0.823913 0.319869 0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="8.406763 3.958887 0.25" rpy="0 0 0"/><geometry><box size="0.505438 0.991278 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="8.406763 3.958887 0.25" rpy="0 0 0"/><geometry><box size="0.505438 0.991278 0.5"/></geometry></collision>
  </link>
</robot>
