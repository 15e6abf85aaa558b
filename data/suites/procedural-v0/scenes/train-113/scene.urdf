<?xml version="1.0"?>
<!-- scenebench scene train-113 (clutter-v0, seed 113, hash b8215d3afaf833a2) -->
<robot name="scene_train-113">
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
    <visual name="cylinder_004"><origin xyz="6.117024 2.914963 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.219784" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_004"><origin xyz="6.117024 2.914963 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.219784" length="0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="7.207438 8.15852 0.25" rpy="0 0 2.855647"/><geometry><box size="0.899367 0.428516 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="7.207438 8.15852 0.25" rpy="0 0 2.855647"/><geometry><box size="0.899367 0.428516 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="4.907113 6.426199 0.25" rpy="0 0 0"/><geometry><box size="0.806849 0.412129 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="4.907113 6.426199 0.25" rpy="0 0 0"/><geometry><box size="0.806849 0.412129 0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="8.042601 6.278581 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.399899" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="8.042601 6.278581 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.399899" length="0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="1.392591 4.079261 0.25" rpy="0 0 0"/><geometry><box size="0.710517 0.441339 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="1.392591 4.079261 0.25" rpy="0 0 0"/><geometry><box size="0.710517 0.441339 0.5"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="3.116277 4.787168 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.369501" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="3.116277 4.787168 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.369501" length="0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="1.053244 6.969724 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.351011" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="1.053244 6.969724 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.351011" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="0.801105 1.298698 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.268121" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="0.801105 1.298698 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.268121" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="4.384994 4.159644 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.399398" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="4.384994 4.159644 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.399398" length="0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="6.514439 1.829307 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.254906" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="6.514439 1.829307 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.254906" length="0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="4.144977 2.364363 0.25" rpy="0 0 0"/><geometry><box size="0.626157 0.641782 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="4.144977 2.364363 0.25" rpy="0 0 0"/><geometry><box size="0.626157 0.641782 0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="6.199489 6.688193 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.216241" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="6.199489 6.688193 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.216241" length="0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="5.318028 5.435791 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.179014" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="5.318028 5.435791 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.179014" length="0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="4.070253 8.13904 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.300477" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="4.070253 8.13904 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.300477" length="0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="5.824722 1.010812 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.223951" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="5.824722 1.010812 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.223951" length="0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="3.709141 6.331492 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.225108" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="3.709141 6.331492 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.225108" length="0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="1.339198 8.591855 0.25" rpy="0 0 0"/><geometry><box size="0.665815 0.862572 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="1.339198 8.591855 0.25" rpy="0 0 0"/><geometry><box size="0.665815 0.862572 0.5"/></geometry></collision>
    <visual name="cylinder_021"><origin xyz="5.916546 8.168736 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.257335" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_021"><origin xyz="5.916546 8.168736 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.257335" length="0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="9.204039 1.196456 0.25" rpy="0 0 3.116211"/><geometry><box size="0.534779 0.602706 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="9.204039 1.196456 0.25" rpy="0 0 3.116211"/><geometry><box size="0.534779 0.602706 0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="2.426098 7.247907 0.25" rpy="0 0 0"/><geometry><box size="0.823061 0.838488 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="2.426098 7.247907 0.25" rpy="0 0 0"/><geometry><box size="0.823061 0.838488 0.5"/></geometry></collision>
    <visual name="box_024"><origin xyz="2.667045 3.171939 0.25" rpy="0 0 0"/><geometry><box size="0.956902 0.973972 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_024"><origin xyz="2.667045 3.171939 0.25" rpy="0 0 0"/><geometry><box size="0.956902 0.973972 0.5"/></geometry></collision>
    <visual name="box_025"><origin xyz="8.159137 3.380442 0.25" rpy="0 0 0"/><geometry><box size="0.386759 0.467781 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_025"><origin xyz="8.159137 3.380442 0.25" rpy="0 0 0"/><geometry><box size="0.386759 0.467781 0.5"/></geometry></collision>
    <visual name="cylinder_026"><origin xyz="5.095581 8.812791 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.169883" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_026"><origin xyz="5.095581 8.812791 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.169883" length="0.5"/></geometry></collision>
    <visual name="cylinder_027"><origin xyz="2.541175 5.773792 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.173819" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_027"><origin xyz="2.541175 5.773792 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.173819" length="0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="6.91142 4.759747 0.25" rpy="0 0 0"/><geometry><box size="0.889637 0.517657 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="6.91142 4.759747 0.25" rpy="0 0 0"/><geometry><box size="0.889637 0.517657 0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="1.380137 2.328086 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.359121" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="1.380137 2.328086 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.359121" length="0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="9.106179 8.84266 0.25" rpy="0 0 1.358487"/><geometry><box size="0.654418 0.524813 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="9.106179 8.84266 0.25" rpy="0 0 1.358487"/><geometry><box size="0.654418 0.524813 0.5"/></geometry></collision>
    <visual name="cylinder_031"><origin xyz="9.260114 4.502531 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.186796" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_031"><origin xyz="9.260114 4.502531 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.186796" length="0.5"/></geometry></collision>
    <visual name="box_032"><origin xyz="5.340978 2.0289 0.25" rpy="0 0 0"/><geometry><box size="0.51968 0.607718 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_032"><origin xyz="5.340978 2.0289 0.25" rpy="0 0 0"/><geometry><box size="0.51968 0.607718 0.5"/></geometry></collision>
    <visual name="cylinder_033"><origin xyz="7.633679 1.513339 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.313142" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_033"><origin xyz="7.633679 1.513339 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.313142" length="0.5"/></geometry></collision>
    <visual name="cylinder_034"><origin xyz="8.865948 5.371673 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.244079" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_034"><origin xyz="8.865948 5.371673 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.244079" length="0.5"/></geometry></collision>
    <visual name="box_035"><origin xyz="2.312255 1.105673 0.25" rpy="0 0 0"/><geometry><box size="0.49413 0.861683 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_035"><origin xyz="2.312255 1.105673 0.25" rpy="0 0 0"/><geometry><box size="0.49413 0.861683 0.5"/></geometry></collision>
    <visual name="cylinder_036"><origin xyz="4.259756 1.051382 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.327764" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_036"><origin xyz="4.259756 1.051382 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.327764" length="0.5"/></geometry></collision>
    <visual name="box_037"><origin xyz="7.016334 5.76187 0.25" rpy="0 0 0"/><geometry><box size="0.572044 0.320828 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_037"><origin xyz="7.016334 5.76187 0.25" rpy="0 0 0"/><geometry><box size="0.572044 0.320828 0.5"/></geometry></collision>
    <visual name="cylinder_038"><origin xyz="3.221508 8.702844 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.259189" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_038"><origin xyz="3.221508 8.702844 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.259189" length="0.5"/></geometry></collision>
    <visual name="cylinder_039"><origin xyz="9.184215 6.662071 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.229808" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_039"><origin xyz="9.184215 6.662071 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.229808" length="0.5"/></geometry></collision>
    <visual name="cylinder_040"><origin xyz="8.389021 7.897284 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.177966" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_040"><origin xyz="8.389021 7.897284 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.177966" length="0.5"/></geometry></collision>
    <visual name="box_041"><origin xyz="7.024337 3.207614 0.25" rpy="0 0 0"/><geometry><box size="0.477563 0.682918 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_041"><origin xyz="7.024337 3.207614 0.25" rpy="0 0 0"/><geometry><box size="0.477563 0.682918 0.5"/></geometry></collision>
  </link>
</robot>
