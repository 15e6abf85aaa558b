<?xml version="1.0"?>
<!-- scenebench scene train-034 (small-obstacles-v0, seed 34, hash c1126e7e1d51a9ea) -->
<robot name="scene_train-034">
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
    <visual name="box_004"><origin xyz="7.827628 8.731081 0.25" rpy="0 0 3.029016"/><geometry><box size="0.939833 0.712596 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="7.827628 8.731081 0.25" rpy="0 0 3.029016"/><geometry><box size="0.939833 0.712596 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="6.518281 3.993249 0.25" rpy="0 0 0.912337"/><geometry><box size="0.758545 0.683934 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="6.518281 3.993249 0.25" rpy="0 0 0.912337"/><geometry><box size="0.758545 0.683934 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="3.933228 5.36483 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033136" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="3.933228 5.36483 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033136" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="4.908152 9.340363 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025849" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="4.908152 9.340363 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025849" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="5.991419 9.350387 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044779" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="5.991419 9.350387 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044779" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="3.320732 5.555953 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033296" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="3.320732 5.555953 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033296" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="9.118849 3.426208 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057406" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="9.118849 3.426208 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057406" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="1.784373 5.485471 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035159" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="1.784373 5.485471 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035159" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="3.311151 3.692633 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039619" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="3.311151 3.692633 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039619" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="2.692735 1.231547 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036145" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="2.692735 1.231547 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036145" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="8.332496 2.460068 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073836" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="8.332496 2.460068 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073836" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="5.651621 6.392751 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032473" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="5.651621 6.392751 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032473" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="4.316533 2.744949 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073586" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="4.316533 2.744949 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073586" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="2.054091 3.595771 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04566" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="2.054091 3.595771 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04566" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="4.715089 3.368626 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052058" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="4.715089 3.368626 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052058" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="9.144264 8.705883 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061659" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="9.144264 8.705883 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061659" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="6.833213 2.027345 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051906" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="6.833213 2.027345 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051906" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="3.955065 8.374639 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049146" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="3.955065 8.374639 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049146" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="3.06407 7.562465 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041295" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="3.06407 7.562465 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041295" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="5.482272 6.932939 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052004" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="5.482272 6.932939 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052004" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="9.195436 6.159646 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026313" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="9.195436 6.159646 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026313" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="3.546936 9.167603 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067249" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="3.546936 9.167603 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067249" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="2.259973 2.382829 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057749" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="2.259973 2.382829 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057749" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="5.256854 2.051893 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072624" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="5.256854 2.051893 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072624" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="7.641468 1.399008 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054609" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="7.641468 1.399008 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054609" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="3.014656 8.448901 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050244" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="3.014656 8.448901 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050244" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="6.344173 5.784368 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044705" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="6.344173 5.784368 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044705" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="1.287299 2.502214 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068701" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="1.287299 2.502214 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068701" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="5.887858 2.699554 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054188" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="5.887858 2.699554 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054188" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="4.527401 6.138903 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036783" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="4.527401 6.138903 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036783" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="3.612338 0.667105 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069403" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="3.612338 0.667105 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069403" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="2.500248 4.12684 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072736" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="2.500248 4.12684 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072736" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="1.083216 9.146062 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057742" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="1.083216 9.146062 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057742" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="6.677987 8.865114 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034767" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="6.677987 8.865114 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034767" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="8.209691 0.993862 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058142" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="8.209691 0.993862 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058142" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="7.960963 3.419205 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040531" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="7.960963 3.419205 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040531" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="7.583259 4.696775 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045472" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="7.583259 4.696775 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045472" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="2.586466 6.603985 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028205" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="2.586466 6.603985 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028205" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="4.18469 3.629094 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036372" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="4.18469 3.629094 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036372" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="1.774001 8.047313 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027285" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="1.774001 8.047313 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027285" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="3.460833 1.720433 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07488" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="3.460833 1.720433 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07488" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="3.785887 4.693022 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055276" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="3.785887 4.693022 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055276" length="0.5"/></geometry></collision>
  </link>
</robot>
