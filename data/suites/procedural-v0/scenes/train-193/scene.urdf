<?xml version="1.0"?>
<!-- scenebench scene train-193 (clutter-v0, seed 193, hash c7a8654dd0986d08) -->
<robot name="scene_train-193">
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
    <visual name="box_004"><origin xyz="5.058897 2.568195 0.25" rpy="0 0 0.207038"/><geometry><box size="0.682509 0.638418 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.058897 2.568195 0.25" rpy="0 0 0.207038"/><geometry><box size="0.682509 0.638418 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="4.836359 5.857438 0.25" rpy="0 0 0"/><geometry><box size="0.825064 0.401042 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="4.836359 5.857438 0.25" rpy="0 0 0"/><geometry><box size="0.825064 0.401042 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="5.731412 3.860265 0.25" rpy="0 0 0"/><geometry><box size="0.313727 0.817799 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="5.731412 3.860265 0.25" rpy="0 0 0"/><geometry><box size="0.313727 0.817799 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="2.177506 5.217758 0.25" rpy="0 0 1.255443"/><geometry><box size="0.504983 0.58278 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="2.177506 5.217758 0.25" rpy="0 0 1.255443"/><geometry><box size="0.504983 0.58278 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="5.393197 7.995732 0.25" rpy="0 0 0"/><geometry><box size="0.464694 0.627579 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="5.393197 7.995732 0.25" rpy="0 0 0"/><geometry><box size="0.464694 0.627579 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="3.436249 5.20666 0.25" rpy="0 0 0"/><geometry><box size="0.668 0.977384 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="3.436249 5.20666 0.25" rpy="0 0 0"/><geometry><box size="0.668 0.977384 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="2.260574 6.590311 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.367011" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="2.260574 6.590311 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.367011" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="5.386946 9.086579 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.242249" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="5.386946 9.086579 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.242249" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="8.285497 4.540681 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.180229" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="8.285497 4.540681 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.180229" length="0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="0.766015 2.591759 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.162149" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="0.766015 2.591759 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.162149" length="0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="2.482235 3.949388 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.272287" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="2.482235 3.949388 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.272287" length="0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="7.935724 5.586628 0.25" rpy="0 0 0"/><geometry><box size="0.907824 0.384632 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="7.935724 5.586628 0.25" rpy="0 0 0"/><geometry><box size="0.907824 0.384632 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="8.829844 1.471889 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.181075" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="8.829844 1.471889 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.181075" length="0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="3.707227 3.102234 0.25" rpy="0 0 0"/><geometry><box size="0.387134 0.626212 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="3.707227 3.102234 0.25" rpy="0 0 0"/><geometry><box size="0.387134 0.626212 0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="5.788219 6.977651 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.161515" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="5.788219 6.977651 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.161515" length="0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="8.502133 7.563866 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.368483" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="8.502133 7.563866 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.368483" length="0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="2.160478 1.141328 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.270652" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="2.160478 1.141328 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.270652" length="0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="7.234325 4.053578 0.25" rpy="0 0 0"/><geometry><box size="0.718511 0.836463 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="7.234325 4.053578 0.25" rpy="0 0 0"/><geometry><box size="0.718511 0.836463 0.5"/></geometry></collision>
    <visual name="cylinder_022"><origin xyz="1.372114 3.424983 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.368598" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_022"><origin xyz="1.372114 3.424983 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.368598" length="0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="8.56005 8.710154 0.25" rpy="0 0 0"/><geometry><box size="0.818648 0.430246 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="8.56005 8.710154 0.25" rpy="0 0 0"/><geometry><box size="0.818648 0.430246 0.5"/></geometry></collision>
  </link>
</robot>
