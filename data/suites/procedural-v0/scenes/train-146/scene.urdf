<?xml version="1.0"?>
<!-- scenebench scene train-146 (small-obstacles-v0, seed 146, hash f6c63b910536ebb5) -->
<robot name="scene_train-146">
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
    <visual name="box_004"><origin xyz="7.94494 3.814647 0.25" rpy="0 0 2.84138"/><geometry><box size="0.654964 0.603642 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="7.94494 3.814647 0.25" rpy="0 0 2.84138"/><geometry><box size="0.654964 0.603642 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.656423 1.200703 0.25" rpy="0 0 0.230443"/><geometry><box size="0.834211 0.450452 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.656423 1.200703 0.25" rpy="0 0 0.230443"/><geometry><box size="0.834211 0.450452 0.5"/></geometry></collision>
    <visual name="post_006"><origin xyz="9.294681 3.368132 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030203" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_006"><origin xyz="9.294681 3.368132 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030203" length="0.5"/></geometry></collision>
    <visual name="post_007"><origin xyz="4.603126 8.200229 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042666" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_007"><origin xyz="4.603126 8.200229 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042666" length="0.5"/></geometry></collision>
    <visual name="post_008"><origin xyz="6.237868 6.08687 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041717" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_008"><origin xyz="6.237868 6.08687 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041717" length="0.5"/></geometry></collision>
    <visual name="post_009"><origin xyz="3.026347 1.486865 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048715" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_009"><origin xyz="3.026347 1.486865 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048715" length="0.5"/></geometry></collision>
    <visual name="post_010"><origin xyz="3.675224 7.699313 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045646" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_010"><origin xyz="3.675224 7.699313 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045646" length="0.5"/></geometry></collision>
    <visual name="post_011"><origin xyz="4.552836 7.42104 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038083" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_011"><origin xyz="4.552836 7.42104 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038083" length="0.5"/></geometry></collision>
    <visual name="post_012"><origin xyz="1.955509 3.334842 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073129" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_012"><origin xyz="1.955509 3.334842 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073129" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="3.100038 2.772172 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059677" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="3.100038 2.772172 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059677" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="0.792351 4.487255 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05517" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="0.792351 4.487255 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05517" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="5.240659 2.575199 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030967" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="5.240659 2.575199 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.030967" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="3.518529 0.628317 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057847" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="3.518529 0.628317 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.057847" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="6.706159 0.980018 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035276" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="6.706159 0.980018 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.035276" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="8.586682 2.825053 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074308" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="8.586682 2.825053 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.074308" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="1.611257 6.317735 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044151" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="1.611257 6.317735 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044151" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="0.888045 3.817181 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052426" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="0.888045 3.817181 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052426" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="5.133142 1.357632 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042469" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="5.133142 1.357632 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042469" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="8.390722 1.777316 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040296" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="8.390722 1.777316 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.040296" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="7.341269 2.78766 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051506" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="7.341269 2.78766 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.051506" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="9.237655 7.416536 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059085" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="9.237655 7.416536 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059085" length="0.5"/></geometry></collision>
    <visual name="post_025"><origin xyz="6.315699 6.908644 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073389" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_025"><origin xyz="6.315699 6.908644 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073389" length="0.5"/></geometry></collision>
  </link>
</robot>
