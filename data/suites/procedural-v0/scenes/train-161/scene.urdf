<?xml version="1.0"?>
<!-- scenebench scene train-161 (clutter-v0, seed 161, hash f0ce0661f55e8b6c) -->
<robot name="scene_train-161">
  <material name="wall"><color rgba="0.55 0.55 0.6 1"/></material>
  <material name="box"><color rgba="0.8 0.55 0.3 1"/></material>
  <material name="cylinder"><color rgba="0.3 0.55 0.8 1"/></material>
  <material name="post"><color rgba="0.85 0.2 0.2 1"/></material>
  <material name="polygon"><color rgba="0.4 0.7 0.4 1"/></material>
  <link name="obstacles" concave="yes">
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
    <visual name="cylinder_014"><origin xyz="3.982898 8.113103 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.156115" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="3.982898 8.113103 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.156115" length="0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="7.627448 7.650951 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.35025" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="7.627448 7.650951 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.35025" length="0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="1.869005 2.479554 0.25" rpy="0 0 0"/><geometry><box size="0.979208 0.324213 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="1.869005 2.479554 0.25" rpy="0 0 0"/><geometry><box size="0.979208 0.324213 0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="1.062562 5.826534 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.218008" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="1.062562 5.826534 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.218008" length="0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="7.012208 1.582314 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.170774" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="7.012208 1.582314 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.170774" length="0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="2.64029 3.706885 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.208535" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="2.64029 3.706885 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.208535" length="0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="1.202659 7.436835 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.163065" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="1.202659 7.436835 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.163065" length="0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="5.698127 5.524531 0.25" rpy="0 0 0"/><geometry><box size="0.778558 0.585208 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="5.698127 5.524531 0.25" rpy="0 0 0"/><geometry><box size="0.778558 0.585208 0.5"/></geometry></collision>
    <visual name="cylinder_022"><origin xyz="8.55553 5.882772 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.174565" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_022"><origin xyz="8.55553 5.882772 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.174565" length="0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="2.232675 8.437146 0.25" rpy="0 0 0"/><geometry><box size="0.495313 0.826623 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="2.232675 8.437146 0.25" rpy="0 0 0"/><geometry><box size="0.495313 0.826623 0.5"/></geometry></collision>
    <visual name="cylinder_024"><origin xyz="8.276949 1.452023 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.39324" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_024"><origin xyz="8.276949 1.452023 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.39324" length="0.5"/></geometry></collision>
    <visual name="cylinder_025"><origin xyz="3.28557 2.371726 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.28195" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_025"><origin xyz="3.28557 2.371726 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.28195" length="0.5"/></geometry></collision>
    <visual name="cylinder_026"><origin xyz="6.412904 7.412095 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.303328" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_026"><origin xyz="6.412904 7.412095 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.303328" length="0.5"/></geometry></collision>
    <visual name="cylinder_027"><origin xyz="1.717009 4.297146 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.257482" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_027"><origin xyz="1.717009 4.297146 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.257482" length="0.5"/></geometry></collision>
    <visual name="cylinder_028"><origin xyz="0.941478 8.588882 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.276866" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_028"><origin xyz="0.941478 8.588882 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.276866" length="0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="3.112783 1.102688 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.384851" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="3.112783 1.102688 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.384851" length="0.5"/></geometry></collision>
    <visual name="cylinder_030"><origin xyz="4.427534 1.261518 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.329139" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_030"><origin xyz="4.427534 1.261518 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.329139" length="0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="5.156719 3.278117 0.25" rpy="0 0 0"/><geometry><box size="0.320696 0.615851 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="5.156719 3.278117 0.25" rpy="0 0 0"/><geometry><box size="0.320696 0.615851 0.5"/></geometry></collision>
    <visual name="cylinder_032"><origin xyz="1.9966 1.37194 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18749" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_032"><origin xyz="1.9966 1.37194 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.18749" length="0.5"/></geometry></collision>
    <visual name="box_033"><origin xyz="9.134988 9.060854 0.25" rpy="0 0 1.111059"/><geometry><box size="0.315902 0.321454 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_033"><origin xyz="9.134988 9.060854 0.25" rpy="0 0 1.111059"/><geometry><box size="0.315902 0.321454 0.5"/></geometry></collision>
    <visual name="cylinder_034"><origin xyz="0.890353 4.900758 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.183504" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_034"><origin xyz="0.890353 4.900758 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.183504" length="0.5"/></geometry></collision>
  </link>
</robot>
