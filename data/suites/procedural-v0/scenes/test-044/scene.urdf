<?xml version="1.0"?>
<!-- scenebench scene test-044 (corridors-v0, seed 20044, hash c32401009f521d26) -->
<robot name="scene_test-044">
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
    <visual name="box_004"><origin xyz="1.609779 0.950113 0.25" rpy="0 0 0"/><geometry><box size="2.006237 0.772324 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.609779 0.950113 0.25" rpy="0 0 0"/><geometry><box size="2.006237 0.772324 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.609779 2.892658 0.25" rpy="0 0 0"/><geometry><box size="2.006237 2.083485 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.609779 2.892658 0.25" rpy="0 0 0"/><geometry><box size="2.006237 2.083485 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.609779 5.919006 0.25" rpy="0 0 0"/><geometry><box size="2.006237 2.917922 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.609779 5.919006 0.25" rpy="0 0 0"/><geometry><box size="2.006237 2.917922 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="1.609779 8.599531 0.25" rpy="0 0 0"/><geometry><box size="2.006237 1.534232 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="1.609779 8.599531 0.25" rpy="0 0 0"/><geometry><box size="2.006237 1.534232 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.119509 1.713257 0.25" rpy="0 0 0"/><geometry><box size="2.06708 2.158964 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.119509 1.713257 0.25" rpy="0 0 0"/><geometry><box size="2.06708 2.158964 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="4.119509 4.197712 0.25" rpy="0 0 0"/><geometry><box size="2.06708 1.789795 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="4.119509 4.197712 0.25" rpy="0 0 0"/><geometry><box size="2.06708 1.789795 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="4.119509 6.641151 0.25" rpy="0 0 0"/><geometry><box size="2.06708 2.134786 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="4.119509 6.641151 0.25" rpy="0 0 0"/><geometry><box size="2.06708 2.134786 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="4.119509 8.80572 0.25" rpy="0 0 0"/><geometry><box size="2.06708 1.214202 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="4.119509 8.80572 0.25" rpy="0 0 0"/><geometry><box size="2.06708 1.214202 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="6.328767 1.635724 0.25" rpy="0 0 0"/><geometry><box size="1.279196 2.125043 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="6.328767 1.635724 0.25" rpy="0 0 0"/><geometry><box size="1.279196 2.125043 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="6.328767 3.72774 0.25" rpy="0 0 0"/><geometry><box size="1.279196 0.982117 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="6.328767 3.72774 0.25" rpy="0 0 0"/><geometry><box size="1.279196 0.982117 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="6.328767 5.559848 0.25" rpy="0 0 0"/><geometry><box size="1.279196 1.723137 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="6.328767 5.559848 0.25" rpy="0 0 0"/><geometry><box size="1.279196 1.723137 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="8.457716 3.143529 0.25" rpy="0 0 0"/><geometry><box size="1.912879 1.337005 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="8.457716 3.143529 0.25" rpy="0 0 0"/><geometry><box size="1.912879 1.337005 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="8.457716 5.776189 0.25" rpy="0 0 0"/><geometry><box size="1.912879 2.872594 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="8.457716 5.776189 0.25" rpy="0 0 0"/><geometry><box size="1.912879 2.872594 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="8.457716 8.551462 0.25" rpy="0 0 0"/><geometry><box size="1.912879 1.707633 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="8.457716 8.551462 0.25" rpy="0 0 0"/><geometry><box size="1.912879 1.707633 0.5"/></geometry></collision>
  </link>
</robot>
