<?xml version="1.0"?>
<!-- scenebench scene train-020 (corridors-v0, seed 20, hash 20b896b7764abec1) -->
<robot name="scene_train-020">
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
    <visual name="box_004"><origin xyz="1.282994 1.229779 0.25" rpy="0 0 0"/><geometry><box size="1.409973 1.344889 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.282994 1.229779 0.25" rpy="0 0 0"/><geometry><box size="1.409973 1.344889 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.282994 2.723454 0.25" rpy="0 0 0"/><geometry><box size="1.409973 0.731945 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.282994 2.723454 0.25" rpy="0 0 0"/><geometry><box size="1.409973 0.731945 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.282994 4.042449 0.25" rpy="0 0 0"/><geometry><box size="1.409973 0.84455 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.282994 4.042449 0.25" rpy="0 0 0"/><geometry><box size="1.409973 0.84455 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="3.036333 2.121473 0.25" rpy="0 0 0"/><geometry><box size="1.104476 3.113993 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="3.036333 2.121473 0.25" rpy="0 0 0"/><geometry><box size="1.104476 3.113993 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="3.036333 4.664559 0.25" rpy="0 0 0"/><geometry><box size="1.104476 0.996465 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="3.036333 4.664559 0.25" rpy="0 0 0"/><geometry><box size="1.104476 0.996465 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="3.036333 5.755744 0.25" rpy="0 0 0"/><geometry><box size="1.104476 0.23406 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="3.036333 5.755744 0.25" rpy="0 0 0"/><geometry><box size="1.104476 0.23406 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="3.036333 7.882469 0.25" rpy="0 0 0"/><geometry><box size="1.104476 2.99615 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="3.036333 7.882469 0.25" rpy="0 0 0"/><geometry><box size="1.104476 2.99615 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="5.494762 1.430778 0.25" rpy="0 0 0"/><geometry><box size="2.888037 1.742481 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="5.494762 1.430778 0.25" rpy="0 0 0"/><geometry><box size="2.888037 1.742481 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="5.494762 3.886217 0.25" rpy="0 0 0"/><geometry><box size="2.888037 2.071573 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="5.494762 3.886217 0.25" rpy="0 0 0"/><geometry><box size="2.888037 2.071573 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="5.494762 6.869658 0.25" rpy="0 0 0"/><geometry><box size="2.888037 2.937325 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="5.494762 6.869658 0.25" rpy="0 0 0"/><geometry><box size="2.888037 2.937325 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="5.494762 9.126284 0.25" rpy="0 0 0"/><geometry><box size="2.888037 0.58665 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="5.494762 9.126284 0.25" rpy="0 0 0"/><geometry><box size="2.888037 0.58665 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="8.425062 1.336425 0.25" rpy="0 0 0"/><geometry><box size="1.968042 1.450769 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="8.425062 1.336425 0.25" rpy="0 0 0"/><geometry><box size="1.968042 1.450769 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="8.425062 3.812727 0.25" rpy="0 0 0"/><geometry><box size="1.968042 2.545887 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="8.425062 3.812727 0.25" rpy="0 0 0"/><geometry><box size="1.968042 2.545887 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="8.425062 6.903349 0.25" rpy="0 0 0"/><geometry><box size="1.968042 2.704398 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="8.425062 6.903349 0.25" rpy="0 0 0"/><geometry><box size="1.968042 2.704398 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="8.425062 9.092556 0.25" rpy="0 0 0"/><geometry><box size="1.968042 0.680946 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="8.425062 9.092556 0.25" rpy="0 0 0"/><geometry><box size="1.968042 0.680946 0.5"/></geometry></collision>
  </link>
</robot>
