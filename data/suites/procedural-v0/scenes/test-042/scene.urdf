<?xml version="1.0"?>
<!-- scenebench scene test-042 (small-obstacles-v0, seed 20042, hash f6b1b4ed6868f926) -->
<robot name="scene_test-042">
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
    <visual name="box_004"><origin xyz="7.60324 2.520552 0.25" rpy="0 0 1.307115"/><geometry><box size="0.736435 0.892954 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="7.60324 2.520552 0.25" rpy="0 0 1.307115"/><geometry><box size="0.736435 0.892954 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="6.484041 4.145757 0.25" rpy="0 0 2.948349"/><geometry><box size="0.436085 0.575514 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="6.484041 4.145757 0.25" rpy="0 0 2.948349"/><geometry><box size="0.436085 0.575514 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="6.21356 1.180602 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06168" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="6.21356 1.180602 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06168" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="8.935735 7.448255 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040274" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="8.935735 7.448255 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040274" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="2.678654 7.757735 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043142" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="2.678654 7.757735 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043142" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="2.216668 2.171087 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040434" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="2.216668 2.171087 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040434" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="3.783111 1.079488 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057591" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="3.783111 1.079488 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057591" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="7.800072 7.833533 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054508" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="7.800072 7.833533 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054508" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="9.077503 9.089954 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036459" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="9.077503 9.089954 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036459" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="6.944396 9.079304 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054706" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="6.944396 9.079304 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054706" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="6.891821 7.987835 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074938" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="6.891821 7.987835 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074938" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="8.356706 4.320501 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050921" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="8.356706 4.320501 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050921" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="4.745374 3.184012 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05828" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="4.745374 3.184012 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05828" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="0.708743 1.781883 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03549" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="0.708743 1.781883 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03549" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="7.631293 9.074602 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046717" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="7.631293 9.074602 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046717" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="5.047438 6.520784 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043145" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="5.047438 6.520784 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043145" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="5.98098 1.769932 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030114" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="5.98098 1.769932 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030114" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="4.561183 6.979766 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058209" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="4.561183 6.979766 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058209" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="9.1312 4.015808 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05284" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="9.1312 4.015808 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05284" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="3.006157 4.536702 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055697" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="3.006157 4.536702 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055697" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="1.847904 6.269479 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029596" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="1.847904 6.269479 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029596" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="7.608293 7.186021 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028989" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="7.608293 7.186021 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028989" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="1.6335 8.70973 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030877" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="1.6335 8.70973 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030877" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="1.733455 2.560524 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026848" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="1.733455 2.560524 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.026848" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="2.230701 4.110936 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052786" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="2.230701 4.110936 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052786" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="6.904871 6.730647 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071455" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="6.904871 6.730647 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071455" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="7.701184 1.018807 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041356" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="7.701184 1.018807 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041356" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="8.7506 0.676729 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048618" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="8.7506 0.676729 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048618" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="7.488949 6.143721 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072342" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="7.488949 6.143721 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072342" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="5.466731 7.517381 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064052" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="5.466731 7.517381 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064052" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="3.023991 6.872098 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060238" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="3.023991 6.872098 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060238" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="5.976731 3.288486 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043094" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="5.976731 3.288486 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043094" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="8.215669 8.360759 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073262" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="8.215669 8.360759 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073262" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="0.793081 6.54917 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065988" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="0.793081 6.54917 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065988" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="3.021582 5.298466 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05299" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="3.021582 5.298466 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05299" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="1.77836 1.17016 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057524" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="1.77836 1.17016 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057524" length="0.5"/></geometry></collision>
    <visual name="post_040"><origin xyz="3.604985 7.749468 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0446" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_040"><origin xyz="3.604985 7.749468 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0446" length="0.5"/></geometry></collision>
    <visual name="post_041"><origin xyz="4.4378 5.584003 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072853" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_041"><origin xyz="4.4378 5.584003 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072853" length="0.5"/></geometry></collision>
    <visual name="post_042"><origin xyz="7.824638 5.155946 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071002" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_042"><origin xyz="7.824638 5.155946 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071002" length="0.5"/></geometry></collision>
    <visual name="post_043"><origin xyz="9.277244 1.975096 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025314" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_043"><origin xyz="9.277244 1.975096 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025314" length="0.5"/></geometry></collision>
    <visual name="post_044"><origin xyz="1.149825 0.74166 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0415" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_044"><origin xyz="1.149825 0.74166 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0415" length="0.5"/></geometry></collision>
    <visual name="post_045"><origin xyz="8.550179 6.930446 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036695" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_045"><origin xyz="8.550179 6.930446 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.036695" length="0.5"/></geometry></collision>
    <visual name="post_046"><origin xyz="5.604985 2.496576 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054854" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_046"><origin xyz="5.604985 2.496576 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054854" length="0.5"/></geometry></collision>
    <visual name="post_047"><origin xyz="9.141738 6.250208 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064577" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_047"><origin xyz="9.141738 6.250208 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064577" length="0.5"/></geometry></collision>
    <visual name="post_048"><origin xyz="2.062066 7.993768 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046872" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_048"><origin xyz="2.062066 7.993768 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046872" length="0.5"/></geometry></collision>
    <visual name="post_049"><origin xyz="3.656245 9.168093 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032025" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_049"><origin xyz="3.656245 9.168093 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.032025" length="0.5"/></geometry></collision>
    <visual name="post_050"><origin xyz="3.106736 2.477619 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068002" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_050"><origin xyz="3.106736 2.477619 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.068002" length="0.5"/></geometry></collision>
    <visual name="post_051"><origin xyz="0.95259 4.631087 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045807" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_051"><origin xyz="0.95259 4.631087 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045807" length="0.5"/></geometry></collision>
    <visual name="post_052"><origin xyz="2.724179 0.613131 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057896" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_052"><origin xyz="2.724179 0.613131 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057896" length="0.5"/></geometry></collision>
    <visual name="post_053"><origin xyz="4.535247 1.449005 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071317" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_053"><origin xyz="4.535247 1.449005 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071317" length="0.5"/></geometry></collision>
    <visual name="post_054"><origin xyz="5.26321 9.114915 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060507" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_054"><origin xyz="5.26321 9.114915 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060507" length="0.5"/></geometry></collision>
    <visual name="post_055"><origin xyz="6.303413 6.778497 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046441" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_055"><origin xyz="6.303413 6.778497 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046441" length="0.5"/></geometry></collision>
    <visual name="post_056"><origin xyz="8.924375 5.020313 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074127" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_056"><origin xyz="8.924375 5.020313 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074127" length="0.5"/></geometry></collision>
    <visual name="post_057"><origin xyz="5.909817 5.982817 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038422" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_057"><origin xyz="5.909817 5.982817 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038422" length="0.5"/></geometry></collision>
    <visual name="post_058"><origin xyz="4.92949 3.856038 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069631" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_058"><origin xyz="4.92949 3.856038 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069631" length="0.5"/></geometry></collision>
    <visual name="post_059"><origin xyz="6.321422 9.400867 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045759" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_059"><origin xyz="6.321422 9.400867 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045759" length="0.5"/></geometry></collision>
    <visual name="post_060"><origin xyz="5.48594 1.60655 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028587" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_060"><origin xyz="5.48594 1.60655 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.028587" length="0.5"/></geometry></collision>
    <visual name="post_061"><origin xyz="7.825052 6.669684 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049727" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_061"><origin xyz="7.825052 6.669684 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049727" length="0.5"/></geometry></collision>
    <visual name="post_062"><origin xyz="6.48806 8.459902 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04588" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_062"><origin xyz="6.48806 8.459902 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04588" length="0.5"/></geometry></collision>
    <visual name="post_063"><origin xyz="3.997522 6.243115 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044726" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_063"><origin xyz="3.997522 6.243115 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044726" length="0.5"/></geometry></collision>
    <visual name="post_064"><origin xyz="4.050572 8.70531 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043063" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_064"><origin xyz="4.050572 8.70531 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043063" length="0.5"/></geometry></collision>
    <visual name="post_065"><origin xyz="3.702842 5.233215 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073376" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_065"><origin xyz="3.702842 5.233215 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073376" length="0.5"/></geometry></collision>
    <visual name="post_066"><origin xyz="6.990817 5.58724 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051901" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_066"><origin xyz="6.990817 5.58724 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051901" length="0.5"/></geometry></collision>
    <visual name="post_067"><origin xyz="5.837339 8.659772 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060623" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_067"><origin xyz="5.837339 8.659772 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060623" length="0.5"/></geometry></collision>
    <visual name="post_068"><origin xyz="1.813078 7.288987 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046317" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_068"><origin xyz="1.813078 7.288987 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046317" length="0.5"/></geometry></collision>
    <visual name="post_069"><origin xyz="9.165734 6.884378 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069798" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_069"><origin xyz="9.165734 6.884378 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069798" length="0.5"/></geometry></collision>
    <visual name="post_070"><origin xyz="2.901096 9.009688 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047596" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_070"><origin xyz="2.901096 9.009688 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047596" length="0.5"/></geometry></collision>
    <visual name="post_071"><origin xyz="3.029975 3.756113 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072342" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_071"><origin xyz="3.029975 3.756113 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072342" length="0.5"/></geometry></collision>
    <visual name="post_072"><origin xyz="4.801816 5.008863 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066836" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_072"><origin xyz="4.801816 5.008863 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.066836" length="0.5"/></geometry></collision>
    <visual name="post_073"><origin xyz="3.740077 3.562188 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063003" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_073"><origin xyz="3.740077 3.562188 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063003" length="0.5"/></geometry></collision>
    <visual name="post_074"><origin xyz="6.870367 7.351209 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061624" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_074"><origin xyz="6.870367 7.351209 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061624" length="0.5"/></geometry></collision>
    <visual name="post_075"><origin xyz="5.730815 6.568619 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035773" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_075"><origin xyz="5.730815 6.568619 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035773" length="0.5"/></geometry></collision>
  </link>
</robot>
