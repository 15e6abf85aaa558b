<?xml version="1.0"?>
<!-- scenebench scene train-153 (clutter-v0, seed 153, hash 561663cd46b363d3) -->
<robot name="scene_train-153">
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
    <visual name="cylinder_004"><origin xyz="8.35613 3.849431 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.371071" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_004"><origin xyz="8.35613 3.849431 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.371071" length="0.5"/></geometry></collision>
    <visual name="cylinder_005"><origin xyz="8.547276 8.886342 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.29688" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_005"><origin xyz="8.547276 8.886342 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.29688" length="0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="4.027556 7.806699 0.25" rpy="0 0 0"/><geometry><box size="0.719495 0.758652 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="4.027556 7.806699 0.25" rpy="0 0 0"/><geometry><box size="0.719495 0.758652 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="7.276239 1.190973 0.25" rpy="0 0 0"/><geometry><box size="0.335112 0.897702 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="7.276239 1.190973 0.25" rpy="0 0 0"/><geometry><box size="0.335112 0.897702 0.5"/></geometry></collision>
    <visual name="cylinder_008"><origin xyz="4.62079 5.791756 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.195384" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_008"><origin xyz="4.62079 5.791756 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.195384" length="0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="4.109425 2.032716 0.25" rpy="0 0 0.312379"/><geometry><box size="0.952668 0.365439 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="4.109425 2.032716 0.25" rpy="0 0 0.312379"/><geometry><box size="0.952668 0.365439 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="6.579559 6.341163 0.25" rpy="0 0 0"/><geometry><box size="0.809086 0.870257 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="6.579559 6.341163 0.25" rpy="0 0 0"/><geometry><box size="0.809086 0.870257 0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="7.558234 8.080202 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.312966" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="7.558234 8.080202 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.312966" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="4.76152 3.885455 0.25" rpy="0 0 1.169659"/><geometry><box size="0.427875 0.483703 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="4.76152 3.885455 0.25" rpy="0 0 1.169659"/><geometry><box size="0.427875 0.483703 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="7.165776 4.82602 0.25" rpy="0 0 0"/><geometry><box size="0.91909 0.755098 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="7.165776 4.82602 0.25" rpy="0 0 0"/><geometry><box size="0.91909 0.755098 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="1.607724 7.949432 0.25" rpy="0 0 0"/><geometry><box size="0.649154 0.359909 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="1.607724 7.949432 0.25" rpy="0 0 0"/><geometry><box size="0.649154 0.359909 0.5"/></geometry></collision>
    <visual name="cylinder_015"><origin xyz="1.668704 3.126394 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.237124" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_015"><origin xyz="1.668704 3.126394 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.237124" length="0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="3.640558 5.046904 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.388374" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="3.640558 5.046904 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.388374" length="0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="3.396614 6.484978 0.25" rpy="0 0 0"/><geometry><box size="0.948336 0.737495 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="3.396614 6.484978 0.25" rpy="0 0 0"/><geometry><box size="0.948336 0.737495 0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="3.473274 3.541416 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.270806" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="3.473274 3.541416 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.270806" length="0.5"/></geometry></collision>
    <visual name="cylinder_019"><origin xyz="1.31639 5.345473 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.361513" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_019"><origin xyz="1.31639 5.345473 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.361513" length="0.5"/></geometry></collision>
    <visual name="cylinder_020"><origin xyz="2.820087 0.923768 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.249573" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_020"><origin xyz="2.820087 0.923768 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.249573" length="0.5"/></geometry></collision>
    <visual name="cylinder_021"><origin xyz="6.4136 8.774185 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.371422" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_021"><origin xyz="6.4136 8.774185 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.371422" length="0.5"/></geometry></collision>
    <visual name="cylinder_022"><origin xyz="4.392721 3.016686 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.172805" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_022"><origin xyz="4.392721 3.016686 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.172805" length="0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="8.565637 6.326772 0.25" rpy="0 0 0"/><geometry><box size="0.86648 0.387999 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="8.565637 6.326772 0.25" rpy="0 0 0"/><geometry><box size="0.86648 0.387999 0.5"/></geometry></collision>
    <visual name="box_024"><origin xyz="8.653711 1.039384 0.25" rpy="0 0 0"/><geometry><box size="0.920497 0.59131 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_024"><origin xyz="8.653711 1.039384 0.25" rpy="0 0 0"/><geometry><box size="0.920497 0.59131 0.5"/></geometry></collision>
    <visual name="cylinder_025"><origin xyz="2.055964 8.932305 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.287717" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_025"><origin xyz="2.055964 8.932305 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.287717" length="0.5"/></geometry></collision>
    <visual name="cylinder_026"><origin xyz="2.569949 4.386277 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.292564" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_026"><origin xyz="2.569949 4.386277 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.292564" length="0.5"/></geometry></collision>
    <visual name="cylinder_027"><origin xyz="7.154982 2.443948 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.164455" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_027"><origin xyz="7.154982 2.443948 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.164455" length="0.5"/></geometry></collision>
    <visual name="box_028"><origin xyz="5.716699 1.970577 0.25" rpy="0 0 0"/><geometry><box size="0.64588 0.976047 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_028"><origin xyz="5.716699 1.970577 0.25" rpy="0 0 0"/><geometry><box size="0.64588 0.976047 0.5"/></geometry></collision>
    <visual name="cylinder_029"><origin xyz="5.765222 3.439847 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.19578" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_029"><origin xyz="5.765222 3.439847 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.19578" length="0.5"/></geometry></collision>
    <visual name="box_030"><origin xyz="1.34953 1.847581 0.25" rpy="0 0 0"/><geometry><box size="0.451121 0.803423 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_030"><origin xyz="1.34953 1.847581 0.25" rpy="0 0 0"/><geometry><box size="0.451121 0.803423 0.5"/></geometry></collision>
    <visual name="box_031"><origin xyz="2.186422 6.560713 0.25" rpy="0 0 0"/><geometry><box size="0.439512 0.714518 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_031"><origin xyz="2.186422 6.560713 0.25" rpy="0 0 0"/><geometry><box size="0.439512 0.714518 0.5"/></geometry></collision>
  </link>
</robot>
