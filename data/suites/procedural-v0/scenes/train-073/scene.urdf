<?xml version="1.0"?>
<!-- scenebench scene train-073 (clutter-v0, seed 73, hash 0b1f0e8cbff3b405) -->
<robot name="scene_train-073">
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
    <visual name="cylinder_004"><origin xyz="4.927835 3.073002 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.396289" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_004"><origin xyz="4.927835 3.073002 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.396289" length="0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.115729 4.538504 0.25" rpy="0 0 0.561091"/><geometry><box size="0.840569 0.52722 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.115729 4.538504 0.25" rpy="0 0 0.561091"/><geometry><box size="0.840569 0.52722 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="7.999106 1.225646 0.25" rpy="0 0 0.473405"/><geometry><box size="0.351918 0.77359 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="7.999106 1.225646 0.25" rpy="0 0 0.473405"/><geometry><box size="0.351918 0.77359 0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="2.525122 6.598595 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.352975" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="2.525122 6.598595 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.352975" length="0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="6.00882 4.420981 0.25" rpy="0 0 1.647494"/><geometry><box size="0.579566 0.922439 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="6.00882 4.420981 0.25" rpy="0 0 1.647494"/><geometry><box size="0.579566 0.922439 0.5"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="6.349624 8.635327 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.25049" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="6.349624 8.635327 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.25049" length="0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="8.429733 5.885595 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.206722" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="8.429733 5.885595 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.206722" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="3.443041 3.049307 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.278815" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="3.443041 3.049307 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.278815" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="8.34898 7.955182 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.181078" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="8.34898 7.955182 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.181078" length="0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="2.765997 8.53851 0.25" rpy="0 0 2.495637"/><geometry><box size="0.930055 0.45332 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="2.765997 8.53851 0.25" rpy="0 0 2.495637"/><geometry><box size="0.930055 0.45332 0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="1.710265 1.528849 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.24356" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="1.710265 1.528849 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.24356" length="0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="4.360895 5.240029 0.25" rpy="0 0 0"/><geometry><box size="0.331561 0.514618 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="4.360895 5.240029 0.25" rpy="0 0 0"/><geometry><box size="0.331561 0.514618 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="8.038 6.887024 0.25" rpy="0 0 0"/><geometry><box size="0.810255 0.453335 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="8.038 6.887024 0.25" rpy="0 0 0"/><geometry><box size="0.810255 0.453335 0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="3.801243 1.141493 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.30092" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="3.801243 1.141493 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.30092" length="0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="2.54165 4.792846 0.25" rpy="0 0 1.515338"/><geometry><box size="0.443274 0.452807 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="2.54165 4.792846 0.25" rpy="0 0 1.515338"/><geometry><box size="0.443274 0.452807 0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="1.91165 3.812738 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.152945" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="1.91165 3.812738 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.152945" length="0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="1.157962 7.313626 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.271145" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="1.157962 7.313626 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.271145" length="0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="8.778783 9.030371 0.25" rpy="0 0 0"/><geometry><box size="0.736596 0.585418 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="8.778783 9.030371 0.25" rpy="0 0 0"/><geometry><box size="0.736596 0.585418 0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="1.108563 2.886479 0.25" rpy="0 0 0"/><geometry><box size="0.520409 0.602201 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="1.108563 2.886479 0.25" rpy="0 0 0"/><geometry><box size="0.520409 0.602201 0.5"/></geometry></collision>
    <visual name="cylinder_023"><origin xyz="9.087981 3.060136 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.260086" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_023"><origin xyz="9.087981 3.060136 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.260086" length="0.5"/></geometry></collision>
    <visual name="box_024"><origin xyz="5.301645 7.158143 0.25" rpy="0 0 0"/><geometry><box size="0.411031 0.58695 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_024"><origin xyz="5.301645 7.158143 0.25" rpy="0 0 0"/><geometry><box size="0.411031 0.58695 0.5"/></geometry></collision>
  </link>
</robot>
