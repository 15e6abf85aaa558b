<?xml version="1.0"?>
<!-- scenebench scene dev-041 (clutter-v0, seed 10041, hash ad7b7d58689fc0a2) -->
<robot name="scene_dev-041">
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
    <visual name="cylinder_004"><origin xyz="5.961512 1.025217 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.289938" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_004"><origin xyz="5.961512 1.025217 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.289938" length="0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="4.392644 1.496078 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.158689" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="4.392644 1.496078 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.158689" length="0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="4.1525 4.372401 0.25" rpy="0 0 0"/><geometry><box size="0.476898 0.403212 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="4.1525 4.372401 0.25" rpy="0 0 0"/><geometry><box size="0.476898 0.403212 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="3.615516 6.679472 0.25" rpy="0 0 0.790007"/><geometry><box size="0.438482 0.603575 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="3.615516 6.679472 0.25" rpy="0 0 0.790007"/><geometry><box size="0.438482 0.603575 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="2.834152 2.176505 0.25" rpy="0 0 0"/><geometry><box size="0.334013 0.765866 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="2.834152 2.176505 0.25" rpy="0 0 0"/><geometry><box size="0.334013 0.765866 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.303879 2.500297 0.25" rpy="0 0 2.518887"/><geometry><box size="0.567359 0.80134 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.303879 2.500297 0.25" rpy="0 0 2.518887"/><geometry><box size="0.567359 0.80134 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.247853 8.361933 0.25" rpy="0 0 0"/><geometry><box size="0.728606 0.411471 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.247853 8.361933 0.25" rpy="0 0 0"/><geometry><box size="0.728606 0.411471 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="1.122643 3.031818 0.25" rpy="0 0 2.151395"/><geometry><box size="0.335066 0.575575 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="1.122643 3.031818 0.25" rpy="0 0 2.151395"/><geometry><box size="0.335066 0.575575 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="1.115401 8.437378 0.25" rpy="0 0 0"/><geometry><box size="0.749451 0.356754 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="1.115401 8.437378 0.25" rpy="0 0 0"/><geometry><box size="0.749451 0.356754 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="6.23921 6.975198 0.25" rpy="0 0 0"/><geometry><box size="0.923145 0.701114 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="6.23921 6.975198 0.25" rpy="0 0 0"/><geometry><box size="0.923145 0.701114 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="3.784754 2.787424 0.25" rpy="0 0 0"/><geometry><box size="0.610683 0.568664 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="3.784754 2.787424 0.25" rpy="0 0 0"/><geometry><box size="0.610683 0.568664 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="7.570657 1.412922 0.25" rpy="0 0 0"/><geometry><box size="0.444012 0.84231 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="7.570657 1.412922 0.25" rpy="0 0 0"/><geometry><box size="0.444012 0.84231 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="6.278993 4.275885 0.25" rpy="0 0 2.850734"/><geometry><box size="0.313871 0.472197 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="6.278993 4.275885 0.25" rpy="0 0 2.850734"/><geometry><box size="0.313871 0.472197 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="6.954789 5.750419 0.25" rpy="0 0 0"/><geometry><box size="0.721172 0.935711 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="6.954789 5.750419 0.25" rpy="0 0 0"/><geometry><box size="0.721172 0.935711 0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="3.608212 1.350946 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.159786" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="3.608212 1.350946 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.159786" length="0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="6.310337 2.134634 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.159457" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="6.310337 2.134634 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.159457" length="0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="2.552788 3.323526 0.25" rpy="0 0 0"/><geometry><box size="0.349888 0.352595 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="2.552788 3.323526 0.25" rpy="0 0 0"/><geometry><box size="0.349888 0.352595 0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="0.911817 4.88782 0.25" rpy="0 0 0.201189"/><geometry><box size="0.362928 0.433191 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="0.911817 4.88782 0.25" rpy="0 0 0.201189"/><geometry><box size="0.362928 0.433191 0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="4.860164 5.809965 0.25" rpy="0 0 0"/><geometry><box size="0.717752 0.478954 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="4.860164 5.809965 0.25" rpy="0 0 0"/><geometry><box size="0.717752 0.478954 0.5"/></geometry></collision>
    <visual name="cylinder_023"><origin xyz="2.183172 8.611773 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.269262" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_023"><origin xyz="2.183172 8.611773 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.269262" length="0.5"/></geometry></collision>
    <visual name="box_024"><origin xyz="1.311075 7.074021 0.25" rpy="0 0 0"/><geometry><box size="0.684336 0.806246 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_024"><origin xyz="1.311075 7.074021 0.25" rpy="0 0 0"/><geometry><box size="0.684336 0.806246 0.5"/></geometry></collision>
    <visual name="cylinder_025"><origin xyz="7.003875 8.136918 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.209076" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_025"><origin xyz="7.003875 8.136918 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.209076" length="0.5"/></geometry></collision>
    <visual name="cylinder_026"><origin xyz="1.471364 1.518349 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.211616" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_026"><origin xyz="1.471364 1.518349 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.211616" length="0.5"/></geometry></collision>
    <visual name="cylinder_027"><origin xyz="6.422973 9.014775 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.391445" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_027"><origin xyz="6.422973 9.014775 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.391445" length="0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="3.759733 8.496175 0.25" rpy="0 0 1.15392"/><geometry><box size="0.816205 0.612844 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="3.759733 8.496175 0.25" rpy="0 0 1.15392"/><geometry><box size="0.816205 0.612844 0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="2.549232 4.246916 0.25" rpy="0 0 0"/><geometry><box size="0.920716 0.469176 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="2.549232 4.246916 0.25" rpy="0 0 0"/><geometry><box size="0.920716 0.469176 0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="7.926406 6.390103 0.25" rpy="0 0 0"/><geometry><box size="0.396272 0.623004 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="7.926406 6.390103 0.25" rpy="0 0 0"/><geometry><box size="0.396272 0.623004 0.5"/></geometry></collision>
    <visual name="cylinder_031"><origin xyz="7.713068 3.508322 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.315627" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_031"><origin xyz="7.713068 3.508322 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.315627" length="0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="2.398907 0.78423 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.189606" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="2.398907 0.78423 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.189606" length="0.5"/></geometry></collision>
    <visual name="cylinder_033"><origin xyz="9.217592 6.697157 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.20796" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_033"><origin xyz="9.217592 6.697157 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.20796" length="0.5"/></geometry></collision>
    <visual name="cylinder_034"><origin xyz="5.363311 2.286034 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.22727" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_034"><origin xyz="5.363311 2.286034 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.22727" length="0.5"/></geometry></collision>
    <visual name="cylinder_035"><origin xyz="2.902798 7.741782 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.192074" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_035"><origin xyz="2.902798 7.741782 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.192074" length="0.5"/></geometry></collision>
    <visual name="box_036"><origin xyz="6.175978 3.230128 0.25" rpy="0 0 0"/><geometry><box size="0.547887 0.490463 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_036"><origin xyz="6.175978 3.230128 0.25" rpy="0 0 0"/><geometry><box size="0.547887 0.490463 0.5"/></geometry></collision>
    <visual name="cylinder_037"><origin xyz="3.397101 5.514899 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.228808" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_037"><origin xyz="3.397101 5.514899 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.228808" length="0.5"/></geometry></collision>
    <visual name="cylinder_038"><origin xyz="9.09827 4.912581 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.344274" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_038"><origin xyz="9.09827 4.912581 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.344274" length="0.5"/></geometry></collision>
    <visual name="cylinder_039"><origin xyz="2.775337 6.133612 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.165126" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_039"><origin xyz="2.775337 6.133612 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.165126" length="0.5"/></geometry></collision>
    <visual name="cylinder_040"><origin xyz="8.045755 4.671074 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.174364" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_040"><origin xyz="8.045755 4.671074 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.174364" length="0.5"/></geometry></collision>
    <visual name="box_041"><origin xyz="8.653469 1.401999 0.25" rpy="0 0 0.406477"/><geometry><box size="0.752747 0.52986 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_041"><origin xyz="8.653469 1.401999 0.25" rpy="0 0 0.406477"/><geometry><box size="0.752747 0.52986 0.5"/></geometry></collision>
    <visual name="box_042"><origin xyz="5.450072 4.866074 0.25" rpy="0 0 3.02969"/><geometry><box size="0.351849 0.450811 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_042"><origin xyz="5.450072 4.866074 0.25" rpy="0 0 3.02969"/><geometry><box size="0.351849 0.450811 0.5"/></geometry></collision>
    <visual name="box_043"><origin xyz="1.959978 5.337308 0.25" rpy="0 0 0"/><geometry><box size="0.4008 0.871626 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_043"><origin xyz="1.959978 5.337308 0.25" rpy="0 0 0"/><geometry><box size="0.4008 0.871626 0.5"/></geometry></collision>
    <visual name="cylinder_044"><origin xyz="4.724807 7.339911 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.244108" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_044"><origin xyz="4.724807 7.339911 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.244108" length="0.5"/></geometry></collision>
    <visual name="cylinder_045"><origin xyz="5.282365 3.775075 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18468" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_045"><origin xyz="5.282365 3.775075 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18468" length="0.5"/></geometry></collision>
    <visual name="cylinder_046"><origin xyz="0.969352 3.965429 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.218851" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_046"><origin xyz="0.969352 3.965429 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.218851" length="0.5"/></geometry></collision>
    <visual name="cylinder_047"><origin xyz="7.200461 4.56027 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.241151" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_047"><origin xyz="7.200461 4.56027 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.241151" length="0.5"/></geometry></collision>
    <visual name="cylinder_048"><origin xyz="5.459996 8.271456 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.201504" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_048"><origin xyz="5.459996 8.271456 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.201504" length="0.5"/></geometry></collision>
    <visual name="cylinder_049"><origin xyz="5.055288 1.036043 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.211702" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_049"><origin xyz="5.055288 1.036043 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.211702" length="0.5"/></geometry></collision>
  </link>
</robot>
