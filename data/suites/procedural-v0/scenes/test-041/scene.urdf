<?xml version="1.0"?>
<!-- scenebench scene test-041 (clutter-v0, seed 20041, hash 73951e9521e9a910) -->
<robot name="scene_test-041">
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
    <visual name="cylinder_004"><origin xyz="8.909513 8.604812 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.301012" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_004"><origin xyz="8.909513 8.604812 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.301012" length="0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="5.149888 6.307283 0.25" rpy="0 0 0.336436"/><geometry><box size="0.326468 0.413608 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="5.149888 6.307283 0.25" rpy="0 0 0.336436"/><geometry><box size="0.326468 0.413608 0.5"/></geometry></collision>
    <visual name="cylinder_006"><origin xyz="3.604772 7.44663 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.278474" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_006"><origin xyz="3.604772 7.44663 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.278474" length="0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="9.099468 6.826087 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.253278" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="9.099468 6.826087 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.253278" length="0.5"/></geometry></collision>
    <visual name="cylinder_008"><origin xyz="3.017913 1.875695 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.190031" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_008"><origin xyz="3.017913 1.875695 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.190031" length="0.5"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="7.648138 3.616594 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.279655" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="7.648138 3.616594 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.279655" length="0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="8.122141 1.73014 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.399301" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="8.122141 1.73014 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.399301" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="6.442847 7.915469 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.362104" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="6.442847 7.915469 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.362104" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="2.497843 6.852454 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.393825" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="2.497843 6.852454 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.393825" length="0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="3.417102 0.900921 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.316838" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="3.417102 0.900921 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.316838" length="0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="2.202888 4.487555 0.25" rpy="0 0 0"/><geometry><box size="0.591014 0.345189 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="2.202888 4.487555 0.25" rpy="0 0 0"/><geometry><box size="0.591014 0.345189 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="6.046767 1.088984 0.25" rpy="0 0 0"/><geometry><box size="0.585155 0.721152 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="6.046767 1.088984 0.25" rpy="0 0 0"/><geometry><box size="0.585155 0.721152 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="5.665915 3.309119 0.25" rpy="0 0 0.256559"/><geometry><box size="0.583186 0.31194 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="5.665915 3.309119 0.25" rpy="0 0 0.256559"/><geometry><box size="0.583186 0.31194 0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="7.83722 8.874843 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.347636" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="7.83722 8.874843 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.347636" length="0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="3.289277 8.5957 0.25" rpy="0 0 0.146093"/><geometry><box size="0.690173 0.517576 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="3.289277 8.5957 0.25" rpy="0 0 0.146093"/><geometry><box size="0.690173 0.517576 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="2.627055 5.481777 0.25" rpy="0 0 0"/><geometry><box size="0.576403 0.622783 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="2.627055 5.481777 0.25" rpy="0 0 0"/><geometry><box size="0.576403 0.622783 0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="9.12407 1.317911 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.250537" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="9.12407 1.317911 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.250537" length="0.5"/></geometry></collision>
    <visual name="cylinder_021"><origin xyz="4.250663 1.910356 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.178209" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_021"><origin xyz="4.250663 1.910356 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.178209" length="0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="3.071967 2.868896 0.25" rpy="0 0 0"/><geometry><box size="0.889691 0.487199 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="3.071967 2.868896 0.25" rpy="0 0 0"/><geometry><box size="0.889691 0.487199 0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="2.009188 1.438747 0.25" rpy="0 0 1.468616"/><geometry><box size="0.354149 0.397154 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="2.009188 1.438747 0.25" rpy="0 0 1.468616"/><geometry><box size="0.354149 0.397154 0.5"/></geometry></collision>
    <visual name="box_024"><origin xyz="1.410673 3.58808 0.25" rpy="0 0 0"/><geometry><box size="0.688562 0.654344 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_024"><origin xyz="1.410673 3.58808 0.25" rpy="0 0 0"/><geometry><box size="0.688562 0.654344 0.5"/></geometry></collision>
    <visual name="box_025"><origin xyz="7.760539 6.335713 0.25" rpy="0 0 1.835506"/><geometry><box size="0.515349 0.416579 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_025"><origin xyz="7.760539 6.335713 0.25" rpy="0 0 1.835506"/><geometry><box size="0.515349 0.416579 0.5"/></geometry></collision>
    <visual name="box_026"><origin xyz="1.113974 8.314055 0.25" rpy="0 0 0"/><geometry><box size="0.789487 0.434562 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_026"><origin xyz="1.113974 8.314055 0.25" rpy="0 0 0"/><geometry><box size="0.789487 0.434562 0.5"/></geometry></collision>
    <visual name="cylinder_027"><origin xyz="7.284139 5.217005 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.198334" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_027"><origin xyz="7.284139 5.217005 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.198334" length="0.5"/></geometry></collision>
    <visual name="cylinder_028"><origin xyz="6.393995 4.747228 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.274581" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_028"><origin xyz="6.393995 4.747228 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.274581" length="0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="0.865116 5.105515 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.221895" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="0.865116 5.105515 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.221895" length="0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="4.044797 4.445626 0.25" rpy="0 0 0"/><geometry><box size="0.590839 0.716566 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="4.044797 4.445626 0.25" rpy="0 0 0"/><geometry><box size="0.590839 0.716566 0.5"/></geometry></collision>
    <visual name="cylinder_031"><origin xyz="6.335194 2.598043 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.256006" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_031"><origin xyz="6.335194 2.598043 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.256006" length="0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="9.086956 5.283193 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.268107" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="9.086956 5.283193 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.268107" length="0.5"/></geometry></collision>
    <visual name="cylinder_033"><origin xyz="6.606002 6.606207 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.257538" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_033"><origin xyz="6.606002 6.606207 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.257538" length="0.5"/></geometry></collision>
    <visual name="cylinder_034"><origin xyz="6.015755 5.947654 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.176847" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_034"><origin xyz="6.015755 5.947654 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.176847" length="0.5"/></geometry></collision>
    <visual name="cylinder_035"><origin xyz="1.333477 2.539596 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.255879" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_035"><origin xyz="1.333477 2.539596 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.255879" length="0.5"/></geometry></collision>
    <visual name="cylinder_036"><origin xyz="4.777134 7.794744 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.174659" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_036"><origin xyz="4.777134 7.794744 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.174659" length="0.5"/></geometry></collision>
    <visual name="box_037"><origin xyz="8.772419 4.170462 0.25" rpy="0 0 0"/><geometry><box size="0.328157 0.402477 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_037"><origin xyz="8.772419 4.170462 0.25" rpy="0 0 0"/><geometry><box size="0.328157 0.402477 0.5"/></geometry></collision>
    <visual name="cylinder_038"><origin xyz="1.073022 6.493526 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.360791" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_038"><origin xyz="1.073022 6.493526 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.360791" length="0.5"/></geometry></collision>
    <visual name="cylinder_039"><origin xyz="7.891111 7.720057 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.297986" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_039"><origin xyz="7.891111 7.720057 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.297986" length="0.5"/></geometry></collision>
    <visual name="box_040"><origin xyz="3.713188 5.929 0.25" rpy="0 0 0.371715"/><geometry><box size="0.545467 0.477916 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_040"><origin xyz="3.713188 5.929 0.25" rpy="0 0 0.371715"/><geometry><box size="0.545467 0.477916 0.5"/></geometry></collision>
    <visual name="cylinder_041"><origin xyz="4.639304 1.07053 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.321854" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_041"><origin xyz="4.639304 1.07053 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.321854" length="0.5"/></geometry></collision>
    <visual name="box_042"><origin xyz="4.593433 3.036253 0.25" rpy="0 0 0"/><geometry><box size="0.615279 0.330322 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_042"><origin xyz="4.593433 3.036253 0.25" rpy="0 0 0"/><geometry><box size="0.615279 0.330322 0.5"/></geometry></collision>
    <visual name="cylinder_043"><origin xyz="5.601491 7.194396 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.175256" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_043"><origin xyz="5.601491 7.194396 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.175256" length="0.5"/></geometry></collision>
    <visual name="cylinder_044"><origin xyz="1.086193 1.595762 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.31049" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_044"><origin xyz="1.086193 1.595762 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.31049" length="0.5"/></geometry></collision>
    <visual name="cylinder_045"><origin xyz="5.700936 8.706244 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.152667" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_045"><origin xyz="5.700936 8.706244 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.152667" length="0.5"/></geometry></collision>
    <visual name="box_046"><origin xyz="4.921752 8.977684 0.25" rpy="0 0 0"/><geometry><box size="0.37551 0.415321 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_046"><origin xyz="4.921752 8.977684 0.25" rpy="0 0 0"/><geometry><box size="0.37551 0.415321 0.5"/></geometry></collision>
    <visual name="box_047"><origin xyz="8.142216 5.406334 0.25" rpy="0 0 2.821284"/><geometry><box size="0.345804 0.309432 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_047"><origin xyz="8.142216 5.406334 0.25" rpy="0 0 2.821284"/><geometry><box size="0.345804 0.309432 0.5"/></geometry></collision>
    <visual name="box_048"><origin xyz="8.930292 2.84951 0.25" rpy="0 0 0"/><geometry><box size="0.457121 0.560369 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_048"><origin xyz="8.930292 2.84951 0.25" rpy="0 0 0"/><geometry><box size="0.457121 0.560369 0.5"/></geometry></collision>
    <visual name="cylinder_049"><origin xyz="5.273597 5.456396 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.19706" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_049"><origin xyz="5.273597 5.456396 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.19706" length="0.5"/></geometry></collision>
    <visual name="box_050"><origin xyz="2.201552 8.816409 0.25" rpy="0 0 0"/><geometry><box size="0.426375 0.851341 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_050"><origin xyz="2.201552 8.816409 0.25" rpy="0 0 0"/><geometry><box size="0.426375 0.851341 0.5"/></geometry></collision>
  </link>
</robot>
