<?xml version="1.0"?>
<!-- scenebench scene train-137 (clutter-v0, seed 137, hash 33564d4857ff9dfe) -->
<robot name="scene_train-137">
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
    <visual name="box_004"><origin xyz="8.510184 2.795448 0.25" rpy="0 0 0"/><geometry><box size="0.627177 0.632885 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="8.510184 2.795448 0.25" rpy="0 0 0"/><geometry><box size="0.627177 0.632885 0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="5.672298 3.485115 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.272848" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="5.672298 3.485115 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.272848" length="0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="8.245557 7.949222 0.25" rpy="0 0 0"/><geometry><box size="0.426014 0.628407 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="8.245557 7.949222 0.25" rpy="0 0 0"/><geometry><box size="0.426014 0.628407 0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="4.603818 5.897709 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.346456" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="4.603818 5.897709 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.346456" length="0.5"/></geometry></collision>
    <visual name="cylinder_008"><origin xyz="8.977151 0.869153 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.209283" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_008"><origin xyz="8.977151 0.869153 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.209283" length="0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="5.314361 8.429637 0.25" rpy="0 0 0"/><geometry><box size="0.335907 0.567148 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="5.314361 8.429637 0.25" rpy="0 0 0"/><geometry><box size="0.335907 0.567148 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="8.407142 5.742227 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.21934" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="8.407142 5.742227 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.21934" length="0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="9.127297 7.672039 0.25" rpy="0 0 0"/><geometry><box size="0.342762 0.763884 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="9.127297 7.672039 0.25" rpy="0 0 0"/><geometry><box size="0.342762 0.763884 0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="0.808224 0.928201 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.157698" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="0.808224 0.928201 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.157698" length="0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="3.188887 2.448282 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.309181" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="3.188887 2.448282 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.309181" length="0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="1.292352 6.447484 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.392716" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="1.292352 6.447484 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.392716" length="0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="3.686743 1.273403 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.328898" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="3.686743 1.273403 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.328898" length="0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="6.522774 8.068626 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.352618" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="6.522774 8.068626 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.352618" length="0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="5.520099 1.431162 0.25" rpy="0 0 0"/><geometry><box size="0.91051 0.426142 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="5.520099 1.431162 0.25" rpy="0 0 0"/><geometry><box size="0.91051 0.426142 0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="4.740642 2.260716 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.288903" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="4.740642 2.260716 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.288903" length="0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="3.885136 5.091524 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.315242" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="3.885136 5.091524 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.315242" length="0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="6.695634 2.788633 0.25" rpy="0 0 0"/><geometry><box size="0.909611 0.578063 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="6.695634 2.788633 0.25" rpy="0 0 0"/><geometry><box size="0.909611 0.578063 0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="3.879017 8.25709 0.25" rpy="0 0 0"/><geometry><box size="0.319794 0.997167 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="3.879017 8.25709 0.25" rpy="0 0 0"/><geometry><box size="0.319794 0.997167 0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="6.840409 1.126041 0.25" rpy="0 0 0"/><geometry><box size="0.461503 0.559066 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="6.840409 1.126041 0.25" rpy="0 0 0"/><geometry><box size="0.461503 0.559066 0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="7.531397 4.902813 0.25" rpy="0 0 0"/><geometry><box size="0.413776 0.680165 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="7.531397 4.902813 0.25" rpy="0 0 0"/><geometry><box size="0.413776 0.680165 0.5"/></geometry></collision>
    <visual name="cylinder_024"><origin xyz="2.953066 8.039237 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.316945" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_024"><origin xyz="2.953066 8.039237 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.316945" length="0.5"/></geometry></collision>
    <visual name="cylinder_025"><origin xyz="4.548228 6.869901 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.193445" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_025"><origin xyz="4.548228 6.869901 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.193445" length="0.5"/></geometry></collision>
    <visual name="cylinder_026"><origin xyz="8.579326 4.585526 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.377583" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_026"><origin xyz="8.579326 4.585526 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.377583" length="0.5"/></geometry></collision>
    <visual name="box_027"><origin xyz="2.642389 3.428006 0.25" rpy="0 0 0"/><geometry><box size="0.467659 0.324424 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_027"><origin xyz="2.642389 3.428006 0.25" rpy="0 0 0"/><geometry><box size="0.467659 0.324424 0.5"/></geometry></collision>
    <visual name="cylinder_028"><origin xyz="0.984852 5.045423 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.174831" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_028"><origin xyz="0.984852 5.045423 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.174831" length="0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="1.309914 8.658839 0.25" rpy="0 0 0"/><geometry><box size="0.456999 0.773636 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="1.309914 8.658839 0.25" rpy="0 0 0"/><geometry><box size="0.456999 0.773636 0.5"/></geometry></collision>
    <visual name="cylinder_030"><origin xyz="1.320113 3.741752 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.248237" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_030"><origin xyz="1.320113 3.741752 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.248237" length="0.5"/></geometry></collision>
    <visual name="cylinder_031"><origin xyz="5.805267 6.192651 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.272599" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_031"><origin xyz="5.805267 6.192651 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.272599" length="0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="4.867085 4.186514 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.256749" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="4.867085 4.186514 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.256749" length="0.5"/></geometry></collision>
    <visual name="cylinder_033"><origin xyz="3.723758 3.865523 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.241812" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_033"><origin xyz="3.723758 3.865523 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.241812" length="0.5"/></geometry></collision>
    <visual name="cylinder_034"><origin xyz="7.060862 6.914508 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.337721" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_034"><origin xyz="7.060862 6.914508 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.337721" length="0.5"/></geometry></collision>
    <visual name="box_035"><origin xyz="2.968644 9.064092 0.25" rpy="0 0 0"/><geometry><box size="0.483043 0.370092 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_035"><origin xyz="2.968644 9.064092 0.25" rpy="0 0 0"/><geometry><box size="0.483043 0.370092 0.5"/></geometry></collision>
    <visual name="box_036"><origin xyz="2.242822 5.631786 0.25" rpy="0 0 1.507652"/><geometry><box size="0.48586 0.383002 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_036"><origin xyz="2.242822 5.631786 0.25" rpy="0 0 1.507652"/><geometry><box size="0.48586 0.383002 0.5"/></geometry></collision>
    <visual name="box_037"><origin xyz="0.964216 1.874024 0.25" rpy="0 0 0"/><geometry><box size="0.830479 0.453645 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_037"><origin xyz="0.964216 1.874024 0.25" rpy="0 0 0"/><geometry><box size="0.830479 0.453645 0.5"/></geometry></collision>
    <visual name="box_038"><origin xyz="7.55873 3.865414 0.25" rpy="0 0 0.051874"/><geometry><box size="0.370213 0.342824 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_038"><origin xyz="7.55873 3.865414 0.25" rpy="0 0 0.051874"/><geometry><box size="0.370213 0.342824 0.5"/></geometry></collision>
    <visual name="box_039"><origin xyz="6.610878 4.598331 0.25" rpy="0 0 0"/><geometry><box size="0.456339 0.906222 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_039"><origin xyz="6.610878 4.598331 0.25" rpy="0 0 0"/><geometry><box size="0.456339 0.906222 0.5"/></geometry></collision>
    <visual name="box_040"><origin xyz="8.259753 9.143341 0.25" rpy="0 0 0"/><geometry><box size="0.61113 0.552219 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_040"><origin xyz="8.259753 9.143341 0.25" rpy="0 0 0"/><geometry><box size="0.61113 0.552219 0.5"/></geometry></collision>
    <visual name="box_041"><origin xyz="2.041173 0.905971 0.25" rpy="0 0 0"/><geometry><box size="0.31982 0.781325 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_041"><origin xyz="2.041173 0.905971 0.25" rpy="0 0 0"/><geometry><box size="0.31982 0.781325 0.5"/></geometry></collision>
    <visual name="cylinder_042"><origin xyz="2.455522 4.472607 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.323644" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_042"><origin xyz="2.455522 4.472607 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.323644" length="0.5"/></geometry></collision>
    <visual name="box_043"><origin xyz="2.24267 2.197276 0.25" rpy="0 0 0"/><geometry><box size="0.417471 0.420876 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_043"><origin xyz="2.24267 2.197276 0.25" rpy="0 0 0"/><geometry><box size="0.417471 0.420876 0.5"/></geometry></collision>
    <visual name="cylinder_044"><origin xyz="6.941716 5.7915 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.20932" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_044"><origin xyz="6.941716 5.7915 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.20932" length="0.5"/></geometry></collision>
    <visual name="cylinder_045"><origin xyz="1.64504 7.508353 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.198329" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_045"><origin xyz="1.64504 7.508353 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.198329" length="0.5"/></geometry></collision>
    <visual name="cylinder_046"><origin xyz="6.793882 9.070883 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.163079" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_046"><origin xyz="6.793882 9.070883 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.163079" length="0.5"/></geometry></collision>
    <visual name="cylinder_047"><origin xyz="9.260975 6.274181 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.230495" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_047"><origin xyz="9.260975 6.274181 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.230495" length="0.5"/></geometry></collision>
    <visual name="cylinder_048"><origin xyz="8.509703 6.805393 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18629" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_048"><origin xyz="8.509703 6.805393 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18629" length="0.5"/></geometry></collision>
  </link>
</robot>
