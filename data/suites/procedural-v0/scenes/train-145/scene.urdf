<?xml version="1.0"?>
<!-- scenebench scene train-145 (clutter-v0, seed 145, hash 79d28d6c33d317fe) -->
<robot name="scene_train-145">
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
    <visual name="box_004"><origin xyz="5.986179 2.732289 0.25" rpy="0 0 2.766758"/><geometry><box size="0.776959 0.490081 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.986179 2.732289 0.25" rpy="0 0 2.766758"/><geometry><box size="0.776959 0.490081 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="7.652035 2.684576 0.25" rpy="0 0 1.336507"/><geometry><box size="0.49849 0.747702 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="7.652035 2.684576 0.25" rpy="0 0 1.336507"/><geometry><box size="0.49849 0.747702 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="6.81183 1.308118 0.25" rpy="0 0 0"/><geometry><box size="0.887039 0.89872 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="6.81183 1.308118 0.25" rpy="0 0 0"/><geometry><box size="0.887039 0.89872 0.5"/></geometry></collision>
    <visual name="cylinder_007"><origin xyz="0.951995 4.417189 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.301649" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_007"><origin xyz="0.951995 4.417189 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.301649" length="0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="2.367674 4.723626 0.25" rpy="0 0 0"/><geometry><box size="0.319717 0.301593 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="2.367674 4.723626 0.25" rpy="0 0 0"/><geometry><box size="0.319717 0.301593 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="2.975468 3.675963 0.25" rpy="0 0 0"/><geometry><box size="0.445702 0.474701 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="2.975468 3.675963 0.25" rpy="0 0 0"/><geometry><box size="0.445702 0.474701 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="7.207916 7.99851 0.25" rpy="0 0 0"/><geometry><box size="0.350238 0.721996 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="7.207916 7.99851 0.25" rpy="0 0 0"/><geometry><box size="0.350238 0.721996 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="8.692008 7.282019 0.25" rpy="0 0 0"/><geometry><box size="0.313326 0.957095 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="8.692008 7.282019 0.25" rpy="0 0 0"/><geometry><box size="0.313326 0.957095 0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="3.685826 5.149749 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.217907" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="3.685826 5.149749 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.217907" length="0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="1.458123 2.725361 0.25" rpy="0 0 0"/><geometry><box size="0.728585 0.418404 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="1.458123 2.725361 0.25" rpy="0 0 0"/><geometry><box size="0.728585 0.418404 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="6.432805 3.771425 0.25" rpy="0 0 2.912141"/><geometry><box size="0.615937 0.544869 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="6.432805 3.771425 0.25" rpy="0 0 2.912141"/><geometry><box size="0.615937 0.544869 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="2.19217 8.604777 0.25" rpy="0 0 0"/><geometry><box size="0.796289 0.587632 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="2.19217 8.604777 0.25" rpy="0 0 0"/><geometry><box size="0.796289 0.587632 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="2.830894 7.030003 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.15795" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="2.830894 7.030003 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.15795" length="0.5"/></geometry></collision>
    <visual name="cylinder_017"><origin xyz="1.183017 6.965298 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.297891" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_017"><origin xyz="1.183017 6.965298 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.297891" length="0.5"/></geometry></collision>
    <visual name="cylinder_018"><origin xyz="5.723208 6.944919 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.308957" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_018"><origin xyz="5.723208 6.944919 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.308957" length="0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="2.52841 2.059637 0.25" rpy="0 0 0.993935"/><geometry><box size="0.394404 0.469228 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="2.52841 2.059637 0.25" rpy="0 0 0.993935"/><geometry><box size="0.394404 0.469228 0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="5.631002 0.890818 0.25" rpy="0 0 0"/><geometry><box size="0.41182 0.479138 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="5.631002 0.890818 0.25" rpy="0 0 0"/><geometry><box size="0.41182 0.479138 0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="3.96815 8.761782 0.25" rpy="0 0 2.260137"/><geometry><box size="0.314751 0.316796 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="3.96815 8.761782 0.25" rpy="0 0 2.260137"/><geometry><box size="0.314751 0.316796 0.5"/></geometry></collision>
    <visual name="cylinder_022"><origin xyz="8.435841 8.616227 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.347744" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_022"><origin xyz="8.435841 8.616227 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.347744" length="0.5"/></geometry></collision>
    <visual name="cylinder_023"><origin xyz="4.100723 4.020806 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.170501" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_023"><origin xyz="4.100723 4.020806 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.170501" length="0.5"/></geometry></collision>
    <visual name="box_024"><origin xyz="9.136345 3.94722 0.25" rpy="0 0 0"/><geometry><box size="0.459144 0.323539 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_024"><origin xyz="9.136345 3.94722 0.25" rpy="0 0 0"/><geometry><box size="0.459144 0.323539 0.5"/></geometry></collision>
    <visual name="box_025"><origin xyz="5.690059 8.115098 0.25" rpy="0 0 0"/><geometry><box size="0.549762 0.695866 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_025"><origin xyz="5.690059 8.115098 0.25" rpy="0 0 0"/><geometry><box size="0.549762 0.695866 0.5"/></geometry></collision>
  </link>
</robot>
