<?xml version="1.0"?>
<!-- scenebench scene train-164 (corridors-v0, seed 164, hash 30471e65d5bdbc40) -->
<robot name="scene_train-164">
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
    <visual name="box_004"><origin xyz="1.376245 1.880216 0.25" rpy="0 0 0"/><geometry><box size="1.637881 2.489253 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.376245 1.880216 0.25" rpy="0 0 0"/><geometry><box size="1.637881 2.489253 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.376245 4.5112 0.25" rpy="0 0 0"/><geometry><box size="1.637881 1.740935 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.376245 4.5112 0.25" rpy="0 0 0"/><geometry><box size="1.637881 1.740935 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.376245 6.663426 0.25" rpy="0 0 0"/><geometry><box size="1.637881 1.511332 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.376245 6.663426 0.25" rpy="0 0 0"/><geometry><box size="1.637881 1.511332 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="3.960384 1.447111 0.25" rpy="0 0 0"/><geometry><box size="2.559296 1.703383 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="3.960384 1.447111 0.25" rpy="0 0 0"/><geometry><box size="2.559296 1.703383 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="3.960384 3.552396 0.25" rpy="0 0 0"/><geometry><box size="2.559296 1.499895 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="3.960384 3.552396 0.25" rpy="0 0 0"/><geometry><box size="2.559296 1.499895 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="3.960384 5.318371 0.25" rpy="0 0 0"/><geometry><box size="2.559296 0.9947 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="3.960384 5.318371 0.25" rpy="0 0 0"/><geometry><box size="2.559296 0.9947 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="3.960384 7.86741 0.25" rpy="0 0 0"/><geometry><box size="2.559296 3.115797 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="3.960384 7.86741 0.25" rpy="0 0 0"/><geometry><box size="2.559296 3.115797 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="6.640602 1.727504 0.25" rpy="0 0 0"/><geometry><box size="1.827835 2.295966 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="6.640602 1.727504 0.25" rpy="0 0 0"/><geometry><box size="1.827835 2.295966 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="6.640602 4.092533 0.25" rpy="0 0 0"/><geometry><box size="1.827835 1.351811 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="6.640602 4.092533 0.25" rpy="0 0 0"/><geometry><box size="1.827835 1.351811 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="6.640602 6.70434 0.25" rpy="0 0 0"/><geometry><box size="1.827835 2.823725 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="6.640602 6.70434 0.25" rpy="0 0 0"/><geometry><box size="1.827835 2.823725 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="8.726597 0.917812 0.25" rpy="0 0 0"/><geometry><box size="1.411947 0.581441 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="8.726597 0.917812 0.25" rpy="0 0 0"/><geometry><box size="1.411947 0.581441 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="8.726597 5.388824 0.25" rpy="0 0 0"/><geometry><box size="1.411947 1.803369 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="8.726597 5.388824 0.25" rpy="0 0 0"/><geometry><box size="1.411947 1.803369 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="8.726597 8.1012 0.25" rpy="0 0 0"/><geometry><box size="1.411947 2.612259 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="8.726597 8.1012 0.25" rpy="0 0 0"/><geometry><box size="1.411947 2.612259 0.5"/></geometry></collision>
  </link>
</robot>
