<?xml version="1.0"?>
<!-- scenebench scene train-129 (clutter-v0, seed 129, hash cdfb12d2f72a72d7) -->
<robot name="scene_train-129">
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
    <visual name="box_004"><origin xyz="3.8663 2.392258 0.25" rpy="0 0 0"/><geometry><box size="0.843331 0.854802 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="3.8663 2.392258 0.25" rpy="0 0 0"/><geometry><box size="0.843331 0.854802 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="6.900765 3.74268 0.25" rpy="0 0 0"/><geometry><box size="0.523011 0.873822 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="6.900765 3.74268 0.25" rpy="0 0 0"/><geometry><box size="0.523011 0.873822 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="8.575037 8.159491 0.25" rpy="0 0 0"/><geometry><box size="0.364861 0.398732 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="8.575037 8.159491 0.25" rpy="0 0 0"/><geometry><box size="0.364861 0.398732 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="9.026482 2.953881 0.25" rpy="0 0 0"/><geometry><box size="0.454562 0.635105 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="9.026482 2.953881 0.25" rpy="0 0 0"/><geometry><box size="0.454562 0.635105 0.5"/></geometry></collision>
    <visual name="cylinder_008"><origin xyz="7.349147 6.033339 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.382834" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_008"><origin xyz="7.349147 6.033339 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.382834" length="0.5"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="1.759277 3.301821 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.343221" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="1.759277 3.301821 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.343221" length="0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="5.902716 2.029946 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.308021" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="5.902716 2.029946 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.308021" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="8.928564 1.732523 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.193207" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="8.928564 1.732523 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.193207" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="7.52461 1.320121 0.25" rpy="0 0 0"/><geometry><box size="0.849115 0.976245 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="7.52461 1.320121 0.25" rpy="0 0 0"/><geometry><box size="0.849115 0.976245 0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="3.269755 7.454049 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.184531" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="3.269755 7.454049 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.184531" length="0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="2.878396 8.700105 0.25" rpy="0 0 0"/><geometry><box size="0.929036 0.928234 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="2.878396 8.700105 0.25" rpy="0 0 0"/><geometry><box size="0.929036 0.928234 0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="5.747888 4.464415 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.318947" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="5.747888 4.464415 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.318947" length="0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="4.388443 4.159494 0.25" rpy="0 0 2.839936"/><geometry><box size="0.937208 0.464906 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="4.388443 4.159494 0.25" rpy="0 0 2.839936"/><geometry><box size="0.937208 0.464906 0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="2.640765 5.197465 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.199195" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="2.640765 5.197465 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.199195" length="0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="1.605593 7.304359 0.25" rpy="0 0 1.387607"/><geometry><box size="0.967101 0.848197 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="1.605593 7.304359 0.25" rpy="0 0 1.387607"/><geometry><box size="0.967101 0.848197 0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="4.137373 5.438353 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.214968" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="4.137373 5.438353 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.214968" length="0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="8.669052 5.865205 0.25" rpy="0 0 0"/><geometry><box size="0.806996 0.600859 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="8.669052 5.865205 0.25" rpy="0 0 0"/><geometry><box size="0.806996 0.600859 0.5"/></geometry></collision>
    <visual name="cylinder_021"><origin xyz="5.471527 7.900787 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.38525" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_021"><origin xyz="5.471527 7.900787 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.38525" length="0.5"/></geometry></collision>
    <visual name="cylinder_022"><origin xyz="1.517251 8.506458 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18151" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_022"><origin xyz="1.517251 8.506458 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18151" length="0.5"/></geometry></collision>
    <visual name="cylinder_023"><origin xyz="5.842432 6.868308 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.163489" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_023"><origin xyz="5.842432 6.868308 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.163489" length="0.5"/></geometry></collision>
    <visual name="cylinder_024"><origin xyz="4.024851 1.25127 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.184107" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_024"><origin xyz="4.024851 1.25127 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.184107" length="0.5"/></geometry></collision>
    <visual name="box_025"><origin xyz="7.688927 2.598591 0.25" rpy="0 0 0.306052"/><geometry><box size="0.550368 0.427545 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_025"><origin xyz="7.688927 2.598591 0.25" rpy="0 0 0.306052"/><geometry><box size="0.550368 0.427545 0.5"/></geometry></collision>
    <visual name="box_026"><origin xyz="8.752089 4.627691 0.25" rpy="0 0 0.849376"/><geometry><box size="0.509562 0.436092 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_026"><origin xyz="8.752089 4.627691 0.25" rpy="0 0 0.849376"/><geometry><box size="0.509562 0.436092 0.5"/></geometry></collision>
    <visual name="box_027"><origin xyz="1.374023 2.055807 0.25" rpy="0 0 1.754942"/><geometry><box size="0.700982 0.537589 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_027"><origin xyz="1.374023 2.055807 0.25" rpy="0 0 1.754942"/><geometry><box size="0.700982 0.537589 0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="1.267548 5.316445 0.25" rpy="0 0 1.144252"/><geometry><box size="0.855727 0.912875 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="1.267548 5.316445 0.25" rpy="0 0 1.144252"/><geometry><box size="0.855727 0.912875 0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="4.655605 6.91771 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.23734" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="4.655605 6.91771 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.23734" length="0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="6.747912 7.8765 0.25" rpy="0 0 0"/><geometry><box size="0.414421 0.769916 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="6.747912 7.8765 0.25" rpy="0 0 0"/><geometry><box size="0.414421 0.769916 0.5"/></geometry></collision>
  </link>
</robot>
