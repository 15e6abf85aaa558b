<?xml version="1.0"?>
<!-- scenebench scene train-170 (small-obstacles-v0, seed 170, hash 0cefca886741be83) -->
<robot name="scene_train-170">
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
    <visual name="box_004"><origin xyz="8.544502 8.86102 0.25" rpy="0 0 1.421499"/><geometry><box size="0.447822 0.607385 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="8.544502 8.86102 0.25" rpy="0 0 1.421499"/><geometry><box size="0.447822 0.607385 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="0.997029 5.883849 0.25" rpy="0 0 1.826824"/><geometry><box size="0.889146 0.562891 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="0.997029 5.883849 0.25" rpy="0 0 1.826824"/><geometry><box size="0.889146 0.562891 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="2.030866 3.977978 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04649" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="2.030866 3.977978 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04649" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="2.920223 8.47128 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061152" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="2.920223 8.47128 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061152" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="4.807905 4.535922 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041687" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="4.807905 4.535922 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041687" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="8.686698 1.424927 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052927" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="8.686698 1.424927 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052927" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="7.614424 4.375801 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07156" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="7.614424 4.375801 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07156" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="2.980723 7.902726 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038104" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="2.980723 7.902726 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038104" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="4.790617 2.84983 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037734" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="4.790617 2.84983 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037734" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="6.719589 7.16433 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073287" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="6.719589 7.16433 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073287" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="5.278529 6.730552 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057053" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="5.278529 6.730552 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057053" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="1.032385 1.876024 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040389" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="1.032385 1.876024 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040389" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="7.169102 9.371964 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05539" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="7.169102 9.371964 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05539" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="8.697718 2.385429 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062273" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="8.697718 2.385429 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062273" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="6.933081 4.549246 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067128" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="6.933081 4.549246 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067128" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="2.189056 6.260769 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039176" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="2.189056 6.260769 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039176" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="6.630061 2.866098 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037701" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="6.630061 2.866098 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037701" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="8.46025 6.910262 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032558" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="8.46025 6.910262 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032558" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="3.90631 6.730066 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03265" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="3.90631 6.730066 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03265" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="2.7735 3.655811 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040213" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="2.7735 3.655811 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040213" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="6.506787 9.324728 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046804" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="6.506787 9.324728 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046804" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="2.663142 6.72384 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073116" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="2.663142 6.72384 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073116" length="0.5"/></geometry></collision>
  </link>
</robot>
