<?xml version="1.0"?>
<!-- scenebench scene train-138 (small-obstacles-v0, seed 138, hash 036998d6a9d7b609) -->
<robot name="scene_train-138">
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
    <visual name="box_004"><origin xyz="5.716578 7.797122 0.25" rpy="0 0 2.713064"/><geometry><box size="0.736286 0.96305 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.716578 7.797122 0.25" rpy="0 0 2.713064"/><geometry><box size="0.736286 0.96305 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="3.614825 2.686802 0.25" rpy="0 0 1.754743"/><geometry><box size="0.519283 0.604498 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="3.614825 2.686802 0.25" rpy="0 0 1.754743"/><geometry><box size="0.519283 0.604498 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="2.107482 3.031784 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065847" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="2.107482 3.031784 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065847" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="7.48584 8.0479 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044954" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="7.48584 8.0479 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044954" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="8.489331 1.975462 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037502" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="8.489331 1.975462 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037502" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="3.842386 5.442098 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065579" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="3.842386 5.442098 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065579" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="4.172667 3.75826 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06504" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="4.172667 3.75826 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06504" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="8.113453 8.954094 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055997" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="8.113453 8.954094 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055997" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="6.402917 5.538115 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032496" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="6.402917 5.538115 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032496" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="8.406883 4.808724 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060006" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="8.406883 4.808724 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060006" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="2.010162 0.861698 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061929" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="2.010162 0.861698 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061929" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="2.688993 4.313996 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045979" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="2.688993 4.313996 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045979" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="1.398434 6.925752 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059265" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="1.398434 6.925752 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059265" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="5.787596 0.661952 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059474" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="5.787596 0.661952 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059474" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="6.356972 3.012089 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048373" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="6.356972 3.012089 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048373" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="6.421308 6.486424 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068493" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="6.421308 6.486424 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068493" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="5.214019 9.177996 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063389" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="5.214019 9.177996 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063389" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="6.892652 3.439275 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065962" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="6.892652 3.439275 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065962" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="2.074844 3.742319 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074002" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="2.074844 3.742319 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074002" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="4.929766 6.131611 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057853" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="4.929766 6.131611 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057853" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="5.790447 4.411468 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046553" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="5.790447 4.411468 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046553" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="4.526363 6.533135 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037346" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="4.526363 6.533135 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037346" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="8.057767 3.055255 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052365" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="8.057767 3.055255 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052365" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="3.325791 3.990395 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033749" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="3.325791 3.990395 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033749" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="1.985072 8.14933 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070816" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="1.985072 8.14933 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070816" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="7.040345 9.024823 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028459" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="7.040345 9.024823 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028459" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="2.314085 4.888217 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070736" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="2.314085 4.888217 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.070736" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="2.682042 6.747635 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035368" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="2.682042 6.747635 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035368" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="4.691068 8.850501 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061845" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="4.691068 8.850501 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061845" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="2.962078 9.197796 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068597" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="2.962078 9.197796 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068597" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="0.929524 6.196176 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050579" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="0.929524 6.196176 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050579" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="8.706696 2.626411 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042964" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="8.706696 2.626411 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042964" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="3.687268 8.782776 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036537" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="3.687268 8.782776 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036537" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="3.217013 7.450337 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051481" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="3.217013 7.450337 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051481" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="9.320265 6.108949 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038718" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="9.320265 6.108949 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038718" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="7.566405 6.833931 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039045" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="7.566405 6.833931 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039045" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="8.291609 1.012737 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039361" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="8.291609 1.012737 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039361" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="5.30459 5.449348 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045145" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="5.30459 5.449348 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045145" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="1.595184 3.384061 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058724" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="1.595184 3.384061 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058724" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="7.933767 7.492697 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058269" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="7.933767 7.492697 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058269" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="9.205551 7.205041 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047993" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="9.205551 7.205041 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047993" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="3.779148 6.374255 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035279" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="3.779148 6.374255 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035279" length="0.5"/></geometry></collision>
    <visual name="post_046"><origin xyz="6.305046 4.101363 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033832" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_046"><origin xyz="6.305046 4.101363 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033832" length="0.5"/></geometry></collision>
    <visual name="post_047"><origin xyz="1.925836 9.286556 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050857" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_047"><origin xyz="1.925836 9.286556 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050857" length="0.5"/></geometry></collision>
    <visual name="post_048"><origin xyz="5.806098 9.118864 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038675" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_048"><origin xyz="5.806098 9.118864 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038675" length="0.5"/></geometry></collision>
    <visual name="post_049"><origin xyz="6.725824 4.832173 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066278" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_049"><origin xyz="6.725824 4.832173 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066278" length="0.5"/></geometry></collision>
    <visual name="post_050"><origin xyz="7.284416 4.409541 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036145" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_050"><origin xyz="7.284416 4.409541 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036145" length="0.5"/></geometry></collision>
    <visual name="post_051"><origin xyz="5.756273 2.244299 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047015" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_051"><origin xyz="5.756273 2.244299 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047015" length="0.5"/></geometry></collision>
    <visual name="post_052"><origin xyz="2.753668 3.250349 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046728" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_052"><origin xyz="2.753668 3.250349 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046728" length="0.5"/></geometry></collision>
    <visual name="post_053"><origin xyz="7.450863 1.97566 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050199" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_053"><origin xyz="7.450863 1.97566 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050199" length="0.5"/></geometry></collision>
    <visual name="post_054"><origin xyz="1.983994 1.66498 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028667" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_054"><origin xyz="1.983994 1.66498 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028667" length="0.5"/></geometry></collision>
    <visual name="post_055"><origin xyz="3.880354 1.612075 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05899" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_055"><origin xyz="3.880354 1.612075 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05899" length="0.5"/></geometry></collision>
    <visual name="post_056"><origin xyz="8.256455 5.968308 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072729" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_056"><origin xyz="8.256455 5.968308 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072729" length="0.5"/></geometry></collision>
    <visual name="post_057"><origin xyz="6.800373 1.626884 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059312" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_057"><origin xyz="6.800373 1.626884 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059312" length="0.5"/></geometry></collision>
    <visual name="post_058"><origin xyz="2.890946 5.628152 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033575" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_058"><origin xyz="2.890946 5.628152 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033575" length="0.5"/></geometry></collision>
    <visual name="post_059"><origin xyz="9.280313 2.930632 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040867" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_059"><origin xyz="9.280313 2.930632 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040867" length="0.5"/></geometry></collision>
    <visual name="post_060"><origin xyz="4.302888 4.589935 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052287" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_060"><origin xyz="4.302888 4.589935 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052287" length="0.5"/></geometry></collision>
    <visual name="post_061"><origin xyz="9.250863 4.510116 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025924" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_061"><origin xyz="9.250863 4.510116 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025924" length="0.5"/></geometry></collision>
    <visual name="post_062"><origin xyz="2.904232 0.699222 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03187" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_062"><origin xyz="2.904232 0.699222 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03187" length="0.5"/></geometry></collision>
    <visual name="post_063"><origin xyz="4.881427 4.999933 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049374" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_063"><origin xyz="4.881427 4.999933 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049374" length="0.5"/></geometry></collision>
    <visual name="post_064"><origin xyz="4.392907 7.971476 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052884" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_064"><origin xyz="4.392907 7.971476 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052884" length="0.5"/></geometry></collision>
    <visual name="post_065"><origin xyz="2.579142 2.295485 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071505" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_065"><origin xyz="2.579142 2.295485 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071505" length="0.5"/></geometry></collision>
    <visual name="post_066"><origin xyz="6.946248 7.766623 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036668" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_066"><origin xyz="6.946248 7.766623 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036668" length="0.5"/></geometry></collision>
    <visual name="post_067"><origin xyz="7.833459 1.364723 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062225" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_067"><origin xyz="7.833459 1.364723 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062225" length="0.5"/></geometry></collision>
    <visual name="post_068"><origin xyz="1.126835 4.830237 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051604" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_068"><origin xyz="1.126835 4.830237 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051604" length="0.5"/></geometry></collision>
    <visual name="post_069"><origin xyz="0.731644 1.5903 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059244" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_069"><origin xyz="0.731644 1.5903 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059244" length="0.5"/></geometry></collision>
    <visual name="post_070"><origin xyz="1.57542 2.181971 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031371" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_070"><origin xyz="1.57542 2.181971 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031371" length="0.5"/></geometry></collision>
    <visual name="post_071"><origin xyz="8.683717 3.779751 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041625" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_071"><origin xyz="8.683717 3.779751 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041625" length="0.5"/></geometry></collision>
    <visual name="post_072"><origin xyz="3.244698 6.636194 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056674" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_072"><origin xyz="3.244698 6.636194 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056674" length="0.5"/></geometry></collision>
    <visual name="post_073"><origin xyz="1.217582 9.385346 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040912" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_073"><origin xyz="1.217582 9.385346 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040912" length="0.5"/></geometry></collision>
    <visual name="post_074"><origin xyz="4.866176 3.323989 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027714" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_074"><origin xyz="4.866176 3.323989 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027714" length="0.5"/></geometry></collision>
    <visual name="post_075"><origin xyz="5.401224 3.748378 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028762" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_075"><origin xyz="5.401224 3.748378 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028762" length="0.5"/></geometry></collision>
  </link>
</robot>
