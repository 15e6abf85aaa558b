<?xml version="1.0"?>
<!-- scenebench scene test-026 (small-obstacles-v0, seed 20026, hash 7ed875ca168cf43a) -->
<robot name="scene_test-026">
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
    <visual name="box_004"><origin xyz="3.323975 5.877907 0.25" rpy="0 0 2.78251"/><geometry><box size="0.437086 0.919713 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="3.323975 5.877907 0.25" rpy="0 0 2.78251"/><geometry><box size="0.437086 0.919713 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="8.233306 5.671066 0.25" rpy="0 0 2.413464"/><geometry><box size="0.55056 0.455335 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="8.233306 5.671066 0.25" rpy="0 0 2.413464"/><geometry><box size="0.55056 0.455335 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="2.807212 3.735008 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065731" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="2.807212 3.735008 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065731" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="6.929518 9.140328 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032267" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="6.929518 9.140328 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032267" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="1.338353 4.875832 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060253" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="1.338353 4.875832 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060253" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="1.734711 4.24354 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056894" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="1.734711 4.24354 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056894" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="2.895154 7.688964 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040357" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="2.895154 7.688964 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040357" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="1.01373 5.935718 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033312" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="1.01373 5.935718 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033312" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="8.810854 7.678499 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057257" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="8.810854 7.678499 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057257" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="8.450241 8.438443 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047975" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="8.450241 8.438443 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047975" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="9.321267 3.989706 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074637" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="9.321267 3.989706 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074637" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="1.364479 2.973805 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027551" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="1.364479 2.973805 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027551" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="6.526844 2.931499 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044758" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="6.526844 2.931499 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044758" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="5.764897 6.773284 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053787" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="5.764897 6.773284 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053787" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="7.577426 4.522493 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027819" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="7.577426 4.522493 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027819" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="5.466234 4.047877 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042554" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="5.466234 4.047877 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042554" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="8.768529 1.642288 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061234" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="8.768529 1.642288 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061234" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="8.079447 4.661559 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028243" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="8.079447 4.661559 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028243" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="3.618093 1.470439 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03812" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="3.618093 1.470439 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03812" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="0.778968 1.327681 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061321" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="0.778968 1.327681 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061321" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="6.713994 1.212443 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055791" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="6.713994 1.212443 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055791" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="2.080899 1.399668 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042706" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="2.080899 1.399668 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042706" length="0.5"/></geometry></collision>
  </link>
</robot>
