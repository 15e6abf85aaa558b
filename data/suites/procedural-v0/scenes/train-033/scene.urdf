<?xml version="1.0"?>
<!-- scenebench scene train-033 (clutter-v0, seed 33, hash 111ffe109ed7d44b) -->
<robot name="scene_train-033">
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
    <visual name="box_004"><origin xyz="4.447694 5.671214 0.25" rpy="0 0 1.849711"/><geometry><box size="0.551386 0.829462 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="4.447694 5.671214 0.25" rpy="0 0 1.849711"/><geometry><box size="0.551386 0.829462 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="5.421977 2.080428 0.25" rpy="0 0 0.155734"/><geometry><box size="0.379043 0.539952 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="5.421977 2.080428 0.25" rpy="0 0 0.155734"/><geometry><box size="0.379043 0.539952 0.5"/></geometry></collision>
    <visual name="cylinder_006"><origin xyz="4.054613 2.153706 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.211886" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_006"><origin xyz="4.054613 2.153706 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.211886" length="0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="7.987393 8.226727 0.25" rpy="0 0 0.929222"/><geometry><box size="0.676387 0.798291 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="7.987393 8.226727 0.25" rpy="0 0 0.929222"/><geometry><box size="0.676387 0.798291 0.5"/></geometry></collision>
    <visual name="cylinder_008"><origin xyz="0.955978 0.847465 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.183141" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_008"><origin xyz="0.955978 0.847465 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.183141" length="0.5"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="7.420063 4.731964 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.250792" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="7.420063 4.731964 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.250792" length="0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="2.029421 7.431151 0.25" rpy="0 0 0"/><geometry><box size="0.796789 0.625088 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="2.029421 7.431151 0.25" rpy="0 0 0"/><geometry><box size="0.796789 0.625088 0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="6.2691 6.905627 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.260908" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="6.2691 6.905627 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.260908" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="7.353407 3.818836 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.155421" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="7.353407 3.818836 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.155421" length="0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="7.051664 1.470248 0.25" rpy="0 0 0"/><geometry><box size="0.703888 0.750751 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="7.051664 1.470248 0.25" rpy="0 0 0"/><geometry><box size="0.703888 0.750751 0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="3.042885 3.04517 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.389741" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="3.042885 3.04517 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.389741" length="0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="7.809944 6.664056 0.25" rpy="0 0 0"/><geometry><box size="0.441622 0.308012 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="7.809944 6.664056 0.25" rpy="0 0 0"/><geometry><box size="0.441622 0.308012 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="3.273245 8.966409 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.154953" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="3.273245 8.966409 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.154953" length="0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="3.037818 4.603035 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.33291" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="3.037818 4.603035 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.33291" length="0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="1.281157 6.198043 0.25" rpy="0 0 2.612429"/><geometry><box size="0.768778 0.881308 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="1.281157 6.198043 0.25" rpy="0 0 2.612429"/><geometry><box size="0.768778 0.881308 0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="6.006549 8.457226 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.378262" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="6.006549 8.457226 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.378262" length="0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="4.697142 6.994815 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.197664" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="4.697142 6.994815 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.197664" length="0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="5.290031 4.578173 0.25" rpy="0 0 1.772033"/><geometry><box size="0.881732 0.451134 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="5.290031 4.578173 0.25" rpy="0 0 1.772033"/><geometry><box size="0.881732 0.451134 0.5"/></geometry></collision>
    <visual name="cylinder_022"><origin xyz="4.758546 3.139265 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.385978" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_022"><origin xyz="4.758546 3.139265 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.385978" length="0.5"/></geometry></collision>
    <visual name="cylinder_023"><origin xyz="1.765781 4.318395 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.30827" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_023"><origin xyz="1.765781 4.318395 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.30827" length="0.5"/></geometry></collision>
    <visual name="cylinder_024"><origin xyz="7.254034 2.757512 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.220659" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_024"><origin xyz="7.254034 2.757512 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.220659" length="0.5"/></geometry></collision>
    <visual name="box_025"><origin xyz="8.481537 2.767383 0.25" rpy="0 0 1.364282"/><geometry><box size="0.441189 0.845225 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_025"><origin xyz="8.481537 2.767383 0.25" rpy="0 0 1.364282"/><geometry><box size="0.441189 0.845225 0.5"/></geometry></collision>
    <visual name="box_026"><origin xyz="1.891516 2.753063 0.25" rpy="0 0 0"/><geometry><box size="0.352854 0.554053 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_026"><origin xyz="1.891516 2.753063 0.25" rpy="0 0 0"/><geometry><box size="0.352854 0.554053 0.5"/></geometry></collision>
    <visual name="cylinder_027"><origin xyz="5.188375 1.006446 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.215178" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_027"><origin xyz="5.188375 1.006446 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.215178" length="0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="4.464065 8.864274 0.25" rpy="0 0 1.161385"/><geometry><box size="0.531888 0.775387 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="4.464065 8.864274 0.25" rpy="0 0 1.161385"/><geometry><box size="0.531888 0.775387 0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="8.158449 0.863822 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.170242" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="8.158449 0.863822 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.170242" length="0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="8.535642 5.819733 0.25" rpy="0 0 0"/><geometry><box size="0.42202 0.555675 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="8.535642 5.819733 0.25" rpy="0 0 0"/><geometry><box size="0.42202 0.555675 0.5"/></geometry></collision>
    <visual name="cylinder_031"><origin xyz="2.939578 0.971566 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.238142" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_031"><origin xyz="2.939578 0.971566 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.238142" length="0.5"/></geometry></collision>
    <visual name="box_032"><origin xyz="0.828171 1.913863 0.25" rpy="0 0 0"/><geometry><box size="0.35992 0.352706 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_032"><origin xyz="0.828171 1.913863 0.25" rpy="0 0 0"/><geometry><box size="0.35992 0.352706 0.5"/></geometry></collision>
    <visual name="cylinder_033"><origin xyz="2.267309 9.18535 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.178536" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_033"><origin xyz="2.267309 9.18535 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.178536" length="0.5"/></geometry></collision>
    <visual name="box_034"><origin xyz="3.771145 7.935222 0.25" rpy="0 0 1.093575"/><geometry><box size="0.322364 0.302253 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_034"><origin xyz="3.771145 7.935222 0.25" rpy="0 0 1.093575"/><geometry><box size="0.322364 0.302253 0.5"/></geometry></collision>
    <visual name="cylinder_035"><origin xyz="6.451362 5.097324 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.171085" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_035"><origin xyz="6.451362 5.097324 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.171085" length="0.5"/></geometry></collision>
    <visual name="cylinder_036"><origin xyz="0.864909 3.585311 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.257999" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_036"><origin xyz="0.864909 3.585311 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.257999" length="0.5"/></geometry></collision>
    <visual name="cylinder_037"><origin xyz="3.495985 6.430384 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.179381" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_037"><origin xyz="3.495985 6.430384 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.179381" length="0.5"/></geometry></collision>
    <visual name="box_038"><origin xyz="4.265454 4.178885 0.25" rpy="0 0 0"/><geometry><box size="0.601209 0.304026 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_038"><origin xyz="4.265454 4.178885 0.25" rpy="0 0 0"/><geometry><box size="0.601209 0.304026 0.5"/></geometry></collision>
    <visual name="cylinder_039"><origin xyz="6.00081 3.414905 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.211571" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_039"><origin xyz="6.00081 3.414905 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.211571" length="0.5"/></geometry></collision>
    <visual name="cylinder_040"><origin xyz="4.098809 0.954212 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.324997" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_040"><origin xyz="4.098809 0.954212 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.324997" length="0.5"/></geometry></collision>
    <visual name="box_041"><origin xyz="0.850601 8.714958 0.25" rpy="0 0 0"/><geometry><box size="0.330313 0.57746 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_041"><origin xyz="0.850601 8.714958 0.25" rpy="0 0 0"/><geometry><box size="0.330313 0.57746 0.5"/></geometry></collision>
  </link>
</robot>
