<?xml version="1.0"?>
<!-- scenebench scene train-191 (mixed-v0, seed 191, hash 43052720053ed558) -->
<robot name="scene_train-191">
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
    <visual name="wall_004"><origin xyz="0.743867 5.862154 0.25" rpy="0 0 0"/><geometry><box size="1.287734 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="0.743867 5.862154 0.25" rpy="0 0 0"/><geometry><box size="1.287734 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="6.143867 5.862154 0.25" rpy="0 0 0"/><geometry><box size="7.512266 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="6.143867 5.862154 0.25" rpy="0 0 0"/><geometry><box size="7.512266 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="3.847516 7.514708 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.266393" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="3.847516 7.514708 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.266393" length="0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="7.572328 3.970387 0.25" rpy="0 0 0"/><geometry><box size="0.56704 0.698072 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="7.572328 3.970387 0.25" rpy="0 0 0"/><geometry><box size="0.56704 0.698072 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="3.924659 3.144731 0.25" rpy="0 0 0"/><geometry><box size="0.679709 0.979756 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="3.924659 3.144731 0.25" rpy="0 0 0"/><geometry><box size="0.679709 0.979756 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="2.752615 1.480727 0.25" rpy="0 0 0"/><geometry><box size="0.462959 0.502258 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="2.752615 1.480727 0.25" rpy="0 0 0"/><geometry><box size="0.462959 0.502258 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="6.685346 8.893917 0.25" rpy="0 0 0"/><geometry><box size="0.851313 0.939278 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="6.685346 8.893917 0.25" rpy="0 0 0"/><geometry><box size="0.851313 0.939278 0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="6.265454 7.002948 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.302094" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="6.265454 7.002948 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.302094" length="0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="3.845393 8.763321 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.204139" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="3.845393 8.763321 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.204139" length="0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="4.668802 1.343863 0.25" rpy="0 0 0"/><geometry><box size="0.677303 0.871424 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="4.668802 1.343863 0.25" rpy="0 0 0"/><geometry><box size="0.677303 0.871424 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="1.013438 2.103836 0.25" rpy="0 0 0.470106"/><geometry><box size="0.447726 0.506416 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="1.013438 2.103836 0.25" rpy="0 0 0.470106"/><geometry><box size="0.447726 0.506416 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="7.444203 7.007861 0.25" rpy="0 0 0"/><geometry><box size="0.520967 0.906911 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="7.444203 7.007861 0.25" rpy="0 0 0"/><geometry><box size="0.520967 0.906911 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="2.788932 8.732222 0.25" rpy="0 0 1.083693"/><geometry><box size="0.329527 0.533234 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="2.788932 8.732222 0.25" rpy="0 0 1.083693"/><geometry><box size="0.329527 0.533234 0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="8.279976 8.661873 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.379979" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="8.279976 8.661873 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.379979" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="9.001634 3.814179 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062663" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="9.001634 3.814179 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062663" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="0.826776 8.332541 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060787" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="0.826776 8.332541 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060787" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="2.746323 7.330821 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061484" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="2.746323 7.330821 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061484" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="1.562644 1.413697 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044489" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="1.562644 1.413697 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044489" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="1.821897 2.638085 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052201" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="1.821897 2.638085 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052201" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="8.869436 4.960086 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066891" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="8.869436 4.960086 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066891" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="3.748843 1.464336 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060891" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="3.748843 1.464336 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060891" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="2.985625 6.550265 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034384" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="2.985625 6.550265 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034384" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="5.584449 9.24015 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036938" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="5.584449 9.24015 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036938" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="5.590117 1.639006 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048405" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="5.590117 1.639006 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048405" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="6.289006 1.801367 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059743" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="6.289006 1.801367 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059743" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="1.587839 7.908143 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04335" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="1.587839 7.908143 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04335" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="6.163442 0.865311 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033566" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="6.163442 0.865311 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033566" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="3.523606 4.477489 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040114" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="3.523606 4.477489 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040114" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="4.67858 8.040181 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057564" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="4.67858 8.040181 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057564" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="8.169667 2.950738 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025005" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="8.169667 2.950738 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025005" length="0.5"/></geometry></collision>
  </link>
</robot>
