<?xml version="1.0"?>
<!-- scenebench scene train-106 (small-obstacles-v0, seed 106, hash 556c71db26826723) -->
<robot name="scene_train-106">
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
    <visual name="box_004"><origin xyz="1.460233 3.290931 0.25" rpy="0 0 0.173566"/><geometry><box size="0.515025 0.592986 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.460233 3.290931 0.25" rpy="0 0 0.173566"/><geometry><box size="0.515025 0.592986 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="8.810672 8.769591 0.25" rpy="0 0 0.847733"/><geometry><box size="0.549292 0.942033 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="8.810672 8.769591 0.25" rpy="0 0 0.847733"/><geometry><box size="0.549292 0.942033 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="5.384346 6.796276 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063066" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="5.384346 6.796276 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063066" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="1.622 8.590651 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030209" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="1.622 8.590651 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030209" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="6.994224 8.025092 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026036" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="6.994224 8.025092 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026036" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="3.726236 4.735504 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057931" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="3.726236 4.735504 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057931" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="2.56877 8.615939 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074536" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="2.56877 8.615939 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074536" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="5.678884 4.041389 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058453" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="5.678884 4.041389 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058453" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="2.244978 7.738476 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043735" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="2.244978 7.738476 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043735" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="4.971843 9.225621 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064551" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="4.971843 9.225621 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064551" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="4.247262 2.796659 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054568" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="4.247262 2.796659 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054568" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="4.728025 3.21291 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047779" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="4.728025 3.21291 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047779" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="2.410992 4.099299 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032813" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="2.410992 4.099299 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032813" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="3.141551 5.085135 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070326" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="3.141551 5.085135 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070326" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="1.246677 9.296301 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029107" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="1.246677 9.296301 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029107" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="8.605987 4.64988 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065055" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="8.605987 4.64988 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065055" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="6.893821 2.50687 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062963" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="6.893821 2.50687 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062963" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="9.182546 5.967794 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049612" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="9.182546 5.967794 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049612" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="0.795056 4.076275 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051439" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="0.795056 4.076275 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051439" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="6.450446 5.46494 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07457" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="6.450446 5.46494 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07457" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="8.72179 5.642938 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027418" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="8.72179 5.642938 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027418" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="8.112137 6.166911 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067524" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="8.112137 6.166911 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067524" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="6.711973 3.726799 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047601" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="6.711973 3.726799 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047601" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="8.17343 6.802392 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035693" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="8.17343 6.802392 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035693" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="7.013303 6.086056 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02979" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="7.013303 6.086056 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02979" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="5.50875 0.907131 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043596" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="5.50875 0.907131 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043596" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="7.620725 2.652692 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045557" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="7.620725 2.652692 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045557" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="3.297132 1.912818 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051094" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="3.297132 1.912818 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051094" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="6.900427 1.783816 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04395" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="6.900427 1.783816 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04395" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="8.746053 0.888033 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048213" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="8.746053 0.888033 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048213" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="5.742011 1.617051 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03152" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="5.742011 1.617051 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03152" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="1.753158 1.219979 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066068" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="1.753158 1.219979 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066068" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="0.83074 8.845714 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064218" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="0.83074 8.845714 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064218" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="7.943375 5.586775 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044752" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="7.943375 5.586775 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044752" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="7.407652 7.14946 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063349" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="7.407652 7.14946 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063349" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="2.227989 2.100408 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030579" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="2.227989 2.100408 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030579" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="6.230711 1.3441 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070168" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="6.230711 1.3441 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070168" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="2.599044 9.262955 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034151" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="2.599044 9.262955 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034151" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="2.294181 6.979198 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056271" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="2.294181 6.979198 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056271" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="2.564494 0.778144 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03303" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="2.564494 0.778144 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03303" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="8.790637 6.918886 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032519" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="8.790637 6.918886 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032519" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="6.194803 7.839161 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047368" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="6.194803 7.839161 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047368" length="0.5"/></geometry></collision>
  </link>
</robot>
