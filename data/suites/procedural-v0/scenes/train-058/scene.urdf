<?xml version="1.0"?>
<!-- scenebench scene train-058 (small-obstacles-v0, seed 58, hash 7d19e1507032e877) -->
<robot name="scene_train-058">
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
    <visual name="box_004"><origin xyz="3.128316 8.722369 0.25" rpy="0 0 2.6572"/><geometry><box size="0.545855 0.525052 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="3.128316 8.722369 0.25" rpy="0 0 2.6572"/><geometry><box size="0.545855 0.525052 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.477615 3.092259 0.25" rpy="0 0 2.906026"/><geometry><box size="0.483089 0.715943 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.477615 3.092259 0.25" rpy="0 0 2.906026"/><geometry><box size="0.483089 0.715943 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="5.336101 2.746485 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072527" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="5.336101 2.746485 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072527" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="4.235062 2.656559 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052996" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="4.235062 2.656559 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052996" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="9.335772 8.769347 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047504" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="9.335772 8.769347 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047504" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="2.124219 5.262515 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025432" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="2.124219 5.262515 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025432" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="6.793154 0.999439 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033092" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="6.793154 0.999439 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033092" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="8.364864 1.609315 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048156" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="8.364864 1.609315 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048156" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="0.647997 4.902297 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056866" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="0.647997 4.902297 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056866" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="8.665517 4.723044 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066075" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="8.665517 4.723044 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066075" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="7.440631 8.544596 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059092" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="7.440631 8.544596 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059092" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="8.374728 0.808239 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031728" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="8.374728 0.808239 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031728" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="8.080148 7.946555 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031204" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="8.080148 7.946555 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031204" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="1.452253 9.268147 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071761" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="1.452253 9.268147 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071761" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="8.74898 2.953431 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041861" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="8.74898 2.953431 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041861" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="7.630875 3.216463 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057795" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="7.630875 3.216463 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057795" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="3.5842 0.913166 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041589" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="3.5842 0.913166 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041589" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="4.747994 1.952376 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066284" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="4.747994 1.952376 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066284" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="3.138174 3.094369 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07427" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="3.138174 3.094369 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07427" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="3.701321 7.589645 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038599" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="3.701321 7.589645 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038599" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="2.987144 1.699272 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058664" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="2.987144 1.699272 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058664" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="4.121301 4.290206 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048597" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="4.121301 4.290206 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048597" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="4.903277 5.550232 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031206" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="4.903277 5.550232 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031206" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="9.042472 6.960011 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029629" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="9.042472 6.960011 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029629" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="6.824641 6.700577 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065413" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="6.824641 6.700577 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065413" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="6.038422 5.227714 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058427" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="6.038422 5.227714 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058427" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="1.269988 2.157908 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057812" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="1.269988 2.157908 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057812" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="1.646573 8.501413 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047414" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="1.646573 8.501413 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047414" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="4.495187 0.851636 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058656" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="4.495187 0.851636 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058656" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="5.660231 0.875391 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030226" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="5.660231 0.875391 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030226" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="4.142602 1.420549 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054369" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="4.142602 1.420549 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054369" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="3.249566 3.710329 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058351" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="3.249566 3.710329 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058351" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="9.079865 1.851469 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050545" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="9.079865 1.851469 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050545" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="2.87469 5.984576 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027568" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="2.87469 5.984576 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027568" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="1.23558 6.961811 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041141" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="1.23558 6.961811 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041141" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="2.438951 6.900199 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073886" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="2.438951 6.900199 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073886" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="6.517616 4.318391 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059811" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="6.517616 4.318391 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059811" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="7.327043 2.43822 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045778" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="7.327043 2.43822 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045778" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="8.074878 2.680615 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04011" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="8.074878 2.680615 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04011" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="5.693631 1.833631 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039661" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="5.693631 1.833631 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039661" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="2.791105 7.497105 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034764" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="2.791105 7.497105 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034764" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="4.28009 8.935747 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052233" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="4.28009 8.935747 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052233" length="0.5"/></geometry></collision>
  </link>
</robot>
