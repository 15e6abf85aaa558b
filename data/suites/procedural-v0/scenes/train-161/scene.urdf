<?xml version="1.0"?>
<!-- scenebench scene train-161 (clutter-v0, seed 161, hash 2a53305c90526ad1) -->
<robot name="scene_train-161">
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
    <visual name="cylinder_004"><origin xyz="4.692374 7.18809 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.215287" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_004"><origin xyz="4.692374 7.18809 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.215287" length="0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="5.857901 1.796523 0.25" rpy="0 0 1.444539"/><geometry><box size="0.676999 0.968625 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="5.857901 1.796523 0.25" rpy="0 0 1.444539"/><geometry><box size="0.676999 0.968625 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="8.478294 4.429997 0.25" rpy="0 0 0"/><geometry><box size="0.716667 0.963185 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="8.478294 4.429997 0.25" rpy="0 0 0"/><geometry><box size="0.716667 0.963185 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="6.175156 3.869319 0.25" rpy="0 0 1.912886"/><geometry><box size="0.610001 0.557021 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="6.175156 3.869319 0.25" rpy="0 0 1.912886"/><geometry><box size="0.610001 0.557021 0.5"/></geometry></collision>
    <visual name="cylinder_008"><origin xyz="3.877601 3.784698 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.331794" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_008"><origin xyz="3.877601 3.784698 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.331794" length="0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="7.331181 6.155758 0.25" rpy="0 0 0"/><geometry><box size="0.481089 0.439919 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="7.331181 6.155758 0.25" rpy="0 0 0"/><geometry><box size="0.481089 0.439919 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="3.47415 4.979868 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.25796" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="3.47415 4.979868 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.25796" length="0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="2.813902 6.852245 0.25" rpy="0 0 0"/><geometry><box size="0.891392 0.611401 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="2.813902 6.852245 0.25" rpy="0 0 0"/><geometry><box size="0.891392 0.611401 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="7.964005 2.731325 0.25" rpy="0 0 0"/><geometry><box size="0.918013 0.563722 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="7.964005 2.731325 0.25" rpy="0 0 0"/><geometry><box size="0.918013 0.563722 0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="5.521024 8.494323 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.242355" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="5.521024 8.494323 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.242355" length="0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="5.983635 2.727196 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.198155" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="5.983635 2.727196 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.198155" length="0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="3.982898 8.113103 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.156115" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="3.982898 8.113103 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.156115" length="0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="7.627448 7.650951 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.35025" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="7.627448 7.650951 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.35025" length="0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="1.869005 2.479554 0.25" rpy="0 0 0"/><geometry><box size="0.979208 0.324213 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="1.869005 2.479554 0.25" rpy="0 0 0"/><geometry><box size="0.979208 0.324213 0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="1.062562 5.826534 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.218008" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="1.062562 5.826534 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.218008" length="0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="7.012208 1.582314 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.170774" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="7.012208 1.582314 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.170774" length="0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="2.64029 3.706885 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.208535" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="2.64029 3.706885 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.208535" length="0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="9.194356 1.52027 0.25" rpy="0 0 0"/><geometry><box size="0.510224 0.842372 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="9.194356 1.52027 0.25" rpy="0 0 0"/><geometry><box size="0.510224 0.842372 0.5"/></geometry></collision>
    <visual name="cylinder_022"><origin xyz="1.202659 7.436835 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.163065" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_022"><origin xyz="1.202659 7.436835 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.163065" length="0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="5.698127 5.524531 0.25" rpy="0 0 0"/><geometry><box size="0.778558 0.585208 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="5.698127 5.524531 0.25" rpy="0 0 0"/><geometry><box size="0.778558 0.585208 0.5"/></geometry></collision>
    <visual name="cylinder_024"><origin xyz="8.55553 5.882772 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.174565" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_024"><origin xyz="8.55553 5.882772 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.174565" length="0.5"/></geometry></collision>
    <visual name="cylinder_025"><origin xyz="5.548926 7.400653 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.259515" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_025"><origin xyz="5.548926 7.400653 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.259515" length="0.5"/></geometry></collision>
    <visual name="box_026"><origin xyz="2.232675 8.437146 0.25" rpy="0 0 0"/><geometry><box size="0.495313 0.826623 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_026"><origin xyz="2.232675 8.437146 0.25" rpy="0 0 0"/><geometry><box size="0.495313 0.826623 0.5"/></geometry></collision>
    <visual name="box_027"><origin xyz="8.605058 8.643148 0.25" rpy="0 0 0"/><geometry><box size="0.747328 0.828133 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_027"><origin xyz="8.605058 8.643148 0.25" rpy="0 0 0"/><geometry><box size="0.747328 0.828133 0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="1.110615 4.661704 0.25" rpy="0 0 2.571856"/><geometry><box size="0.920385 0.652758 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="1.110615 4.661704 0.25" rpy="0 0 2.571856"/><geometry><box size="0.920385 0.652758 0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="3.28557 2.371726 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.28195" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="3.28557 2.371726 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.28195" length="0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="4.425489 0.776299 0.25" rpy="0 0 0"/><geometry><box size="0.745179 0.543147 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="4.425489 0.776299 0.25" rpy="0 0 0"/><geometry><box size="0.745179 0.543147 0.5"/></geometry></collision>
    <visual name="cylinder_031"><origin xyz="0.996368 8.37738 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.331258" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_031"><origin xyz="0.996368 8.37738 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.331258" length="0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="9.331376 3.030791 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.166173" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="9.331376 3.030791 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.166173" length="0.5"/></geometry></collision>
    <visual name="box_033"><origin xyz="6.075592 6.515323 0.25" rpy="0 0 0"/><geometry><box size="0.348566 0.50828 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_033"><origin xyz="6.075592 6.515323 0.25" rpy="0 0 0"/><geometry><box size="0.348566 0.50828 0.5"/></geometry></collision>
    <visual name="cylinder_034"><origin xyz="7.303891 4.02323 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.353298" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_034"><origin xyz="7.303891 4.02323 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.353298" length="0.5"/></geometry></collision>
    <visual name="cylinder_035"><origin xyz="1.388834 3.55894 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.167712" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_035"><origin xyz="1.388834 3.55894 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.167712" length="0.5"/></geometry></collision>
    <visual name="cylinder_036"><origin xyz="3.112783 1.102688 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.384851" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_036"><origin xyz="3.112783 1.102688 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.384851" length="0.5"/></geometry></collision>
    <visual name="cylinder_037"><origin xyz="4.641865 9.084048 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.360341" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_037"><origin xyz="4.641865 9.084048 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.360341" length="0.5"/></geometry></collision>
    <visual name="box_038"><origin xyz="5.156719 3.278117 0.25" rpy="0 0 0"/><geometry><box size="0.320696 0.615851 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_038"><origin xyz="5.156719 3.278117 0.25" rpy="0 0 0"/><geometry><box size="0.320696 0.615851 0.5"/></geometry></collision>
    <visual name="cylinder_039"><origin xyz="1.9966 1.37194 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18749" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_039"><origin xyz="1.9966 1.37194 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18749" length="0.5"/></geometry></collision>
    <visual name="box_040"><origin xyz="6.794832 2.926095 0.25" rpy="0 0 0"/><geometry><box size="0.397187 0.493911 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_040"><origin xyz="6.794832 2.926095 0.25" rpy="0 0 0"/><geometry><box size="0.397187 0.493911 0.5"/></geometry></collision>
    <visual name="cylinder_041"><origin xyz="3.081626 9.189008 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.196815" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_041"><origin xyz="3.081626 9.189008 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.196815" length="0.5"/></geometry></collision>
    <visual name="box_042"><origin xyz="3.041106 5.994263 0.25" rpy="0 0 0"/><geometry><box size="0.773998 0.301639 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_042"><origin xyz="3.041106 5.994263 0.25" rpy="0 0 0"/><geometry><box size="0.773998 0.301639 0.5"/></geometry></collision>
    <visual name="box_043"><origin xyz="3.834714 7.166564 0.25" rpy="0 0 0"/><geometry><box size="0.332774 0.529091 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_043"><origin xyz="3.834714 7.166564 0.25" rpy="0 0 0"/><geometry><box size="0.332774 0.529091 0.5"/></geometry></collision>
  </link>
</robot>
