<?xml version="1.0"?>
<!-- scenebench scene train-066 (small-obstacles-v0, seed 66, hash f1694bd57c4547da) -->
<robot name="scene_train-066">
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
    <visual name="box_004"><origin xyz="8.420384 1.107717 0.25" rpy="0 0 2.855046"/><geometry><box size="0.662515 0.676027 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="8.420384 1.107717 0.25" rpy="0 0 2.855046"/><geometry><box size="0.662515 0.676027 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="7.859416 5.291284 0.25" rpy="0 0 0.72128"/><geometry><box size="0.482823 0.838998 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="7.859416 5.291284 0.25" rpy="0 0 0.72128"/><geometry><box size="0.482823 0.838998 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="3.372192 1.50027 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037685" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="3.372192 1.50027 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037685" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="4.698688 2.678743 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037309" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="4.698688 2.678743 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037309" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="6.381559 5.594317 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029632" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="6.381559 5.594317 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029632" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="6.618484 9.283731 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058359" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="6.618484 9.283731 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058359" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="7.446918 2.341421 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047908" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="7.446918 2.341421 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047908" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="8.280561 6.406082 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049603" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="8.280561 6.406082 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049603" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="7.308256 8.676255 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06827" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="7.308256 8.676255 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06827" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="4.965142 2.029473 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025577" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="4.965142 2.029473 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025577" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="1.283921 6.603953 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030734" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="1.283921 6.603953 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030734" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="1.998137 0.661671 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032983" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="1.998137 0.661671 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032983" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="7.584221 4.386375 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044243" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="7.584221 4.386375 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044243" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="8.797079 5.57143 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025759" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="8.797079 5.57143 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025759" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="1.517142 1.850375 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054072" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="1.517142 1.850375 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054072" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="5.91063 8.003132 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038063" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="5.91063 8.003132 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038063" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="2.482757 4.880939 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040183" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="2.482757 4.880939 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040183" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="2.829039 2.469655 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066472" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="2.829039 2.469655 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066472" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="5.484111 7.463316 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073523" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="5.484111 7.463316 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073523" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="1.946857 7.441748 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047953" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="1.946857 7.441748 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047953" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="7.929938 3.915393 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05928" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="7.929938 3.915393 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05928" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="1.708618 1.278811 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026973" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="1.708618 1.278811 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026973" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="2.743781 1.811854 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059306" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="2.743781 1.811854 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059306" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="2.290529 2.790283 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034242" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="2.290529 2.790283 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034242" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="5.948652 4.697417 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049134" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="5.948652 4.697417 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049134" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="9.40495 8.983378 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039777" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="9.40495 8.983378 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039777" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="4.656169 6.060769 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025114" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="4.656169 6.060769 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025114" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="9.259328 3.430903 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06248" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="9.259328 3.430903 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06248" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="0.888902 4.462098 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035694" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="0.888902 4.462098 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035694" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="8.020028 2.731476 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042256" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="8.020028 2.731476 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042256" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="8.586322 7.533456 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069464" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="8.586322 7.533456 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069464" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="3.309591 6.341478 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032053" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="3.309591 6.341478 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032053" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="5.923996 9.15796 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041527" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="5.923996 9.15796 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041527" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="4.367353 1.350521 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044618" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="4.367353 1.350521 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044618" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="5.207467 8.18045 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03363" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="5.207467 8.18045 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03363" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="2.126549 8.011485 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040172" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="2.126549 8.011485 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040172" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="3.735309 6.641907 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028687" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="3.735309 6.641907 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028687" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="0.795345 2.301264 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064137" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="0.795345 2.301264 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064137" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="3.995018 5.998957 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055042" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="3.995018 5.998957 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055042" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="7.592184 7.637112 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039768" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="7.592184 7.637112 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039768" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="0.806597 5.220427 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056338" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="0.806597 5.220427 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056338" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="7.224409 7.216191 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0456" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="7.224409 7.216191 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0456" length="0.5"/></geometry></collision>
    <visual name="post_046"><origin xyz="3.991164 0.875967 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035085" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_046"><origin xyz="3.991164 0.875967 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035085" length="0.5"/></geometry></collision>
    <visual name="post_047"><origin xyz="8.775411 8.463644 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036257" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_047"><origin xyz="8.775411 8.463644 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036257" length="0.5"/></geometry></collision>
    <visual name="post_048"><origin xyz="2.522591 5.426046 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030132" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_048"><origin xyz="2.522591 5.426046 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030132" length="0.5"/></geometry></collision>
    <visual name="post_049"><origin xyz="7.004195 3.052609 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033262" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_049"><origin xyz="7.004195 3.052609 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033262" length="0.5"/></geometry></collision>
    <visual name="post_050"><origin xyz="2.946722 9.117318 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065042" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_050"><origin xyz="2.946722 9.117318 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065042" length="0.5"/></geometry></collision>
    <visual name="post_051"><origin xyz="7.190397 0.671126 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041173" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_051"><origin xyz="7.190397 0.671126 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041173" length="0.5"/></geometry></collision>
    <visual name="post_052"><origin xyz="6.507702 4.912358 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025828" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_052"><origin xyz="6.507702 4.912358 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025828" length="0.5"/></geometry></collision>
    <visual name="post_053"><origin xyz="3.599249 3.813575 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033451" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_053"><origin xyz="3.599249 3.813575 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033451" length="0.5"/></geometry></collision>
    <visual name="post_054"><origin xyz="4.122775 2.145293 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031043" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_054"><origin xyz="4.122775 2.145293 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031043" length="0.5"/></geometry></collision>
    <visual name="post_055"><origin xyz="1.501626 5.278278 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044799" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_055"><origin xyz="1.501626 5.278278 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044799" length="0.5"/></geometry></collision>
    <visual name="post_056"><origin xyz="3.530109 7.788959 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047309" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_056"><origin xyz="3.530109 7.788959 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047309" length="0.5"/></geometry></collision>
    <visual name="post_057"><origin xyz="2.247314 8.958197 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058567" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_057"><origin xyz="2.247314 8.958197 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058567" length="0.5"/></geometry></collision>
    <visual name="post_058"><origin xyz="8.875469 6.871889 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050641" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_058"><origin xyz="8.875469 6.871889 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050641" length="0.5"/></geometry></collision>
    <visual name="post_059"><origin xyz="8.131099 8.794203 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063229" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_059"><origin xyz="8.131099 8.794203 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063229" length="0.5"/></geometry></collision>
    <visual name="post_060"><origin xyz="5.36174 3.3682 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07169" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_060"><origin xyz="5.36174 3.3682 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07169" length="0.5"/></geometry></collision>
    <visual name="post_061"><origin xyz="8.44659 3.572019 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067304" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_061"><origin xyz="8.44659 3.572019 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067304" length="0.5"/></geometry></collision>
    <visual name="post_062"><origin xyz="6.68975 8.461978 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054875" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_062"><origin xyz="6.68975 8.461978 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054875" length="0.5"/></geometry></collision>
    <visual name="post_063"><origin xyz="1.196537 6.021817 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028775" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_063"><origin xyz="1.196537 6.021817 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028775" length="0.5"/></geometry></collision>
    <visual name="post_064"><origin xyz="6.400678 6.34368 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05645" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_064"><origin xyz="6.400678 6.34368 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05645" length="0.5"/></geometry></collision>
    <visual name="post_065"><origin xyz="3.250554 8.491616 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034891" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_065"><origin xyz="3.250554 8.491616 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034891" length="0.5"/></geometry></collision>
    <visual name="post_066"><origin xyz="5.832303 6.688582 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050603" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_066"><origin xyz="5.832303 6.688582 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050603" length="0.5"/></geometry></collision>
    <visual name="post_067"><origin xyz="5.924194 0.987225 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034557" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_067"><origin xyz="5.924194 0.987225 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034557" length="0.5"/></geometry></collision>
    <visual name="post_068"><origin xyz="4.515377 3.887856 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036283" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_068"><origin xyz="4.515377 3.887856 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036283" length="0.5"/></geometry></collision>
    <visual name="post_069"><origin xyz="1.263789 7.430085 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070804" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_069"><origin xyz="1.263789 7.430085 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070804" length="0.5"/></geometry></collision>
    <visual name="post_070"><origin xyz="1.069107 3.648816 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053826" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_070"><origin xyz="1.069107 3.648816 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053826" length="0.5"/></geometry></collision>
    <visual name="post_071"><origin xyz="1.513827 8.860308 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07389" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_071"><origin xyz="1.513827 8.860308 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07389" length="0.5"/></geometry></collision>
    <visual name="post_072"><origin xyz="2.961835 4.423192 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066725" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_072"><origin xyz="2.961835 4.423192 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066725" length="0.5"/></geometry></collision>
    <visual name="post_073"><origin xyz="5.250957 4.741617 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056697" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_073"><origin xyz="5.250957 4.741617 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056697" length="0.5"/></geometry></collision>
    <visual name="post_074"><origin xyz="1.119861 0.70491 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038384" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_074"><origin xyz="1.119861 0.70491 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038384" length="0.5"/></geometry></collision>
    <visual name="post_075"><origin xyz="7.029833 4.333384 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025189" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_075"><origin xyz="7.029833 4.333384 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025189" length="0.5"/></geometry></collision>
  </link>
</robot>
