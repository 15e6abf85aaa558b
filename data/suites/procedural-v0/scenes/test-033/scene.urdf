<?xml version="1.0"?>
<!-- scenebench scene test-033 (clutter-v0, seed 20033, hash 12114cf4cc80648d) -->
<robot name="scene_test-033">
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
    <visual name="cylinder_004"><origin xyz="6.22547 2.787837 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.392966" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_004"><origin xyz="6.22547 2.787837 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.392966" length="0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.106337 8.07649 0.25" rpy="0 0 1.260417"/><geometry><box size="0.914835 0.49019 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.106337 8.07649 0.25" rpy="0 0 1.260417"/><geometry><box size="0.914835 0.49019 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="4.289865 3.690917 0.25" rpy="0 0 0"/><geometry><box size="0.755128 0.942023 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="4.289865 3.690917 0.25" rpy="0 0 0"/><geometry><box size="0.755128 0.942023 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="1.645124 1.847662 0.25" rpy="0 0 0"/><geometry><box size="0.728293 0.695636 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="1.645124 1.847662 0.25" rpy="0 0 0"/><geometry><box size="0.728293 0.695636 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="2.693243 8.934439 0.25" rpy="0 0 0"/><geometry><box size="0.698799 0.574227 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="2.693243 8.934439 0.25" rpy="0 0 0"/><geometry><box size="0.698799 0.574227 0.5"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="7.618332 8.080251 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.197302" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="7.618332 8.080251 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.197302" length="0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="4.712615 7.348785 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.158753" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="4.712615 7.348785 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.158753" length="0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="8.887277 5.809553 0.25" rpy="0 0 0"/><geometry><box size="0.764894 0.353255 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="8.887277 5.809553 0.25" rpy="0 0 0"/><geometry><box size="0.764894 0.353255 0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="7.23589 3.953571 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.305408" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="7.23589 3.953571 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.305408" length="0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="4.143509 6.372047 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.304689" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="4.143509 6.372047 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.304689" length="0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="1.905583 6.529889 0.25" rpy="0 0 0"/><geometry><box size="0.687172 0.66947 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="1.905583 6.529889 0.25" rpy="0 0 0"/><geometry><box size="0.687172 0.66947 0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="3.689978 1.54144 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.264726" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="3.689978 1.54144 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.264726" length="0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="8.435477 1.304301 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.393736" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="8.435477 1.304301 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.393736" length="0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="3.710869 5.355996 0.25" rpy="0 0 1.0387"/><geometry><box size="0.547119 0.676786 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="3.710869 5.355996 0.25" rpy="0 0 1.0387"/><geometry><box size="0.547119 0.676786 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="4.020161 7.878266 0.25" rpy="0 0 0.796765"/><geometry><box size="0.39322 0.301833 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="4.020161 7.878266 0.25" rpy="0 0 0.796765"/><geometry><box size="0.39322 0.301833 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="8.601121 4.794975 0.25" rpy="0 0 0"/><geometry><box size="0.459799 0.43017 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="8.601121 4.794975 0.25" rpy="0 0 0"/><geometry><box size="0.459799 0.43017 0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="5.873131 1.521198 0.25" rpy="0 0 0"/><geometry><box size="0.801618 0.528066 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="5.873131 1.521198 0.25" rpy="0 0 0"/><geometry><box size="0.801618 0.528066 0.5"/></geometry></collision>
    <visual name="cylinder_021"><origin xyz="7.112554 7.142427 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.289997" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_021"><origin xyz="7.112554 7.142427 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.289997" length="0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="8.870916 3.139799 0.25" rpy="0 0 0"/><geometry><box size="0.70255 0.737584 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="8.870916 3.139799 0.25" rpy="0 0 0"/><geometry><box size="0.70255 0.737584 0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="5.384939 4.826703 0.25" rpy="0 0 0"/><geometry><box size="0.470292 0.79723 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="5.384939 4.826703 0.25" rpy="0 0 0"/><geometry><box size="0.470292 0.79723 0.5"/></geometry></collision>
    <visual name="cylinder_024"><origin xyz="2.352277 0.824767 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.219242" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_024"><origin xyz="2.352277 0.824767 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.219242" length="0.5"/></geometry></collision>
    <visual name="cylinder_025"><origin xyz="7.22722 6.103031 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.175679" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_025"><origin xyz="7.22722 6.103031 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.175679" length="0.5"/></geometry></collision>
    <visual name="box_026"><origin xyz="6.144773 7.062861 0.25" rpy="0 0 0"/><geometry><box size="0.33668 0.689927 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_026"><origin xyz="6.144773 7.062861 0.25" rpy="0 0 0"/><geometry><box size="0.33668 0.689927 0.5"/></geometry></collision>
    <visual name="cylinder_027"><origin xyz="5.069631 8.554364 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.369893" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_027"><origin xyz="5.069631 8.554364 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.369893" length="0.5"/></geometry></collision>
    <visual name="cylinder_028"><origin xyz="7.700761 9.024128 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.189209" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_028"><origin xyz="7.700761 9.024128 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.189209" length="0.5"/></geometry></collision>
    <visual name="box_029"><origin xyz="8.575911 7.917821 0.25" rpy="0 0 1.425347"/><geometry><box size="0.66161 0.506567 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_029"><origin xyz="8.575911 7.917821 0.25" rpy="0 0 1.425347"/><geometry><box size="0.66161 0.506567 0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="4.464368 0.821008 0.25" rpy="0 0 0"/><geometry><box size="0.305155 0.319969 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="4.464368 0.821008 0.25" rpy="0 0 0"/><geometry><box size="0.305155 0.319969 0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="1.390354 3.412989 0.25" rpy="0 0 0"/><geometry><box size="0.502738 0.606193 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="1.390354 3.412989 0.25" rpy="0 0 0"/><geometry><box size="0.502738 0.606193 0.5"/></geometry></collision>
    <visual name="box_032"><origin xyz="1.677514 5.118534 0.25" rpy="0 0 0"/><geometry><box size="0.797114 0.513369 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_032"><origin xyz="1.677514 5.118534 0.25" rpy="0 0 0"/><geometry><box size="0.797114 0.513369 0.5"/></geometry></collision>
    <visual name="cylinder_033"><origin xyz="2.544133 3.030079 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.288606" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_033"><origin xyz="2.544133 3.030079 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.288606" length="0.5"/></geometry></collision>
    <visual name="cylinder_034"><origin xyz="4.793796 2.322131 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.291456" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_034"><origin xyz="4.793796 2.322131 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.291456" length="0.5"/></geometry></collision>
  </link>
</robot>
