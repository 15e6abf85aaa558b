<?xml version="1.0"?>
<!-- scenebench scene dev-016 (open-v0, seed 10016, hash 8b742787e28c34b1) -->
<robot name="scene_dev-016">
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
    <visual name="box_004"><origin xyz="3.458783 2.794715 0.25" rpy="0 0 0.752685"/><geometry><box size="0.378209 0.576105 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="3.458783 2.794715 0.25" rpy="0 0 0.752685"/><geometry><box size="0.378209 0.576105 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="3.244164 7.843421 0.25" rpy="0 0 1.418959"/><geometry><box size="0.590068 0.450723 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="3.244164 7.843421 0.25" rpy="0 0 1.418959"/><geometry><box size="0.590068 0.450723 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="5.108776 1.660419 0.25" rpy="0 0 0.119787"/><geometry><box size="0.848683 0.404168 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="5.108776 1.660419 0.25" rpy="0 0 0.119787"/><geometry><box size="0.848683 0.404168 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="7.826041 6.445006 0.25" rpy="0 0 3.098292"/><geometry><box size="0.989794 0.705659 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="7.826041 6.445006 0.25" rpy="0 0 3.098292"/><geometry><box size="0.989794 0.705659 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="7.524987 4.184303 0.25" rpy="0 0 0.886491"/><geometry><box size="0.712173 0.734196 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="7.524987 4.184303 0.25" rpy="0 0 0.886491"/><geometry><box size="0.712173 0.734196 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="6.950705 1.965884 0.25" rpy="0 0 0.605913"/><geometry><box size="0.528702 0.865891 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="6.950705 1.965884 0.25" rpy="0 0 0.605913"/><geometry><box size="0.528702 0.865891 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="2.867538 4.712365 0.25" rpy="0 0 2.381054"/><geometry><box size="0.736721 0.641217 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="2.867538 4.712365 0.25" rpy="0 0 2.381054"/><geometry><box size="0.736721 0.641217 0.5"/></geometry></collision>
  </link>
</robot>
