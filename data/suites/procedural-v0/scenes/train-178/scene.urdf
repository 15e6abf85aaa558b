<?xml version="1.0"?>
<!-- scenebench scene train-178 (small-obstacles-v0, seed 178, hash 42e552dd139dfe45) -->
<robot name="scene_train-178">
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
    <visual name="box_004"><origin xyz="5.926593 7.975494 0.25" rpy="0 0 0.766225"/><geometry><box size="0.844161 0.474342 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.926593 7.975494 0.25" rpy="0 0 0.766225"/><geometry><box size="0.844161 0.474342 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="4.628344 7.248198 0.25" rpy="0 0 2.902854"/><geometry><box size="0.746762 0.608668 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="4.628344 7.248198 0.25" rpy="0 0 2.902854"/><geometry><box size="0.746762 0.608668 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="4.850726 9.2822 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059477" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="4.850726 9.2822 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059477" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="4.905538 1.846799 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029579" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="4.905538 1.846799 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029579" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="8.014838 3.810405 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04875" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="8.014838 3.810405 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04875" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="1.314373 2.330223 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059381" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="1.314373 2.330223 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059381" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="7.688405 4.790663 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063378" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="7.688405 4.790663 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063378" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="2.274263 3.087454 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047682" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="2.274263 3.087454 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047682" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="5.064745 3.897197 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070362" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="5.064745 3.897197 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070362" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="6.643171 4.841132 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043101" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="6.643171 4.841132 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043101" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="3.262694 1.965822 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045488" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="3.262694 1.965822 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045488" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="2.49233 1.232526 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028908" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="2.49233 1.232526 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028908" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="2.567746 8.725801 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044595" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="2.567746 8.725801 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044595" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="1.666612 6.610421 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070524" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="1.666612 6.610421 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070524" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="1.052062 6.008459 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028569" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="1.052062 6.008459 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028569" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="6.020228 0.954454 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052881" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="6.020228 0.954454 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052881" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="3.535068 1.512723 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025941" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="3.535068 1.512723 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025941" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="8.273151 7.952384 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047093" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="8.273151 7.952384 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047093" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="6.173324 4.04524 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064269" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="6.173324 4.04524 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064269" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="6.840382 6.340536 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035255" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="6.840382 6.340536 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035255" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="7.475472 8.410834 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072098" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="7.475472 8.410834 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072098" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="4.78221 5.655833 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053469" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="4.78221 5.655833 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053469" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="1.398099 4.773487 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047739" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="1.398099 4.773487 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047739" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="7.4778 6.904328 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043955" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="7.4778 6.904328 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043955" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="9.215406 8.565918 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067787" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="9.215406 8.565918 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067787" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="4.30922 3.378142 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041021" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="4.30922 3.378142 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041021" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="0.856187 0.790389 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038743" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="0.856187 0.790389 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038743" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="0.984924 8.557318 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034074" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="0.984924 8.557318 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034074" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="1.651631 7.663156 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069471" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="1.651631 7.663156 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069471" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="2.058261 3.748135 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068946" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="2.058261 3.748135 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068946" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="9.147638 3.634813 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054172" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="9.147638 3.634813 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054172" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="1.982056 0.975943 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049769" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="1.982056 0.975943 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049769" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="4.623465 4.995901 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070364" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="4.623465 4.995901 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070364" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="7.545275 5.950837 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025114" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="7.545275 5.950837 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025114" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="1.211294 2.967811 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05823" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="1.211294 2.967811 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05823" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="6.758118 3.804125 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031693" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="6.758118 3.804125 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031693" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="6.558229 1.667492 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059616" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="6.558229 1.667492 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059616" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="2.92967 5.550014 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053166" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="2.92967 5.550014 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053166" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="8.412894 7.429887 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041388" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="8.412894 7.429887 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041388" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="0.914295 3.814807 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065961" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="0.914295 3.814807 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065961" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="1.552512 8.818772 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027511" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="1.552512 8.818772 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027511" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="6.050711 5.908151 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056087" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="6.050711 5.908151 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056087" length="0.5"/></geometry></collision>
  </link>
</robot>
