<?xml version="1.0"?>
<!-- scenebench scene test-001 (clutter-v0, seed 20001, hash dbd39bdc983744bb) -->
<robot name="scene_test-001">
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
    <visual name="box_004"><origin xyz="5.673149 9.246849 0.25" rpy="0 0 0"/><geometry><box size="0.865549 0.305175 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.673149 9.246849 0.25" rpy="0 0 0"/><geometry><box size="0.865549 0.305175 0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="1.392078 7.028146 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.3617" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="1.392078 7.028146 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.3617" length="0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.655705 0.904589 0.25" rpy="0 0 0"/><geometry><box size="0.310583 0.328066 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.655705 0.904589 0.25" rpy="0 0 0"/><geometry><box size="0.310583 0.328066 0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="5.91789 5.193607 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.257599" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="5.91789 5.193607 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.257599" length="0.5"/></geometry></collision>
    <visual name="cylinder_008"><origin xyz="6.791641 2.174494 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.346621" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_008"><origin xyz="6.791641 2.174494 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.346621" length="0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="5.629609 1.301871 0.25" rpy="0 0 0"/><geometry><box size="0.752596 0.523466 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="5.629609 1.301871 0.25" rpy="0 0 0"/><geometry><box size="0.752596 0.523466 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.118422 6.890452 0.25" rpy="0 0 0"/><geometry><box size="0.999677 0.945683 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.118422 6.890452 0.25" rpy="0 0 0"/><geometry><box size="0.999677 0.945683 0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="7.915072 3.913291 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.34078" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="7.915072 3.913291 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.34078" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="2.185725 2.146995 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.242743" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="2.185725 2.146995 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.242743" length="0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="6.453791 7.601554 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.363229" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="6.453791 7.601554 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.363229" length="0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="2.264882 8.353027 0.25" rpy="0 0 0"/><geometry><box size="0.724262 0.659932 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="2.264882 8.353027 0.25" rpy="0 0 0"/><geometry><box size="0.724262 0.659932 0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="3.44595 4.181724 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.26792" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="3.44595 4.181724 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.26792" length="0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="5.328049 2.87429 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.187822" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="5.328049 2.87429 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.187822" length="0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="3.596961 2.4207 0.25" rpy="0 0 0"/><geometry><box size="0.682901 0.829673 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="3.596961 2.4207 0.25" rpy="0 0 0"/><geometry><box size="0.682901 0.829673 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="2.328072 5.225454 0.25" rpy="0 0 1.858355"/><geometry><box size="0.995086 0.548982 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="2.328072 5.225454 0.25" rpy="0 0 1.858355"/><geometry><box size="0.995086 0.548982 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="4.826236 4.261672 0.25" rpy="0 0 1.844126"/><geometry><box size="0.743875 0.822466 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="4.826236 4.261672 0.25" rpy="0 0 1.844126"/><geometry><box size="0.743875 0.822466 0.5"/></geometry></collision>
  </link>
</robot>
