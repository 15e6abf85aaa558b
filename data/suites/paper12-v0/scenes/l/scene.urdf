<?xml version="1.0"?>
<!-- scenebench scene l (small-obstacles-v0, seed 1211, hash 852267e8368c1722) -->
<robot name="scene_l">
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
    <visual name="box_004"><origin xyz="4.638762 8.810701 0.25" rpy="0 0 2.993928"/><geometry><box size="0.584766 0.635024 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="4.638762 8.810701 0.25" rpy="0 0 2.993928"/><geometry><box size="0.584766 0.635024 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="5.530594 6.13872 0.25" rpy="0 0 0.091508"/><geometry><box size="0.653667 0.962595 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="5.530594 6.13872 0.25" rpy="0 0 0.091508"/><geometry><box size="0.653667 0.962595 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="8.741342 3.537444 0.25" rpy="0 0 1.835049"/><geometry><box size="1.041717 1.051903 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="8.741342 3.537444 0.25" rpy="0 0 1.835049"/><geometry><box size="1.041717 1.051903 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="3.680646 2.569513 0.25" rpy="0 0 2.13904"/><geometry><box size="0.575546 0.996081 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="3.680646 2.569513 0.25" rpy="0 0 2.13904"/><geometry><box size="0.575546 0.996081 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="8.298095 8.024169 0.25" rpy="0 0 2.565685"/><geometry><box size="1.151773 0.52338 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="8.298095 8.024169 0.25" rpy="0 0 2.565685"/><geometry><box size="1.151773 0.52338 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="1.72267 1.644733 0.25" rpy="0 0 2.987185"/><geometry><box size="1.044718 0.5391 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="1.72267 1.644733 0.25" rpy="0 0 2.987185"/><geometry><box size="1.044718 0.5391 0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="3.189414 8.729403 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05698" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="3.189414 8.729403 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05698" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="7.563233 3.607364 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055047" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="7.563233 3.607364 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055047" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="6.058133 8.802199 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059548" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="6.058133 8.802199 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059548" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="2.430632 7.199732 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031433" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="2.430632 7.199732 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031433" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="6.120789 1.532559 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054628" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="6.120789 1.532559 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054628" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="1.83517 0.731381 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063232" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="1.83517 0.731381 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063232" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="2.019311 8.119011 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060705" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="2.019311 8.119011 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060705" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="1.315814 8.728955 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062362" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="1.315814 8.728955 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062362" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="4.763732 7.320703 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050925" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="4.763732 7.320703 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.050925" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="1.37586 4.876177 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046282" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="1.37586 4.876177 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046282" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="2.608462 5.117629 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034896" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="2.608462 5.117629 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034896" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="3.966353 1.381846 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045895" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="3.966353 1.381846 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045895" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="2.422686 2.98006 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035455" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="2.422686 2.98006 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035455" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="2.911256 6.053915 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025974" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="2.911256 6.053915 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025974" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="0.734031 9.196053 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048111" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="0.734031 9.196053 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048111" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="3.432903 7.668095 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072883" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="3.432903 7.668095 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072883" length="0.5"/></geometry></collision>
    <visual name="post_026"><origin xyz="8.653826 4.930802 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053832" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_026"><origin xyz="8.653826 4.930802 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053832" length="0.5"/></geometry></collision>
    <visual name="post_027"><origin xyz="2.607273 0.814759 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03715" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_027"><origin xyz="2.607273 0.814759 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03715" length="0.5"/></geometry></collision>
    <visual name="post_028"><origin xyz="8.117247 9.327309 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073516" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_028"><origin xyz="8.117247 9.327309 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073516" length="0.5"/></geometry></collision>
    <visual name="post_029"><origin xyz="7.686307 1.310702 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055503" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_029"><origin xyz="7.686307 1.310702 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055503" length="0.5"/></geometry></collision>
    <visual name="post_030"><origin xyz="8.019923 5.353039 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053564" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_030"><origin xyz="8.019923 5.353039 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053564" length="0.5"/></geometry></collision>
    <visual name="post_031"><origin xyz="6.80889 2.42577 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033366" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_031"><origin xyz="6.80889 2.42577 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033366" length="0.5"/></geometry></collision>
    <visual name="post_032"><origin xyz="6.690734 6.486124 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047034" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_032"><origin xyz="6.690734 6.486124 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.047034" length="0.5"/></geometry></collision>
    <visual name="post_033"><origin xyz="9.38981 5.280646 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027451" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_033"><origin xyz="9.38981 5.280646 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027451" length="0.5"/></geometry></collision>
    <visual name="post_034"><origin xyz="7.034504 9.249176 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056185" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_034"><origin xyz="7.034504 9.249176 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056185" length="0.5"/></geometry></collision>
    <visual name="post_035"><origin xyz="6.983171 5.990532 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043394" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_035"><origin xyz="6.983171 5.990532 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043394" length="0.5"/></geometry></collision>
    <visual name="post_036"><origin xyz="6.915522 1.180248 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069364" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_036"><origin xyz="6.915522 1.180248 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069364" length="0.5"/></geometry></collision>
    <visual name="post_037"><origin xyz="7.038751 5.060328 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039546" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_037"><origin xyz="7.038751 5.060328 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039546" length="0.5"/></geometry></collision>
    <visual name="post_038"><origin xyz="3.817571 5.816853 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055086" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_038"><origin xyz="3.817571 5.816853 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055086" length="0.5"/></geometry></collision>
    <visual name="post_039"><origin xyz="2.246083 5.571651 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065819" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_039"><origin xyz="2.246083 5.571651 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065819" length="0.5"/></geometry></collision>
  </link>
</robot>
