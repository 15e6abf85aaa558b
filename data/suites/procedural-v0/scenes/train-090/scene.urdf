<?xml version="1.0"?>
<!-- scenebench scene train-090 (small-obstacles-v0, seed 90, hash 197b78fe33085891) -->
<robot name="scene_train-090">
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
    <visual name="box_004"><origin xyz="3.748861 6.782592 0.25" rpy="0 0 2.187529"/><geometry><box size="0.711116 0.65101 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="3.748861 6.782592 0.25" rpy="0 0 2.187529"/><geometry><box size="0.711116 0.65101 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.328827 6.958479 0.25" rpy="0 0 0.001177"/><geometry><box size="0.914281 0.649357 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.328827 6.958479 0.25" rpy="0 0 0.001177"/><geometry><box size="0.914281 0.649357 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="1.389627 8.306494 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050424" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="1.389627 8.306494 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050424" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="6.615073 6.847301 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038697" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="6.615073 6.847301 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038697" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="8.256749 0.712448 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070717" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="8.256749 0.712448 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070717" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="1.282256 3.178179 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043304" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="1.282256 3.178179 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043304" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="5.567783 8.975595 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045562" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="5.567783 8.975595 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045562" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="4.145617 8.648746 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044958" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="4.145617 8.648746 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044958" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="1.51184 0.98013 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036778" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="1.51184 0.98013 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036778" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="9.341967 2.157112 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049837" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="9.341967 2.157112 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049837" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="1.185581 2.223256 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028153" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="1.185581 2.223256 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028153" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="4.800681 5.314088 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073095" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="4.800681 5.314088 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073095" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="2.169712 8.364065 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040615" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="2.169712 8.364065 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040615" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="3.051002 2.139499 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041052" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="3.051002 2.139499 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041052" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="1.144762 5.224422 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030744" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="1.144762 5.224422 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030744" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="4.870563 1.592241 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032806" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="4.870563 1.592241 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032806" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="7.679563 4.106303 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068858" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="7.679563 4.106303 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068858" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="1.923485 5.149792 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057552" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="1.923485 5.149792 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057552" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="2.17503 4.285819 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063548" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="2.17503 4.285819 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063548" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="8.568929 6.604277 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052147" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="8.568929 6.604277 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052147" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="6.206305 4.546506 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053762" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="6.206305 4.546506 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053762" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="8.283651 8.543652 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039173" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="8.283651 8.543652 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039173" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="6.896584 7.673697 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031021" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="6.896584 7.673697 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031021" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="2.672477 6.101171 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05332" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="2.672477 6.101171 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05332" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="9.305471 5.046171 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047642" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="9.305471 5.046171 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047642" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="2.831676 9.247881 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043348" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="2.831676 9.247881 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043348" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="3.756595 2.49992 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073209" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="3.756595 2.49992 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073209" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="8.346163 5.154391 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067489" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="8.346163 5.154391 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067489" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="5.228345 5.87253 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04369" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="5.228345 5.87253 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04369" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="3.718651 5.067081 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040569" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="3.718651 5.067081 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040569" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="4.786658 6.72041 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04002" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="4.786658 6.72041 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04002" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="8.708143 7.789186 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053324" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="8.708143 7.789186 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053324" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="2.55954 2.585226 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054493" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="2.55954 2.585226 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054493" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="6.222013 5.587234 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027721" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="6.222013 5.587234 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027721" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="7.393676 7.924391 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055629" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="7.393676 7.924391 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055629" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="2.723811 5.482238 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026108" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="2.723811 5.482238 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026108" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="5.34259 4.856317 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050344" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="5.34259 4.856317 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050344" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="6.63387 4.084255 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049196" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="6.63387 4.084255 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049196" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="9.079799 7.210532 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049574" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="9.079799 7.210532 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049574" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="2.110552 0.672819 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047101" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="2.110552 0.672819 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047101" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="6.796387 5.953973 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052714" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="6.796387 5.953973 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052714" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="5.921893 1.238353 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035586" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="5.921893 1.238353 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035586" length="0.5"/></geometry></collision>
    <visual name="post_046"><origin xyz="8.158335 4.423073 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038877" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_046"><origin xyz="8.158335 4.423073 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038877" length="0.5"/></geometry></collision>
    <visual name="post_047"><origin xyz="7.256502 3.584706 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050483" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_047"><origin xyz="7.256502 3.584706 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050483" length="0.5"/></geometry></collision>
    <visual name="post_048"><origin xyz="6.369225 7.842023 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053789" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_048"><origin xyz="6.369225 7.842023 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053789" length="0.5"/></geometry></collision>
    <visual name="post_049"><origin xyz="7.811415 2.287539 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06146" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_049"><origin xyz="7.811415 2.287539 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06146" length="0.5"/></geometry></collision>
    <visual name="post_050"><origin xyz="0.613098 9.188565 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054818" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_050"><origin xyz="0.613098 9.188565 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054818" length="0.5"/></geometry></collision>
    <visual name="post_051"><origin xyz="7.219563 9.240733 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06248" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_051"><origin xyz="7.219563 9.240733 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06248" length="0.5"/></geometry></collision>
    <visual name="post_052"><origin xyz="2.089911 9.253268 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071978" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_052"><origin xyz="2.089911 9.253268 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071978" length="0.5"/></geometry></collision>
    <visual name="post_053"><origin xyz="4.373495 8.081308 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064137" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_053"><origin xyz="4.373495 8.081308 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064137" length="0.5"/></geometry></collision>
    <visual name="post_054"><origin xyz="1.695966 1.783993 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038451" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_054"><origin xyz="1.695966 1.783993 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038451" length="0.5"/></geometry></collision>
    <visual name="post_055"><origin xyz="2.878294 7.614129 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031032" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_055"><origin xyz="2.878294 7.614129 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031032" length="0.5"/></geometry></collision>
    <visual name="post_056"><origin xyz="3.50198 1.217182 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045302" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_056"><origin xyz="3.50198 1.217182 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045302" length="0.5"/></geometry></collision>
    <visual name="post_057"><origin xyz="1.314316 9.321682 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040376" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_057"><origin xyz="1.314316 9.321682 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040376" length="0.5"/></geometry></collision>
    <visual name="post_058"><origin xyz="5.154319 3.216696 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050091" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_058"><origin xyz="5.154319 3.216696 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050091" length="0.5"/></geometry></collision>
    <visual name="post_059"><origin xyz="7.952654 1.591705 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062187" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_059"><origin xyz="7.952654 1.591705 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062187" length="0.5"/></geometry></collision>
    <visual name="post_060"><origin xyz="7.482382 4.7132 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059482" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_060"><origin xyz="7.482382 4.7132 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059482" length="0.5"/></geometry></collision>
    <visual name="post_061"><origin xyz="7.540992 7.362356 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064299" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_061"><origin xyz="7.540992 7.362356 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064299" length="0.5"/></geometry></collision>
    <visual name="post_062"><origin xyz="8.515749 3.033958 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056977" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_062"><origin xyz="8.515749 3.033958 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056977" length="0.5"/></geometry></collision>
    <visual name="post_063"><origin xyz="0.819312 3.792226 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070958" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_063"><origin xyz="0.819312 3.792226 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070958" length="0.5"/></geometry></collision>
    <visual name="post_064"><origin xyz="7.130176 0.826776 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06078" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_064"><origin xyz="7.130176 0.826776 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06078" length="0.5"/></geometry></collision>
    <visual name="post_065"><origin xyz="6.762329 8.586393 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025775" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_065"><origin xyz="6.762329 8.586393 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025775" length="0.5"/></geometry></collision>
    <visual name="post_066"><origin xyz="3.581846 9.272143 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033339" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_066"><origin xyz="3.581846 9.272143 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033339" length="0.5"/></geometry></collision>
    <visual name="post_067"><origin xyz="2.546373 6.877759 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070567" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_067"><origin xyz="2.546373 6.877759 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070567" length="0.5"/></geometry></collision>
    <visual name="post_068"><origin xyz="4.489989 6.209857 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052093" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_068"><origin xyz="4.489989 6.209857 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052093" length="0.5"/></geometry></collision>
    <visual name="post_069"><origin xyz="7.272752 6.361876 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031329" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_069"><origin xyz="7.272752 6.361876 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031329" length="0.5"/></geometry></collision>
    <visual name="post_070"><origin xyz="4.142977 0.647416 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032586" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_070"><origin xyz="4.142977 0.647416 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032586" length="0.5"/></geometry></collision>
    <visual name="post_071"><origin xyz="3.680108 4.155248 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04441" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_071"><origin xyz="3.680108 4.155248 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04441" length="0.5"/></geometry></collision>
    <visual name="post_072"><origin xyz="8.845216 5.567973 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033916" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_072"><origin xyz="8.845216 5.567973 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033916" length="0.5"/></geometry></collision>
    <visual name="post_073"><origin xyz="8.533766 1.706276 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053859" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_073"><origin xyz="8.533766 1.706276 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053859" length="0.5"/></geometry></collision>
    <visual name="post_074"><origin xyz="1.40997 4.263168 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05301" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_074"><origin xyz="1.40997 4.263168 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05301" length="0.5"/></geometry></collision>
    <visual name="post_075"><origin xyz="5.532476 6.615054 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064671" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_075"><origin xyz="5.532476 6.615054 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064671" length="0.5"/></geometry></collision>
  </link>
</robot>
