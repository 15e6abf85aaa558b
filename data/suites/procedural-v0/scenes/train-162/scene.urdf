<?xml version="1.0"?>
<!-- scenebench scene train-162 (small-obstacles-v0, seed 162, hash 6a758e19a29c7d58) -->
<robot name="scene_train-162">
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
    <visual name="box_004"><origin xyz="5.928512 2.466654 0.25" rpy="0 0 1.852267"/><geometry><box size="0.527473 0.767592 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.928512 2.466654 0.25" rpy="0 0 1.852267"/><geometry><box size="0.527473 0.767592 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.128825 7.903797 0.25" rpy="0 0 0.142364"/><geometry><box size="0.502498 0.993117 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.128825 7.903797 0.25" rpy="0 0 0.142364"/><geometry><box size="0.502498 0.993117 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="4.08651 4.94237 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044021" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="4.08651 4.94237 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044021" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="3.897328 2.940792 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027091" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="3.897328 2.940792 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027091" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="7.303214 1.386495 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045259" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="7.303214 1.386495 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045259" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="2.843031 6.66131 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051845" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="2.843031 6.66131 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051845" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="3.423326 4.054063 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067985" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="3.423326 4.054063 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067985" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="8.418535 3.58098 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072278" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="8.418535 3.58098 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072278" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="5.683881 8.508313 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06539" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="5.683881 8.508313 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06539" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="5.257261 3.0911 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059911" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="5.257261 3.0911 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059911" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="5.31906 3.783839 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027182" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="5.31906 3.783839 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027182" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="7.635409 7.54477 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038142" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="7.635409 7.54477 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038142" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="9.119007 7.72452 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040727" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="9.119007 7.72452 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040727" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="7.938591 5.089041 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036719" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="7.938591 5.089041 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036719" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="1.820634 5.276187 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071634" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="1.820634 5.276187 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071634" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="6.948863 8.023235 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="6.948863 8.023235 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="1.265788 4.407461 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05673" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="1.265788 4.407461 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05673" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="3.174063 5.2581 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063319" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="3.174063 5.2581 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063319" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="9.322903 0.616585 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059751" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="9.322903 0.616585 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059751" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="5.714671 3.401793 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030109" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="5.714671 3.401793 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030109" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="8.493466 7.675392 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034654" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="8.493466 7.675392 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034654" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="1.056321 8.778062 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07171" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="1.056321 8.778062 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07171" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="6.567417 8.875866 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058994" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="6.567417 8.875866 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058994" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="3.626816 7.286893 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026412" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="3.626816 7.286893 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026412" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="7.352026 5.393933 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069169" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="7.352026 5.393933 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069169" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="1.751 6.858014 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06638" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="1.751 6.858014 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06638" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="2.938991 7.757435 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026556" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="2.938991 7.757435 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026556" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="3.125537 1.813097 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036799" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="3.125537 1.813097 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036799" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="6.262128 6.60849 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063185" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="6.262128 6.60849 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063185" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="3.299559 0.690048 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047876" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="3.299559 0.690048 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047876" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="2.925129 5.982868 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060457" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="2.925129 5.982868 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060457" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="7.247123 4.576313 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063141" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="7.247123 4.576313 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063141" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="8.445686 4.257864 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067719" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="8.445686 4.257864 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067719" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="1.104013 1.956743 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045281" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="1.104013 1.956743 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045281" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="2.75059 2.2877 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055341" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="2.75059 2.2877 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055341" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="8.171961 6.170602 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069889" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="8.171961 6.170602 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069889" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="5.094708 8.711236 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062727" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="5.094708 8.711236 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062727" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="3.483034 3.39013 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054978" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="3.483034 3.39013 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054978" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="5.541399 1.240671 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035938" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="5.541399 1.240671 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035938" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="4.692751 7.936195 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07375" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="4.692751 7.936195 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07375" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="8.948718 5.565805 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027701" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="8.948718 5.565805 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027701" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="5.571228 6.661973 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058119" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="5.571228 6.661973 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058119" length="0.5"/></geometry></collision>
    <visual name="post_046"><origin xyz="4.64077 1.575651 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032235" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_046"><origin xyz="4.64077 1.575651 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032235" length="0.5"/></geometry></collision>
    <visual name="post_047"><origin xyz="2.839499 3.983147 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061613" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_047"><origin xyz="2.839499 3.983147 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061613" length="0.5"/></geometry></collision>
    <visual name="post_048"><origin xyz="5.361253 5.469101 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039508" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_048"><origin xyz="5.361253 5.469101 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039508" length="0.5"/></geometry></collision>
    <visual name="post_049"><origin xyz="7.692148 9.035192 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054117" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_049"><origin xyz="7.692148 9.035192 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054117" length="0.5"/></geometry></collision>
    <visual name="post_050"><origin xyz="4.548093 3.420196 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045032" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_050"><origin xyz="4.548093 3.420196 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045032" length="0.5"/></geometry></collision>
    <visual name="post_051"><origin xyz="4.032174 2.230926 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050516" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_051"><origin xyz="4.032174 2.230926 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050516" length="0.5"/></geometry></collision>
    <visual name="post_052"><origin xyz="7.883178 3.368728 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052095" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_052"><origin xyz="7.883178 3.368728 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052095" length="0.5"/></geometry></collision>
    <visual name="post_053"><origin xyz="7.034823 6.684088 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05918" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_053"><origin xyz="7.034823 6.684088 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05918" length="0.5"/></geometry></collision>
    <visual name="post_054"><origin xyz="5.788239 9.21169 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029085" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_054"><origin xyz="5.788239 9.21169 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029085" length="0.5"/></geometry></collision>
    <visual name="post_055"><origin xyz="3.717919 1.646625 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060425" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_055"><origin xyz="3.717919 1.646625 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060425" length="0.5"/></geometry></collision>
    <visual name="post_056"><origin xyz="7.018411 0.892929 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057148" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_056"><origin xyz="7.018411 0.892929 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057148" length="0.5"/></geometry></collision>
    <visual name="post_057"><origin xyz="6.293964 5.02177 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043179" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_057"><origin xyz="6.293964 5.02177 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043179" length="0.5"/></geometry></collision>
    <visual name="post_058"><origin xyz="5.016016 9.273852 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03879" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_058"><origin xyz="5.016016 9.273852 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03879" length="0.5"/></geometry></collision>
    <visual name="post_059"><origin xyz="1.735674 3.110426 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05157" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_059"><origin xyz="1.735674 3.110426 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05157" length="0.5"/></geometry></collision>
    <visual name="post_060"><origin xyz="4.668243 7.085116 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032882" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_060"><origin xyz="4.668243 7.085116 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032882" length="0.5"/></geometry></collision>
    <visual name="post_061"><origin xyz="4.139771 6.479968 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030479" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_061"><origin xyz="4.139771 6.479968 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030479" length="0.5"/></geometry></collision>
    <visual name="post_062"><origin xyz="4.69026 5.054618 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041966" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_062"><origin xyz="4.69026 5.054618 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041966" length="0.5"/></geometry></collision>
    <visual name="post_063"><origin xyz="7.928387 8.04319 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073301" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_063"><origin xyz="7.928387 8.04319 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073301" length="0.5"/></geometry></collision>
    <visual name="post_064"><origin xyz="2.133867 1.327387 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043993" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_064"><origin xyz="2.133867 1.327387 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043993" length="0.5"/></geometry></collision>
    <visual name="post_065"><origin xyz="1.383331 2.504285 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030267" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_065"><origin xyz="1.383331 2.504285 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030267" length="0.5"/></geometry></collision>
    <visual name="post_066"><origin xyz="7.920447 0.622572 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034643" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_066"><origin xyz="7.920447 0.622572 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034643" length="0.5"/></geometry></collision>
    <visual name="post_067"><origin xyz="6.01654 7.228145 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058237" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_067"><origin xyz="6.01654 7.228145 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058237" length="0.5"/></geometry></collision>
    <visual name="post_068"><origin xyz="8.842356 3.093036 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070032" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_068"><origin xyz="8.842356 3.093036 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070032" length="0.5"/></geometry></collision>
    <visual name="post_069"><origin xyz="6.281571 1.159456 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072114" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_069"><origin xyz="6.281571 1.159456 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072114" length="0.5"/></geometry></collision>
    <visual name="post_070"><origin xyz="1.725526 5.886608 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036815" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_070"><origin xyz="1.725526 5.886608 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036815" length="0.5"/></geometry></collision>
    <visual name="post_071"><origin xyz="7.747779 2.338519 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068175" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_071"><origin xyz="7.747779 2.338519 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068175" length="0.5"/></geometry></collision>
    <visual name="post_072"><origin xyz="2.384584 4.402529 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033356" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_072"><origin xyz="2.384584 4.402529 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033356" length="0.5"/></geometry></collision>
    <visual name="post_073"><origin xyz="6.515303 5.858846 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071023" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_073"><origin xyz="6.515303 5.858846 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071023" length="0.5"/></geometry></collision>
    <visual name="post_074"><origin xyz="0.769749 2.417067 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039612" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_074"><origin xyz="0.769749 2.417067 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039612" length="0.5"/></geometry></collision>
    <visual name="post_075"><origin xyz="5.07867 6.319783 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046201" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_075"><origin xyz="5.07867 6.319783 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046201" length="0.5"/></geometry></collision>
  </link>
</robot>
