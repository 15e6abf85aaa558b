<?xml version="1.0"?>
<!-- scenebench scene train-018 (small-obstacles-v0, seed 18, hash 84cc96ac68854d37) -->
<robot name="scene_train-018">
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
    <visual name="box_004"><origin xyz="4.013197 7.130664 0.25" rpy="0 0 3.046626"/><geometry><box size="0.568494 0.449635 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="4.013197 7.130664 0.25" rpy="0 0 3.046626"/><geometry><box size="0.568494 0.449635 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="5.626482 6.414345 0.25" rpy="0 0 0.384537"/><geometry><box size="0.746123 0.685217 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="5.626482 6.414345 0.25" rpy="0 0 0.384537"/><geometry><box size="0.746123 0.685217 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="3.173242 7.314844 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070369" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="3.173242 7.314844 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070369" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="8.808299 9.393545 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02627" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="8.808299 9.393545 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02627" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="7.332778 6.691481 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056259" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="7.332778 6.691481 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056259" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="6.348717 1.337455 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056308" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="6.348717 1.337455 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056308" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="1.380186 3.78192 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052535" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="1.380186 3.78192 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052535" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="6.060903 5.4844 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044386" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="6.060903 5.4844 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044386" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="8.727099 3.986901 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068676" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="8.727099 3.986901 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068676" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="3.332857 6.232051 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067491" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="3.332857 6.232051 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067491" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="1.274311 1.7748 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061413" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="1.274311 1.7748 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061413" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="2.199573 2.300149 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027594" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="2.199573 2.300149 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027594" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="3.435065 3.511411 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042268" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="3.435065 3.511411 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042268" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="2.458352 9.326062 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072054" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="2.458352 9.326062 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072054" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="9.238064 7.156578 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057578" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="9.238064 7.156578 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057578" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="5.727891 4.111931 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05985" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="5.727891 4.111931 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05985" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="5.316989 7.475735 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0617" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="5.316989 7.475735 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0617" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="6.158602 4.874438 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061298" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="6.158602 4.874438 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061298" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="2.573011 6.684734 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059267" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="2.573011 6.684734 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059267" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="0.803235 5.102574 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041604" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="0.803235 5.102574 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041604" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="6.645734 8.523964 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036168" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="6.645734 8.523964 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036168" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="2.44751 7.979112 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074923" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="2.44751 7.979112 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074923" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="5.004828 3.249404 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074342" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="5.004828 3.249404 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074342" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="1.36919 1.09878 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062816" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="1.36919 1.09878 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062816" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="6.495199 3.775556 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041855" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="6.495199 3.775556 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041855" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="5.163904 8.845635 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039706" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="5.163904 8.845635 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039706" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="5.383006 0.974995 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057486" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="5.383006 0.974995 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057486" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="4.06197 2.093095 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06679" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="4.06197 2.093095 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06679" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="8.4376 7.85173 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058548" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="8.4376 7.85173 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058548" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="7.859104 2.762909 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032281" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="7.859104 2.762909 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032281" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="2.34341 5.296426 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074262" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="2.34341 5.296426 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074262" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="1.59899 2.470317 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033791" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="1.59899 2.470317 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033791" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="9.001356 6.609192 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050122" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="9.001356 6.609192 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050122" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="4.522737 5.782091 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027227" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="4.522737 5.782091 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027227" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="4.476184 1.397967 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07475" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="4.476184 1.397967 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07475" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="3.286581 5.338531 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026537" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="3.286581 5.338531 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026537" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="9.374246 2.692538 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050331" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="9.374246 2.692538 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050331" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="2.507063 3.187766 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03833" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="2.507063 3.187766 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03833" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="7.477968 1.605509 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067563" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="7.477968 1.605509 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067563" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="1.130546 4.574186 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034194" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="1.130546 4.574186 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034194" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="5.738848 3.472043 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028084" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="5.738848 3.472043 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028084" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="5.111828 1.69855 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065127" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="5.111828 1.69855 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065127" length="0.5"/></geometry></collision>
    <visual name="post_046"><origin xyz="5.064191 4.237306 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033245" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_046"><origin xyz="5.064191 4.237306 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033245" length="0.5"/></geometry></collision>
    <visual name="post_047"><origin xyz="8.760725 5.404992 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029424" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_047"><origin xyz="8.760725 5.404992 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029424" length="0.5"/></geometry></collision>
    <visual name="post_048"><origin xyz="3.211384 2.486232 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056678" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_048"><origin xyz="3.211384 2.486232 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056678" length="0.5"/></geometry></collision>
    <visual name="post_049"><origin xyz="3.254955 8.388668 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061927" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_049"><origin xyz="3.254955 8.388668 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061927" length="0.5"/></geometry></collision>
    <visual name="post_050"><origin xyz="1.648137 9.365 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062886" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_050"><origin xyz="1.648137 9.365 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062886" length="0.5"/></geometry></collision>
    <visual name="post_051"><origin xyz="9.284214 2.137906 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059478" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_051"><origin xyz="9.284214 2.137906 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059478" length="0.5"/></geometry></collision>
    <visual name="post_052"><origin xyz="4.863157 8.310497 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068986" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_052"><origin xyz="4.863157 8.310497 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068986" length="0.5"/></geometry></collision>
    <visual name="post_053"><origin xyz="1.504581 5.119718 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043472" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_053"><origin xyz="1.504581 5.119718 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043472" length="0.5"/></geometry></collision>
    <visual name="post_054"><origin xyz="7.774042 7.711182 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032438" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_054"><origin xyz="7.774042 7.711182 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032438" length="0.5"/></geometry></collision>
    <visual name="post_055"><origin xyz="1.665367 5.839152 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068837" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_055"><origin xyz="1.665367 5.839152 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068837" length="0.5"/></geometry></collision>
    <visual name="post_056"><origin xyz="7.83402 3.547787 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056543" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_056"><origin xyz="7.83402 3.547787 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056543" length="0.5"/></geometry></collision>
    <visual name="post_057"><origin xyz="2.045653 7.460771 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029377" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_057"><origin xyz="2.045653 7.460771 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029377" length="0.5"/></geometry></collision>
    <visual name="post_058"><origin xyz="3.218948 4.756883 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05269" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_058"><origin xyz="3.218948 4.756883 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05269" length="0.5"/></geometry></collision>
    <visual name="post_059"><origin xyz="3.78314 2.648544 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052546" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_059"><origin xyz="3.78314 2.648544 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052546" length="0.5"/></geometry></collision>
    <visual name="post_060"><origin xyz="7.311363 4.898094 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055728" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_060"><origin xyz="7.311363 4.898094 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055728" length="0.5"/></geometry></collision>
    <visual name="post_061"><origin xyz="9.39683 8.354028 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030998" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_061"><origin xyz="9.39683 8.354028 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030998" length="0.5"/></geometry></collision>
    <visual name="post_062"><origin xyz="6.772072 2.336741 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04881" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_062"><origin xyz="6.772072 2.336741 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04881" length="0.5"/></geometry></collision>
    <visual name="post_063"><origin xyz="3.978386 3.788585 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027308" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_063"><origin xyz="3.978386 3.788585 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027308" length="0.5"/></geometry></collision>
    <visual name="post_064"><origin xyz="2.925368 8.846324 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051755" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_064"><origin xyz="2.925368 8.846324 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051755" length="0.5"/></geometry></collision>
    <visual name="post_065"><origin xyz="8.41173 3.409247 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030276" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_065"><origin xyz="8.41173 3.409247 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030276" length="0.5"/></geometry></collision>
    <visual name="post_066"><origin xyz="6.821341 7.077888 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06336" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_066"><origin xyz="6.821341 7.077888 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06336" length="0.5"/></geometry></collision>
    <visual name="post_067"><origin xyz="4.407183 4.745759 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057174" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_067"><origin xyz="4.407183 4.745759 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057174" length="0.5"/></geometry></collision>
    <visual name="post_068"><origin xyz="1.368455 8.787483 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028836" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_068"><origin xyz="1.368455 8.787483 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028836" length="0.5"/></geometry></collision>
    <visual name="post_069"><origin xyz="8.68504 7.10384 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042925" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_069"><origin xyz="8.68504 7.10384 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042925" length="0.5"/></geometry></collision>
    <visual name="post_070"><origin xyz="6.920586 5.431503 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029573" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_070"><origin xyz="6.920586 5.431503 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029573" length="0.5"/></geometry></collision>
    <visual name="post_071"><origin xyz="7.08296 0.789395 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059968" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_071"><origin xyz="7.08296 0.789395 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059968" length="0.5"/></geometry></collision>
    <visual name="post_072"><origin xyz="5.049202 2.448002 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027115" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_072"><origin xyz="5.049202 2.448002 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027115" length="0.5"/></geometry></collision>
    <visual name="post_073"><origin xyz="0.974402 7.284413 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0533" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_073"><origin xyz="0.974402 7.284413 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0533" length="0.5"/></geometry></collision>
    <visual name="post_074"><origin xyz="7.670676 5.697243 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035831" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_074"><origin xyz="7.670676 5.697243 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035831" length="0.5"/></geometry></collision>
    <visual name="post_075"><origin xyz="6.178331 8.880465 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036227" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_075"><origin xyz="6.178331 8.880465 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036227" length="0.5"/></geometry></collision>
  </link>
</robot>
