<?xml version="1.0"?>
<!-- scenebench scene train-177 (clutter-v0, seed 177, hash 32f611232d295b01) -->
<robot name="scene_train-177">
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
    <visual name="box_004"><origin xyz="4.86278 3.172159 0.25" rpy="0 0 0"/><geometry><box size="0.874576 0.417719 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="4.86278 3.172159 0.25" rpy="0 0 0"/><geometry><box size="0.874576 0.417719 0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="7.828974 8.991931 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.30964" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="7.828974 8.991931 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.30964" length="0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="5.390824 6.487835 0.25" rpy="0 0 0"/><geometry><box size="0.634287 0.379278 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="5.390824 6.487835 0.25" rpy="0 0 0"/><geometry><box size="0.634287 0.379278 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="3.207861 6.935265 0.25" rpy="0 0 0"/><geometry><box size="0.773061 0.733643 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="3.207861 6.935265 0.25" rpy="0 0 0"/><geometry><box size="0.773061 0.733643 0.5"/></geometry></collision>
    <visual name="cylinder_008"><origin xyz="1.092287 7.633036 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.163189" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_008"><origin xyz="1.092287 7.633036 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.163189" length="0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="1.993088 1.244801 0.25" rpy="0 0 0"/><geometry><box size="0.383724 0.31617 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="1.993088 1.244801 0.25" rpy="0 0 0"/><geometry><box size="0.383724 0.31617 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="8.744831 2.074393 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.240517" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="8.744831 2.074393 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.240517" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="6.87241 7.704307 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.343874" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="6.87241 7.704307 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.343874" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="4.628929 7.555046 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.266837" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="4.628929 7.555046 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.266837" length="0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="3.057437 8.630758 0.25" rpy="0 0 0"/><geometry><box size="0.523196 0.507679 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="3.057437 8.630758 0.25" rpy="0 0 0"/><geometry><box size="0.523196 0.507679 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="3.713034 2.932434 0.25" rpy="0 0 0"/><geometry><box size="0.330015 0.623202 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="3.713034 2.932434 0.25" rpy="0 0 0"/><geometry><box size="0.330015 0.623202 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="3.185705 5.267437 0.25" rpy="0 0 1.870844"/><geometry><box size="0.377345 0.716882 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="3.185705 5.267437 0.25" rpy="0 0 1.870844"/><geometry><box size="0.377345 0.716882 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="5.751465 5.075371 0.25" rpy="0 0 0"/><geometry><box size="0.500567 0.618899 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="5.751465 5.075371 0.25" rpy="0 0 0"/><geometry><box size="0.500567 0.618899 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="6.844972 2.664734 0.25" rpy="0 0 3.111546"/><geometry><box size="0.692475 0.337116 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="6.844972 2.664734 0.25" rpy="0 0 3.111546"/><geometry><box size="0.692475 0.337116 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="1.136207 3.817198 0.25" rpy="0 0 1.422254"/><geometry><box size="0.647704 0.697024 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="1.136207 3.817198 0.25" rpy="0 0 1.422254"/><geometry><box size="0.647704 0.697024 0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="7.019562 5.543758 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.231751" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="7.019562 5.543758 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.231751" length="0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="8.582138 4.659789 0.25" rpy="0 0 0.658026"/><geometry><box size="0.834731 0.501388 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="8.582138 4.659789 0.25" rpy="0 0 0.658026"/><geometry><box size="0.834731 0.501388 0.5"/></geometry></collision>
    <visual name="cylinder_021"><origin xyz="3.698326 4.255342 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.229943" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_021"><origin xyz="3.698326 4.255342 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.229943" length="0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="6.886945 3.881491 0.25" rpy="0 0 0"/><geometry><box size="0.547281 0.760913 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="6.886945 3.881491 0.25" rpy="0 0 0"/><geometry><box size="0.547281 0.760913 0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="6.327261 1.148669 0.25" rpy="0 0 0"/><geometry><box size="0.905631 0.304766 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="6.327261 1.148669 0.25" rpy="0 0 0"/><geometry><box size="0.905631 0.304766 0.5"/></geometry></collision>
    <visual name="cylinder_024"><origin xyz="3.856047 1.157607 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.312837" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_024"><origin xyz="3.856047 1.157607 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.312837" length="0.5"/></geometry></collision>
    <visual name="box_025"><origin xyz="1.225532 2.441996 0.25" rpy="0 0 0"/><geometry><box size="0.442916 0.329033 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_025"><origin xyz="1.225532 2.441996 0.25" rpy="0 0 0"/><geometry><box size="0.442916 0.329033 0.5"/></geometry></collision>
    <visual name="cylinder_026"><origin xyz="8.146479 7.669336 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.247875" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_026"><origin xyz="8.146479 7.669336 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.247875" length="0.5"/></geometry></collision>
    <visual name="box_027"><origin xyz="4.950976 8.728254 0.25" rpy="0 0 1.897793"/><geometry><box size="0.533374 0.863766 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_027"><origin xyz="4.950976 8.728254 0.25" rpy="0 0 1.897793"/><geometry><box size="0.533374 0.863766 0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="4.365307 5.710576 0.25" rpy="0 0 0"/><geometry><box size="0.354121 0.532063 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="4.365307 5.710576 0.25" rpy="0 0 0"/><geometry><box size="0.354121 0.532063 0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="1.958351 7.392076 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.152857" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="1.958351 7.392076 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.152857" length="0.5"/></geometry></collision>
    <visual name="cylinder_030"><origin xyz="6.457967 8.939629 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.272652" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_030"><origin xyz="6.457967 8.939629 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.272652" length="0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="1.720669 5.138676 0.25" rpy="0 0 0"/><geometry><box size="0.392283 0.830488 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="1.720669 5.138676 0.25" rpy="0 0 0"/><geometry><box size="0.392283 0.830488 0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="2.567129 2.290154 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.240212" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="2.567129 2.290154 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.240212" length="0.5"/></geometry></collision>
    <visual name="box_033"><origin xyz="9.113428 6.315058 0.25" rpy="0 0 0"/><geometry><box size="0.533254 0.834709 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_033"><origin xyz="9.113428 6.315058 0.25" rpy="0 0 0"/><geometry><box size="0.533254 0.834709 0.5"/></geometry></collision>
    <visual name="box_034"><origin xyz="1.60463 8.829215 0.25" rpy="0 0 0"/><geometry><box size="0.703084 0.503139 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_034"><origin xyz="1.60463 8.829215 0.25" rpy="0 0 0"/><geometry><box size="0.703084 0.503139 0.5"/></geometry></collision>
    <visual name="cylinder_035"><origin xyz="4.819109 1.910501 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.200628" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_035"><origin xyz="4.819109 1.910501 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.200628" length="0.5"/></geometry></collision>
    <visual name="cylinder_036"><origin xyz="9.142287 8.139839 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.230177" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_036"><origin xyz="9.142287 8.139839 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.230177" length="0.5"/></geometry></collision>
    <visual name="cylinder_037"><origin xyz="2.35584 3.28798 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.24296" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_037"><origin xyz="2.35584 3.28798 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.24296" length="0.5"/></geometry></collision>
    <visual name="box_038"><origin xyz="0.821719 5.741959 0.25" rpy="0 0 0"/><geometry><box size="0.33967 0.845571 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_038"><origin xyz="0.821719 5.741959 0.25" rpy="0 0 0"/><geometry><box size="0.33967 0.845571 0.5"/></geometry></collision>
    <visual name="cylinder_039"><origin xyz="7.797316 6.36071 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.345336" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_039"><origin xyz="7.797316 6.36071 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.345336" length="0.5"/></geometry></collision>
  </link>
</robot>
