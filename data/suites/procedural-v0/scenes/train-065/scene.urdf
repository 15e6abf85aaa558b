<?xml version="1.0"?>
<!-- scenebench scene train-065 (clutter-v0, seed 65, hash 1694f92a0239088c) -->
<robot name="scene_train-065">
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
    <visual name="cylinder_004"><origin xyz="9.328887 5.926115 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.160779" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_004"><origin xyz="9.328887 5.926115 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.160779" length="0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="6.266975 4.839338 0.25" rpy="0 0 0"/><geometry><box size="0.68813 0.999205 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="6.266975 4.839338 0.25" rpy="0 0 0"/><geometry><box size="0.68813 0.999205 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.710897 5.354702 0.25" rpy="0 0 0"/><geometry><box size="0.838729 0.319701 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.710897 5.354702 0.25" rpy="0 0 0"/><geometry><box size="0.838729 0.319701 0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="1.874874 8.543457 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.389996" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="1.874874 8.543457 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.389996" length="0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="1.788126 7.548664 0.25" rpy="0 0 0"/><geometry><box size="0.375892 0.317354 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="1.788126 7.548664 0.25" rpy="0 0 0"/><geometry><box size="0.375892 0.317354 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.395368 5.231656 0.25" rpy="0 0 0"/><geometry><box size="0.508956 0.781152 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.395368 5.231656 0.25" rpy="0 0 0"/><geometry><box size="0.508956 0.781152 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="6.923611 1.705906 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.373312" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="6.923611 1.705906 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.373312" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="7.894318 8.947625 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.334684" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="7.894318 8.947625 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.334684" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="3.572044 8.229283 0.25" rpy="0 0 0"/><geometry><box size="0.588316 0.537776 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="3.572044 8.229283 0.25" rpy="0 0 0"/><geometry><box size="0.588316 0.537776 0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="4.922838 3.417438 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.224772" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="4.922838 3.417438 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.224772" length="0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="5.368023 6.001338 0.25" rpy="0 0 0"/><geometry><box size="0.566044 0.594705 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="5.368023 6.001338 0.25" rpy="0 0 0"/><geometry><box size="0.566044 0.594705 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="5.09479 1.872773 0.25" rpy="0 0 0"/><geometry><box size="0.651645 0.742207 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="5.09479 1.872773 0.25" rpy="0 0 0"/><geometry><box size="0.651645 0.742207 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="7.442026 4.094676 0.25" rpy="0 0 0.305101"/><geometry><box size="0.377531 0.937057 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="7.442026 4.094676 0.25" rpy="0 0 0.305101"/><geometry><box size="0.377531 0.937057 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="3.969507 6.199615 0.25" rpy="0 0 0"/><geometry><box size="0.547754 0.835003 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="3.969507 6.199615 0.25" rpy="0 0 0"/><geometry><box size="0.547754 0.835003 0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="0.811049 3.615724 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.261217" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="0.811049 3.615724 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.261217" length="0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="8.325468 1.985693 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.164412" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="8.325468 1.985693 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.164412" length="0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="6.465621 8.924068 0.25" rpy="0 0 0"/><geometry><box size="0.736852 0.992635 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="6.465621 8.924068 0.25" rpy="0 0 0"/><geometry><box size="0.736852 0.992635 0.5"/></geometry></collision>
    <visual name="cylinder_021"><origin xyz="0.750953 7.412668 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.205919" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_021"><origin xyz="0.750953 7.412668 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.205919" length="0.5"/></geometry></collision>
    <visual name="cylinder_022"><origin xyz="8.356367 7.405426 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.168188" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_022"><origin xyz="8.356367 7.405426 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.168188" length="0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="6.475826 7.114036 0.25" rpy="0 0 0"/><geometry><box size="0.655708 0.827191 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="6.475826 7.114036 0.25" rpy="0 0 0"/><geometry><box size="0.655708 0.827191 0.5"/></geometry></collision>
    <visual name="box_024"><origin xyz="5.010365 7.621445 0.25" rpy="0 0 0"/><geometry><box size="0.510484 0.974402 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_024"><origin xyz="5.010365 7.621445 0.25" rpy="0 0 0"/><geometry><box size="0.510484 0.974402 0.5"/></geometry></collision>
    <visual name="box_025"><origin xyz="8.08671 0.864902 0.25" rpy="0 0 0"/><geometry><box size="0.511575 0.644394 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_025"><origin xyz="8.08671 0.864902 0.25" rpy="0 0 0"/><geometry><box size="0.511575 0.644394 0.5"/></geometry></collision>
    <visual name="cylinder_026"><origin xyz="8.718027 3.771425 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.37607" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_026"><origin xyz="8.718027 3.771425 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.37607" length="0.5"/></geometry></collision>
    <visual name="cylinder_027"><origin xyz="1.508814 4.115539 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.150014" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_027"><origin xyz="1.508814 4.115539 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.150014" length="0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="1.246425 0.72743 0.25" rpy="0 0 0"/><geometry><box size="0.658739 0.308054 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="1.246425 0.72743 0.25" rpy="0 0 0"/><geometry><box size="0.658739 0.308054 0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="9.204473 7.663852 0.25" rpy="0 0 0"/><geometry><box size="0.430593 0.544555 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="9.204473 7.663852 0.25" rpy="0 0 0"/><geometry><box size="0.430593 0.544555 0.5"/></geometry></collision>
    <visual name="cylinder_030"><origin xyz="2.120986 2.348614 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.150105" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_030"><origin xyz="2.120986 2.348614 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.150105" length="0.5"/></geometry></collision>
    <visual name="cylinder_031"><origin xyz="2.331729 4.081845 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.174775" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_031"><origin xyz="2.331729 4.081845 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.174775" length="0.5"/></geometry></collision>
    <visual name="box_032"><origin xyz="6.23448 3.032631 0.25" rpy="0 0 0"/><geometry><box size="0.937899 0.885343 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_032"><origin xyz="6.23448 3.032631 0.25" rpy="0 0 0"/><geometry><box size="0.937899 0.885343 0.5"/></geometry></collision>
    <visual name="cylinder_033"><origin xyz="3.375776 3.370264 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.299694" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_033"><origin xyz="3.375776 3.370264 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.299694" length="0.5"/></geometry></collision>
    <visual name="cylinder_034"><origin xyz="3.271243 9.192599 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.232189" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_034"><origin xyz="3.271243 9.192599 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.232189" length="0.5"/></geometry></collision>
    <visual name="cylinder_035"><origin xyz="6.885004 0.701639 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.172477" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_035"><origin xyz="6.885004 0.701639 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.172477" length="0.5"/></geometry></collision>
    <visual name="cylinder_036"><origin xyz="5.064755 4.683192 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.252243" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_036"><origin xyz="5.064755 4.683192 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.252243" length="0.5"/></geometry></collision>
    <visual name="box_037"><origin xyz="2.737596 1.271403 0.25" rpy="0 0 0.867905"/><geometry><box size="0.74098 0.998402 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_037"><origin xyz="2.737596 1.271403 0.25" rpy="0 0 0.867905"/><geometry><box size="0.74098 0.998402 0.5"/></geometry></collision>
    <visual name="cylinder_038"><origin xyz="7.6798 2.922299 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.28656" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_038"><origin xyz="7.6798 2.922299 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.28656" length="0.5"/></geometry></collision>
    <visual name="cylinder_039"><origin xyz="4.319287 9.061127 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.248436" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_039"><origin xyz="4.319287 9.061127 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.248436" length="0.5"/></geometry></collision>
    <visual name="cylinder_040"><origin xyz="3.015002 7.141353 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.226639" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_040"><origin xyz="3.015002 7.141353 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.226639" length="0.5"/></geometry></collision>
  </link>
</robot>
