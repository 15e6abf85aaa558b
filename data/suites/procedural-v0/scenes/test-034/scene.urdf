<?xml version="1.0"?>
<!-- scenebench scene test-034 (small-obstacles-v0, seed 20034, hash 95dde762f426dcad) -->
<robot name="scene_test-034">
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
    <visual name="box_004"><origin xyz="6.481803 4.086816 0.25" rpy="0 0 1.946434"/><geometry><box size="0.882798 0.553954 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="6.481803 4.086816 0.25" rpy="0 0 1.946434"/><geometry><box size="0.882798 0.553954 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="5.544528 8.321777 0.25" rpy="0 0 0.921335"/><geometry><box size="0.425848 0.62684 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="5.544528 8.321777 0.25" rpy="0 0 0.921335"/><geometry><box size="0.425848 0.62684 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="5.854715 7.328712 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036509" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="5.854715 7.328712 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036509" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="3.317532 8.57439 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032253" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="3.317532 8.57439 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032253" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="4.483078 1.645949 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036862" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="4.483078 1.645949 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036862" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="6.405761 0.951412 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064034" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="6.405761 0.951412 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064034" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="4.669065 6.337933 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028049" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="4.669065 6.337933 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028049" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="9.299058 3.047019 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02946" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="9.299058 3.047019 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02946" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="6.586903 2.323686 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034886" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="6.586903 2.323686 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034886" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="0.904481 2.515627 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032112" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="0.904481 2.515627 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032112" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="5.661345 2.584243 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063966" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="5.661345 2.584243 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063966" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="8.838911 8.220264 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05532" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="8.838911 8.220264 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05532" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="3.276384 4.384954 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048198" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="3.276384 4.384954 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048198" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="1.756867 1.989838 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036474" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="1.756867 1.989838 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036474" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="4.774988 4.931353 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031179" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="4.774988 4.931353 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031179" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="2.145999 3.917829 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026612" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="2.145999 3.917829 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026612" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="9.211522 6.840512 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060273" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="9.211522 6.840512 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060273" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="0.766283 1.744162 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05005" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="0.766283 1.744162 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05005" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="1.298606 7.548927 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064701" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="1.298606 7.548927 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064701" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="8.400233 9.048942 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039109" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="8.400233 9.048942 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039109" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="7.633182 3.146094 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032897" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="7.633182 3.146094 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032897" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="6.492414 7.224339 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066506" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="6.492414 7.224339 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066506" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="4.542935 0.760351 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045374" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="4.542935 0.760351 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045374" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="8.787313 0.610457 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03688" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="8.787313 0.610457 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03688" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="3.732943 3.078731 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054568" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="3.732943 3.078731 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054568" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="7.422063 3.712707 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038536" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="7.422063 3.712707 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038536" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="5.929474 1.654503 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066203" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="5.929474 1.654503 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066203" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="1.130266 3.661039 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069011" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="1.130266 3.661039 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069011" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="6.79307 5.492574 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035393" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="6.79307 5.492574 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035393" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="7.154338 2.816777 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036819" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="7.154338 2.816777 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036819" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="7.486835 7.074788 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045469" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="7.486835 7.074788 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045469" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="4.954877 7.77809 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044352" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="4.954877 7.77809 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044352" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="2.501534 7.877981 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026069" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="2.501534 7.877981 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026069" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="8.888412 1.743748 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049589" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="8.888412 1.743748 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049589" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="6.392004 8.874173 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031234" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="6.392004 8.874173 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031234" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="3.137839 6.410404 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061139" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="3.137839 6.410404 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061139" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="3.773198 5.383932 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029529" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="3.773198 5.383932 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029529" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="1.290095 9.367156 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059861" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="1.290095 9.367156 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059861" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="1.806669 2.821145 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067565" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="1.806669 2.821145 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067565" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="1.629293 4.75866 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061182" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="1.629293 4.75866 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061182" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="8.167016 6.919614 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048933" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="8.167016 6.919614 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048933" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="4.377807 9.114037 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044662" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="4.377807 9.114037 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044662" length="0.5"/></geometry></collision>
  </link>
</robot>
