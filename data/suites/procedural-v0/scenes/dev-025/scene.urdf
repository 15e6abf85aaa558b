<?xml version="1.0"?>
<!-- scenebench scene dev-025 (clutter-v0, seed 10025, hash 1c0eab85001a7878) -->
<robot name="scene_dev-025">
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
    <visual name="box_004"><origin xyz="4.725387 1.892111 0.25" rpy="0 0 0"/><geometry><box size="0.677207 0.490867 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="4.725387 1.892111 0.25" rpy="0 0 0"/><geometry><box size="0.677207 0.490867 0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="7.936908 7.352526 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.190639" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="7.936908 7.352526 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.190639" length="0.5"/></geometry></collision>
    <visual name="cylinder_006"><origin xyz="4.118944 5.727943 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.234642" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_006"><origin xyz="4.118944 5.727943 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.234642" length="0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="6.199974 5.718651 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.208779" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="6.199974 5.718651 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.208779" length="0.5"/></geometry></collision>
    <visual name="cylinder_008"><origin xyz="8.697188 8.859444 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.258297" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_008"><origin xyz="8.697188 8.859444 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.258297" length="0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="1.183392 1.94277 0.25" rpy="0 0 0"/><geometry><box size="0.880781 0.622004 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="1.183392 1.94277 0.25" rpy="0 0 0"/><geometry><box size="0.880781 0.622004 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="5.082225 4.003659 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.20105" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="5.082225 4.003659 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.20105" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="7.908899 1.091755 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.302514" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="7.908899 1.091755 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.302514" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="9.014929 6.485542 0.25" rpy="0 0 2.602889"/><geometry><box size="0.356794 0.684248 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="9.014929 6.485542 0.25" rpy="0 0 2.602889"/><geometry><box size="0.356794 0.684248 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="1.268997 4.594143 0.25" rpy="0 0 0"/><geometry><box size="0.556733 0.434922 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="1.268997 4.594143 0.25" rpy="0 0 0"/><geometry><box size="0.556733 0.434922 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="4.957171 7.189145 0.25" rpy="0 0 0"/><geometry><box size="0.430309 0.58789 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="4.957171 7.189145 0.25" rpy="0 0 0"/><geometry><box size="0.430309 0.58789 0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="8.389854 4.757151 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.24772" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="8.389854 4.757151 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.24772" length="0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="0.914767 5.549839 0.25" rpy="0 0 2.761437"/><geometry><box size="0.34103 0.340324 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="0.914767 5.549839 0.25" rpy="0 0 2.761437"/><geometry><box size="0.34103 0.340324 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="8.914929 3.253375 0.25" rpy="0 0 1.761998"/><geometry><box size="0.850258 0.336323 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="8.914929 3.253375 0.25" rpy="0 0 1.761998"/><geometry><box size="0.850258 0.336323 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="6.476522 2.38374 0.25" rpy="0 0 0"/><geometry><box size="0.774353 0.464617 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="6.476522 2.38374 0.25" rpy="0 0 0"/><geometry><box size="0.774353 0.464617 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="6.041172 6.847439 0.25" rpy="0 0 0"/><geometry><box size="0.575948 0.482409 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="6.041172 6.847439 0.25" rpy="0 0 0"/><geometry><box size="0.575948 0.482409 0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="6.887047 9.01844 0.25" rpy="0 0 0"/><geometry><box size="0.984229 0.391986 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="6.887047 9.01844 0.25" rpy="0 0 0"/><geometry><box size="0.984229 0.391986 0.5"/></geometry></collision>
    <visual name="cylinder_021"><origin xyz="5.284867 9.057898 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.304109" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_021"><origin xyz="5.284867 9.057898 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.304109" length="0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="2.929013 3.593993 0.25" rpy="0 0 0"/><geometry><box size="0.63938 0.597162 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="2.929013 3.593993 0.25" rpy="0 0 0"/><geometry><box size="0.63938 0.597162 0.5"/></geometry></collision>
    <visual name="cylinder_023"><origin xyz="2.601937 0.977831 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.285487" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_023"><origin xyz="2.601937 0.977831 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.285487" length="0.5"/></geometry></collision>
    <visual name="box_024"><origin xyz="6.056199 1.120922 0.25" rpy="0 0 2.996156"/><geometry><box size="0.549773 0.503405 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_024"><origin xyz="6.056199 1.120922 0.25" rpy="0 0 2.996156"/><geometry><box size="0.549773 0.503405 0.5"/></geometry></collision>
    <visual name="box_025"><origin xyz="2.822794 6.931975 0.25" rpy="0 0 2.78993"/><geometry><box size="0.826146 0.857016 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_025"><origin xyz="2.822794 6.931975 0.25" rpy="0 0 2.78993"/><geometry><box size="0.826146 0.857016 0.5"/></geometry></collision>
  </link>
</robot>
