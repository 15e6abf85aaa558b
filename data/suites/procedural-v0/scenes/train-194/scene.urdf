<?xml version="1.0"?>
<!-- scenebench scene train-194 (small-obstacles-v0, seed 194, hash 950023d8378a467c) -->
<robot name="scene_train-194">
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
    <visual name="box_004"><origin xyz="8.574347 8.586084 0.25" rpy="0 0 1.461724"/><geometry><box size="0.557708 0.688939 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="8.574347 8.586084 0.25" rpy="0 0 1.461724"/><geometry><box size="0.557708 0.688939 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="8.495478 5.369993 0.25" rpy="0 0 1.947818"/><geometry><box size="0.959289 0.859881 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="8.495478 5.369993 0.25" rpy="0 0 1.947818"/><geometry><box size="0.959289 0.859881 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="7.981816 2.06145 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052396" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="7.981816 2.06145 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052396" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="8.559905 1.959394 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071514" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="8.559905 1.959394 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071514" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="4.083154 8.183708 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068836" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="4.083154 8.183708 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068836" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="5.15056 8.226542 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065572" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="5.15056 8.226542 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065572" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="7.578597 8.4504 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027543" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="7.578597 8.4504 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027543" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="0.887972 5.500018 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036981" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="0.887972 5.500018 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036981" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="7.728918 3.119981 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028902" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="7.728918 3.119981 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028902" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="5.090121 2.343412 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069508" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="5.090121 2.343412 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069508" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="4.306872 3.888635 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074311" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="4.306872 3.888635 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074311" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="3.759202 6.670194 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047107" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="3.759202 6.670194 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047107" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="7.654647 7.832757 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04996" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="7.654647 7.832757 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04996" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="6.59444 3.744204 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056492" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="6.59444 3.744204 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056492" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="1.530158 8.219614 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051498" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="1.530158 8.219614 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051498" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="2.788815 9.310815 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047244" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="2.788815 9.310815 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047244" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="5.042878 6.07892 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059498" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="5.042878 6.07892 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059498" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="5.931515 5.631012 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055698" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="5.931515 5.631012 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055698" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="2.474038 1.039475 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06597" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="2.474038 1.039475 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06597" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="5.445796 4.489396 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044087" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="5.445796 4.489396 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044087" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="4.184089 2.826464 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028143" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="4.184089 2.826464 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028143" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="2.760478 6.63964 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053917" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="2.760478 6.63964 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053917" length="0.5"/></geometry></collision>
  </link>
</robot>
