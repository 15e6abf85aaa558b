<?xml version="1.0"?>
<!-- scenebench scene dev-017 (clutter-v0, seed 10017, hash 183ae0a64f0d87ed) -->
<robot name="scene_dev-017">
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
    <visual name="box_004"><origin xyz="5.982734 2.81709 0.25" rpy="0 0 0"/><geometry><box size="0.523073 0.57004 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.982734 2.81709 0.25" rpy="0 0 0"/><geometry><box size="0.523073 0.57004 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.997934 4.375511 0.25" rpy="0 0 1.287853"/><geometry><box size="0.589141 0.866168 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.997934 4.375511 0.25" rpy="0 0 1.287853"/><geometry><box size="0.589141 0.866168 0.5"/></geometry></collision>
    <visual name="cylinder_006"><origin xyz="1.521338 1.004675 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.23467" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_006"><origin xyz="1.521338 1.004675 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.23467" length="0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="2.674264 6.441699 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.349348" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="2.674264 6.441699 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.349348" length="0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="6.331294 8.397312 0.25" rpy="0 0 1.456636"/><geometry><box size="0.828196 0.783384 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="6.331294 8.397312 0.25" rpy="0 0 1.456636"/><geometry><box size="0.828196 0.783384 0.5"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="8.037108 4.704269 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.167085" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="8.037108 4.704269 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.167085" length="0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="3.423231 2.244736 0.25" rpy="0 0 0"/><geometry><box size="0.891619 0.815831 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="3.423231 2.244736 0.25" rpy="0 0 0"/><geometry><box size="0.891619 0.815831 0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="6.379592 5.229548 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.31644" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="6.379592 5.229548 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.31644" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="4.696499 1.152962 0.25" rpy="0 0 0"/><geometry><box size="0.738029 0.417322 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="4.696499 1.152962 0.25" rpy="0 0 0"/><geometry><box size="0.738029 0.417322 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="8.614687 3.982853 0.25" rpy="0 0 0"/><geometry><box size="0.413303 0.410854 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="8.614687 3.982853 0.25" rpy="0 0 0"/><geometry><box size="0.413303 0.410854 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="5.042265 7.291827 0.25" rpy="0 0 0"/><geometry><box size="0.964208 0.690026 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="5.042265 7.291827 0.25" rpy="0 0 0"/><geometry><box size="0.964208 0.690026 0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="2.20933 2.782963 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.280463" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="2.20933 2.782963 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.280463" length="0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="1.64704 8.684596 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.282374" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="1.64704 8.684596 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.282374" length="0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="5.068663 5.458314 0.25" rpy="0 0 0.103743"/><geometry><box size="0.995485 0.307843 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="5.068663 5.458314 0.25" rpy="0 0 0.103743"/><geometry><box size="0.995485 0.307843 0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="3.854161 5.865779 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.157145" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="3.854161 5.865779 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.157145" length="0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="1.505237 3.545379 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.342535" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="1.505237 3.545379 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.342535" length="0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="6.136158 1.382943 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.203879" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="6.136158 1.382943 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.203879" length="0.5"/></geometry></collision>
    <visual name="cylinder_021"><origin xyz="3.79694 8.415887 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.212383" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_021"><origin xyz="3.79694 8.415887 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.212383" length="0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="9.012446 2.921618 0.25" rpy="0 0 1.81915"/><geometry><box size="0.34317 0.453001 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="9.012446 2.921618 0.25" rpy="0 0 1.81915"/><geometry><box size="0.34317 0.453001 0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="5.729542 4.012907 0.25" rpy="0 0 0"/><geometry><box size="0.330977 0.402173 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="5.729542 4.012907 0.25" rpy="0 0 0"/><geometry><box size="0.330977 0.402173 0.5"/></geometry></collision>
    <visual name="cylinder_024"><origin xyz="7.143192 1.2977 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.172788" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_024"><origin xyz="7.143192 1.2977 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.172788" length="0.5"/></geometry></collision>
    <visual name="box_025"><origin xyz="0.696288 1.666585 0.25" rpy="0 0 0"/><geometry><box size="0.385227 0.664497 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_025"><origin xyz="0.696288 1.666585 0.25" rpy="0 0 0"/><geometry><box size="0.385227 0.664497 0.5"/></geometry></collision>
    <visual name="box_026"><origin xyz="8.071504 6.402296 0.25" rpy="0 0 0"/><geometry><box size="0.638274 0.309549 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_026"><origin xyz="8.071504 6.402296 0.25" rpy="0 0 0"/><geometry><box size="0.638274 0.309549 0.5"/></geometry></collision>
    <visual name="cylinder_027"><origin xyz="2.860396 7.827141 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.23" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_027"><origin xyz="2.860396 7.827141 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.23" length="0.5"/></geometry></collision>
    <visual name="cylinder_028"><origin xyz="1.798492 5.258387 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.332479" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_028"><origin xyz="1.798492 5.258387 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.332479" length="0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="7.964216 2.491099 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.326014" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="7.964216 2.491099 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.326014" length="0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="8.977955 6.61094 0.25" rpy="0 0 3.09806"/><geometry><box size="0.328503 0.958919 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="8.977955 6.61094 0.25" rpy="0 0 3.09806"/><geometry><box size="0.328503 0.958919 0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="8.169254 9.213109 0.25" rpy="0 0 0"/><geometry><box size="0.3526 0.5714 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="8.169254 9.213109 0.25" rpy="0 0 0"/><geometry><box size="0.3526 0.5714 0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="4.557641 3.607938 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.192916" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="4.557641 3.607938 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.192916" length="0.5"/></geometry></collision>
    <visual name="cylinder_033"><origin xyz="8.943476 9.243355 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18944" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_033"><origin xyz="8.943476 9.243355 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18944" length="0.5"/></geometry></collision>
    <visual name="cylinder_034"><origin xyz="7.034166 3.38173 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.318223" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_034"><origin xyz="7.034166 3.38173 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.318223" length="0.5"/></geometry></collision>
    <visual name="cylinder_035"><origin xyz="2.358336 0.783901 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.164092" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_035"><origin xyz="2.358336 0.783901 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.164092" length="0.5"/></geometry></collision>
    <visual name="cylinder_036"><origin xyz="4.203754 4.547819 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.16115" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_036"><origin xyz="4.203754 4.547819 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.16115" length="0.5"/></geometry></collision>
    <visual name="cylinder_037"><origin xyz="9.067519 8.190261 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.217772" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_037"><origin xyz="9.067519 8.190261 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.217772" length="0.5"/></geometry></collision>
    <visual name="cylinder_038"><origin xyz="7.245081 4.506778 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.208898" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_038"><origin xyz="7.245081 4.506778 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.208898" length="0.5"/></geometry></collision>
    <visual name="box_039"><origin xyz="4.697227 2.170595 0.25" rpy="0 0 0"/><geometry><box size="0.678457 0.647432 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_039"><origin xyz="4.697227 2.170595 0.25" rpy="0 0 0"/><geometry><box size="0.678457 0.647432 0.5"/></geometry></collision>
    <visual name="box_040"><origin xyz="0.75216 6.853308 0.25" rpy="0 0 0.294084"/><geometry><box size="0.340803 0.468181 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_040"><origin xyz="0.75216 6.853308 0.25" rpy="0 0 0.294084"/><geometry><box size="0.340803 0.468181 0.5"/></geometry></collision>
    <visual name="cylinder_041"><origin xyz="7.956296 7.728035 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.161644" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_041"><origin xyz="7.956296 7.728035 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.161644" length="0.5"/></geometry></collision>
    <visual name="box_042"><origin xyz="0.707351 4.310078 0.25" rpy="0 0 0"/><geometry><box size="0.318591 0.376867 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_042"><origin xyz="0.707351 4.310078 0.25" rpy="0 0 0"/><geometry><box size="0.318591 0.376867 0.5"/></geometry></collision>
    <visual name="cylinder_043"><origin xyz="5.189224 8.281768 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.153629" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_043"><origin xyz="5.189224 8.281768 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.153629" length="0.5"/></geometry></collision>
    <visual name="cylinder_044"><origin xyz="7.421908 8.792809 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.168314" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_044"><origin xyz="7.421908 8.792809 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.168314" length="0.5"/></geometry></collision>
    <visual name="cylinder_045"><origin xyz="3.938636 7.537937 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.211943" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_045"><origin xyz="3.938636 7.537937 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.211943" length="0.5"/></geometry></collision>
    <visual name="cylinder_046"><origin xyz="7.606799 5.580894 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.175192" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_046"><origin xyz="7.606799 5.580894 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.175192" length="0.5"/></geometry></collision>
    <visual name="cylinder_047"><origin xyz="6.499679 6.191822 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.20242" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_047"><origin xyz="6.499679 6.191822 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.20242" length="0.5"/></geometry></collision>
    <visual name="cylinder_048"><origin xyz="0.708919 8.436101 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.178483" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_048"><origin xyz="0.708919 8.436101 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.178483" length="0.5"/></geometry></collision>
    <visual name="cylinder_049"><origin xyz="5.688932 6.339464 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.198192" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_049"><origin xyz="5.688932 6.339464 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.198192" length="0.5"/></geometry></collision>
    <visual name="box_050"><origin xyz="9.313249 1.702616 0.25" rpy="0 0 0"/><geometry><box size="0.324357 0.817097 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_050"><origin xyz="9.313249 1.702616 0.25" rpy="0 0 0"/><geometry><box size="0.324357 0.817097 0.5"/></geometry></collision>
    <visual name="box_051"><origin xyz="1.670652 6.421846 0.25" rpy="0 0 1.849237"/><geometry><box size="0.347736 0.439312 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_051"><origin xyz="1.670652 6.421846 0.25" rpy="0 0 1.849237"/><geometry><box size="0.347736 0.439312 0.5"/></geometry></collision>
    <visual name="cylinder_052"><origin xyz="8.421764 0.991655 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.307491" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_052"><origin xyz="8.421764 0.991655 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.307491" length="0.5"/></geometry></collision>
    <visual name="cylinder_053"><origin xyz="2.574496 8.989231 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.179796" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_053"><origin xyz="2.574496 8.989231 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.179796" length="0.5"/></geometry></collision>
    <visual name="cylinder_054"><origin xyz="6.182399 7.080758 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.249727" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_054"><origin xyz="6.182399 7.080758 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.249727" length="0.5"/></geometry></collision>
  </link>
</robot>
