<?xml version="1.0"?>
<!-- scenebench scene dev-018 (small-obstacles-v0, seed 10018, hash f8f7085be759baca) -->
<robot name="scene_dev-018">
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
    <visual name="box_004"><origin xyz="4.423836 3.179857 0.25" rpy="0 0 3.133895"/><geometry><box size="0.628065 0.77614 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="4.423836 3.179857 0.25" rpy="0 0 3.133895"/><geometry><box size="0.628065 0.77614 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="5.053261 7.715772 0.25" rpy="0 0 1.002412"/><geometry><box size="0.829012 0.449424 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="5.053261 7.715772 0.25" rpy="0 0 1.002412"/><geometry><box size="0.829012 0.449424 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="7.918676 2.21144 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035175" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="7.918676 2.21144 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035175" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="1.294771 1.4542 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03058" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="1.294771 1.4542 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03058" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="3.774257 4.080908 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026757" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="3.774257 4.080908 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026757" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="6.867012 4.806475 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031236" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="6.867012 4.806475 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031236" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="0.782484 6.552139 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058921" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="0.782484 6.552139 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058921" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="3.659689 1.108254 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066212" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="3.659689 1.108254 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066212" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="6.503127 6.570889 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062178" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="6.503127 6.570889 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062178" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="1.11423 8.533894 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034295" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="1.11423 8.533894 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034295" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="1.331107 3.662274 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04265" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="1.331107 3.662274 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04265" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="3.145026 3.131271 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02926" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="3.145026 3.131271 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02926" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="3.655105 7.67081 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026986" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="3.655105 7.67081 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026986" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="8.417111 5.512456 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051548" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="8.417111 5.512456 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051548" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="5.44181 8.75839 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039844" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="5.44181 8.75839 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039844" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="6.05628 8.286594 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073583" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="6.05628 8.286594 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073583" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="8.455656 7.98941 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067781" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="8.455656 7.98941 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067781" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="8.727742 2.929559 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06332" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="8.727742 2.929559 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06332" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="6.456717 1.076635 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052877" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="6.456717 1.076635 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052877" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="6.900078 8.663013 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054145" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="6.900078 8.663013 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054145" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="7.690953 4.114771 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033615" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="7.690953 4.114771 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033615" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="9.203094 5.10204 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06391" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="9.203094 5.10204 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06391" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="2.903066 8.707824 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060424" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="2.903066 8.707824 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060424" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="0.963084 0.762787 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066773" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="0.963084 0.762787 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066773" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="2.215426 8.849999 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063098" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="2.215426 8.849999 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063098" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="3.257084 5.820645 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050538" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="3.257084 5.820645 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050538" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="9.260891 8.373362 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054894" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="9.260891 8.373362 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054894" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="5.790805 2.501522 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035123" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="5.790805 2.501522 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035123" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="3.452025 4.871257 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062861" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="3.452025 4.871257 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062861" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="6.432526 5.618432 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030043" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="6.432526 5.618432 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030043" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="1.141837 9.363845 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035213" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="1.141837 9.363845 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035213" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="4.189416 7.313658 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032124" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="4.189416 7.313658 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032124" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="7.241915 2.483835 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07201" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="7.241915 2.483835 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07201" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="2.492438 2.195411 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074455" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="2.492438 2.195411 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074455" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="9.198345 6.585345 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062274" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="9.198345 6.585345 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062274" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="8.16786 1.067556 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034615" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="8.16786 1.067556 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034615" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="2.591513 7.889129 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033865" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="2.591513 7.889129 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033865" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="5.082915 5.839217 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027657" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="5.082915 5.839217 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027657" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="2.253069 6.319608 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047982" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="2.253069 6.319608 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047982" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="7.519876 5.178707 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056549" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="7.519876 5.178707 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056549" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="4.71158 0.75964 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061524" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="4.71158 0.75964 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061524" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="4.237457 8.830159 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027655" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="4.237457 8.830159 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027655" length="0.5"/></geometry></collision>
    <visual name="post_046"><origin xyz="4.592052 8.329977 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037098" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_046"><origin xyz="4.592052 8.329977 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037098" length="0.5"/></geometry></collision>
    <visual name="post_047"><origin xyz="5.375363 1.953823 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054504" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_047"><origin xyz="5.375363 1.953823 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054504" length="0.5"/></geometry></collision>
    <visual name="post_048"><origin xyz="4.730014 5.216379 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072013" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_048"><origin xyz="4.730014 5.216379 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072013" length="0.5"/></geometry></collision>
    <visual name="post_049"><origin xyz="5.97585 6.909254 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040639" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_049"><origin xyz="5.97585 6.909254 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040639" length="0.5"/></geometry></collision>
    <visual name="post_050"><origin xyz="4.739263 1.969018 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053024" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_050"><origin xyz="4.739263 1.969018 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053024" length="0.5"/></geometry></collision>
    <visual name="post_051"><origin xyz="1.156674 6.102185 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035655" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_051"><origin xyz="1.156674 6.102185 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035655" length="0.5"/></geometry></collision>
    <visual name="post_052"><origin xyz="3.376837 2.468552 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052542" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_052"><origin xyz="3.376837 2.468552 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052542" length="0.5"/></geometry></collision>
    <visual name="post_053"><origin xyz="3.12929 9.300231 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052235" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_053"><origin xyz="3.12929 9.300231 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052235" length="0.5"/></geometry></collision>
    <visual name="post_054"><origin xyz="7.297844 7.505552 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067053" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_054"><origin xyz="7.297844 7.505552 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067053" length="0.5"/></geometry></collision>
    <visual name="post_055"><origin xyz="7.555575 6.894601 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053515" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_055"><origin xyz="7.555575 6.894601 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053515" length="0.5"/></geometry></collision>
    <visual name="post_056"><origin xyz="1.877801 8.347741 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029527" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_056"><origin xyz="1.877801 8.347741 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029527" length="0.5"/></geometry></collision>
    <visual name="post_057"><origin xyz="1.3281 4.26755 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031472" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_057"><origin xyz="1.3281 4.26755 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031472" length="0.5"/></geometry></collision>
    <visual name="post_058"><origin xyz="6.167337 1.704447 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031761" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_058"><origin xyz="6.167337 1.704447 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031761" length="0.5"/></geometry></collision>
    <visual name="post_059"><origin xyz="1.815695 4.558157 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069196" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_059"><origin xyz="1.815695 4.558157 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069196" length="0.5"/></geometry></collision>
    <visual name="post_060"><origin xyz="0.786846 1.327323 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027083" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_060"><origin xyz="0.786846 1.327323 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027083" length="0.5"/></geometry></collision>
    <visual name="post_061"><origin xyz="7.205032 3.787085 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028995" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_061"><origin xyz="7.205032 3.787085 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028995" length="0.5"/></geometry></collision>
    <visual name="post_062"><origin xyz="8.692556 7.353044 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037116" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_062"><origin xyz="8.692556 7.353044 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037116" length="0.5"/></geometry></collision>
    <visual name="post_063"><origin xyz="7.393583 8.216436 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030748" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_063"><origin xyz="7.393583 8.216436 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030748" length="0.5"/></geometry></collision>
    <visual name="post_064"><origin xyz="8.133897 8.667551 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058342" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_064"><origin xyz="8.133897 8.667551 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058342" length="0.5"/></geometry></collision>
    <visual name="post_065"><origin xyz="6.850746 3.29663 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058227" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_065"><origin xyz="6.850746 3.29663 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058227" length="0.5"/></geometry></collision>
    <visual name="post_066"><origin xyz="2.654299 3.994207 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063027" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_066"><origin xyz="2.654299 3.994207 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063027" length="0.5"/></geometry></collision>
    <visual name="post_067"><origin xyz="9.173276 3.347073 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058797" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_067"><origin xyz="9.173276 3.347073 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058797" length="0.5"/></geometry></collision>
    <visual name="post_068"><origin xyz="1.644706 7.705902 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064904" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_068"><origin xyz="1.644706 7.705902 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064904" length="0.5"/></geometry></collision>
    <visual name="post_069"><origin xyz="1.538927 6.835101 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037279" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_069"><origin xyz="1.538927 6.835101 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037279" length="0.5"/></geometry></collision>
    <visual name="post_070"><origin xyz="8.760118 4.397574 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04157" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_070"><origin xyz="8.760118 4.397574 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04157" length="0.5"/></geometry></collision>
    <visual name="post_071"><origin xyz="6.228015 2.981736 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066995" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_071"><origin xyz="6.228015 2.981736 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066995" length="0.5"/></geometry></collision>
    <visual name="post_072"><origin xyz="5.353212 4.589282 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065242" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_072"><origin xyz="5.353212 4.589282 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065242" length="0.5"/></geometry></collision>
    <visual name="post_073"><origin xyz="2.140996 1.536424 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056285" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_073"><origin xyz="2.140996 1.536424 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056285" length="0.5"/></geometry></collision>
    <visual name="post_074"><origin xyz="5.695054 3.268681 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025343" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_074"><origin xyz="5.695054 3.268681 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025343" length="0.5"/></geometry></collision>
    <visual name="post_075"><origin xyz="2.63433 5.192364 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065343" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_075"><origin xyz="2.63433 5.192364 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065343" length="0.5"/></geometry></collision>
  </link>
</robot>
