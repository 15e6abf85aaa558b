<?xml version="1.0"?>
<!-- scenebench scene train-114 (small-obstacles-v0, seed 114, hash 70fd16f0df0089a4) -->
<robot name="scene_train-114">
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
    <visual name="box_004"><origin xyz="7.233305 1.493159 0.25" rpy="0 0 1.911045"/><geometry><box size="0.660031 0.822467 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="7.233305 1.493159 0.25" rpy="0 0 1.911045"/><geometry><box size="0.660031 0.822467 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="6.423904 4.362263 0.25" rpy="0 0 0.34329"/><geometry><box size="0.708044 0.935537 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="6.423904 4.362263 0.25" rpy="0 0 0.34329"/><geometry><box size="0.708044 0.935537 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="1.732624 3.207889 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074831" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="1.732624 3.207889 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074831" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="8.206984 0.901244 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072271" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="8.206984 0.901244 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072271" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="3.999025 4.989873 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067173" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="3.999025 4.989873 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067173" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="4.345789 1.449099 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03601" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="4.345789 1.449099 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03601" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="2.830797 5.15117 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025511" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="2.830797 5.15117 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025511" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="0.920236 7.912655 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074705" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="0.920236 7.912655 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074705" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="1.195916 7.184971 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042356" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="1.195916 7.184971 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042356" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="1.099844 4.796959 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026219" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="1.099844 4.796959 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026219" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="5.069811 4.269909 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044441" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="5.069811 4.269909 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044441" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="3.052872 2.284736 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02748" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="3.052872 2.284736 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02748" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="4.846878 9.250277 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063358" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="4.846878 9.250277 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063358" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="1.403819 8.223546 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029546" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="1.403819 8.223546 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029546" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="3.092687 1.434168 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058422" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="3.092687 1.434168 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058422" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="7.328029 8.688513 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032234" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="7.328029 8.688513 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032234" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="4.851874 7.1119 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048463" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="4.851874 7.1119 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048463" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="1.40029 9.089813 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0604" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="1.40029 9.089813 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0604" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="9.360498 9.051434 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051926" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="9.360498 9.051434 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051926" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="5.967985 1.91937 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029441" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="5.967985 1.91937 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029441" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="1.854881 7.106221 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037465" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="1.854881 7.106221 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037465" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="1.63369 1.186321 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067947" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="1.63369 1.186321 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067947" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="3.328354 2.796769 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074867" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="3.328354 2.796769 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074867" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="8.752598 2.209595 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043179" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="8.752598 2.209595 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043179" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="4.966272 5.537859 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055511" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="4.966272 5.537859 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055511" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="7.880993 5.544546 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065234" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="7.880993 5.544546 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065234" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="3.587808 7.918622 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039688" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="3.587808 7.918622 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039688" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="8.42954 3.909212 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025201" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="8.42954 3.909212 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025201" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="2.243319 5.012198 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037853" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="2.243319 5.012198 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037853" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="7.887606 4.643417 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="7.887606 4.643417 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="6.250457 6.695479 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065773" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="6.250457 6.695479 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065773" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="2.206627 2.57055 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065236" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="2.206627 2.57055 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065236" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="0.674979 2.013258 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037644" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="0.674979 2.013258 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037644" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="8.608084 6.895797 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048277" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="8.608084 6.895797 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048277" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="2.002993 3.871319 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071882" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="2.002993 3.871319 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071882" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="5.707553 5.953396 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046819" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="5.707553 5.953396 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046819" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="2.826889 0.734333 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036819" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="2.826889 0.734333 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036819" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="8.404139 8.260398 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069701" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="8.404139 8.260398 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069701" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="0.619026 3.24234 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033268" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="0.619026 3.24234 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033268" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="9.243207 6.203071 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051965" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="9.243207 6.203071 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051965" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="3.624822 4.030704 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070288" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="3.624822 4.030704 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070288" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="6.03495 5.376183 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029168" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="6.03495 5.376183 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029168" length="0.5"/></geometry></collision>
    <visual name="post_046"><origin xyz="9.367785 0.873119 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052216" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_046"><origin xyz="9.367785 0.873119 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052216" length="0.5"/></geometry></collision>
    <visual name="post_047"><origin xyz="8.217741 2.903958 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0443" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_047"><origin xyz="8.217741 2.903958 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0443" length="0.5"/></geometry></collision>
    <visual name="post_048"><origin xyz="4.959906 3.722618 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041991" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_048"><origin xyz="4.959906 3.722618 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041991" length="0.5"/></geometry></collision>
    <visual name="post_049"><origin xyz="1.664188 7.647523 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052619" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_049"><origin xyz="1.664188 7.647523 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052619" length="0.5"/></geometry></collision>
    <visual name="post_050"><origin xyz="8.674651 5.292801 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034603" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_050"><origin xyz="8.674651 5.292801 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034603" length="0.5"/></geometry></collision>
    <visual name="post_051"><origin xyz="6.715446 7.939149 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048382" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_051"><origin xyz="6.715446 7.939149 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048382" length="0.5"/></geometry></collision>
    <visual name="post_052"><origin xyz="3.471169 5.318364 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064494" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_052"><origin xyz="3.471169 5.318364 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064494" length="0.5"/></geometry></collision>
    <visual name="post_053"><origin xyz="8.139386 1.880059 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05618" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_053"><origin xyz="8.139386 1.880059 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05618" length="0.5"/></geometry></collision>
    <visual name="post_054"><origin xyz="4.940819 8.171863 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071068" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_054"><origin xyz="4.940819 8.171863 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071068" length="0.5"/></geometry></collision>
    <visual name="post_055"><origin xyz="5.295974 2.186316 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047593" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_055"><origin xyz="5.295974 2.186316 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047593" length="0.5"/></geometry></collision>
    <visual name="post_056"><origin xyz="2.218879 8.436731 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056717" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_056"><origin xyz="2.218879 8.436731 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056717" length="0.5"/></geometry></collision>
    <visual name="post_057"><origin xyz="3.814608 6.959913 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058603" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_057"><origin xyz="3.814608 6.959913 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058603" length="0.5"/></geometry></collision>
    <visual name="post_058"><origin xyz="2.873051 7.358338 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044345" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_058"><origin xyz="2.873051 7.358338 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044345" length="0.5"/></geometry></collision>
    <visual name="post_059"><origin xyz="6.729873 8.862088 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034353" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_059"><origin xyz="6.729873 8.862088 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034353" length="0.5"/></geometry></collision>
    <visual name="post_060"><origin xyz="9.30259 2.072765 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063507" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_060"><origin xyz="9.30259 2.072765 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063507" length="0.5"/></geometry></collision>
    <visual name="post_061"><origin xyz="6.539839 2.15463 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02686" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_061"><origin xyz="6.539839 2.15463 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02686" length="0.5"/></geometry></collision>
    <visual name="post_062"><origin xyz="7.155295 5.775088 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065028" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_062"><origin xyz="7.155295 5.775088 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065028" length="0.5"/></geometry></collision>
    <visual name="post_063"><origin xyz="7.197486 2.914593 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050908" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_063"><origin xyz="7.197486 2.914593 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050908" length="0.5"/></geometry></collision>
    <visual name="post_064"><origin xyz="7.266004 4.75759 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051499" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_064"><origin xyz="7.266004 4.75759 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051499" length="0.5"/></geometry></collision>
    <visual name="post_065"><origin xyz="3.177604 8.830542 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056913" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_065"><origin xyz="3.177604 8.830542 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056913" length="0.5"/></geometry></collision>
    <visual name="post_066"><origin xyz="7.052313 6.920929 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030783" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_066"><origin xyz="7.052313 6.920929 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030783" length="0.5"/></geometry></collision>
    <visual name="post_067"><origin xyz="1.977169 5.782344 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048005" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_067"><origin xyz="1.977169 5.782344 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048005" length="0.5"/></geometry></collision>
    <visual name="post_068"><origin xyz="1.306541 6.635358 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04124" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_068"><origin xyz="1.306541 6.635358 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04124" length="0.5"/></geometry></collision>
    <visual name="post_069"><origin xyz="4.542139 2.77363 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027402" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_069"><origin xyz="4.542139 2.77363 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027402" length="0.5"/></geometry></collision>
    <visual name="post_070"><origin xyz="0.858679 9.207496 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035891" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_070"><origin xyz="0.858679 9.207496 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035891" length="0.5"/></geometry></collision>
    <visual name="post_071"><origin xyz="6.285141 9.255757 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067435" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_071"><origin xyz="6.285141 9.255757 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067435" length="0.5"/></geometry></collision>
    <visual name="post_072"><origin xyz="4.014051 8.368369 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050401" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_072"><origin xyz="4.014051 8.368369 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050401" length="0.5"/></geometry></collision>
    <visual name="post_073"><origin xyz="5.11838 0.752552 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052072" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_073"><origin xyz="5.11838 0.752552 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052072" length="0.5"/></geometry></collision>
    <visual name="post_074"><origin xyz="2.655745 8.101398 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025633" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_074"><origin xyz="2.655745 8.101398 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025633" length="0.5"/></geometry></collision>
    <visual name="post_075"><origin xyz="9.208451 4.339249 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036328" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_075"><origin xyz="9.208451 4.339249 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036328" length="0.5"/></geometry></collision>
  </link>
</robot>
