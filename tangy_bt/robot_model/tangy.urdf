<?xml version="1.0"?>
<!-- Tangy, a socially assistive robot (paper Sect. 4.2): mobile base, torso, 2-DOF neck, two arms
     with 3-DOF shoulders (pitch, roll, yaw) and 1-DOF elbows, a chest tablet and a head camera.
     Frame (right-handed): x to the robot's left, y up, z forward. Sizes are metres, about a seated adult's. -->
<robot name="tangy">
  <material name="white"><color rgba="0.92 0.92 0.95 1"/></material>
  <material name="grey"><color rgba="0.55 0.57 0.6 1"/></material>
  <material name="blue"><color rgba="0.2 0.35 0.7 1"/></material>
  <material name="black"><color rgba="0.05 0.05 0.05 1"/></material>
  <link name="base">
    <visual><origin xyz="0 0.15 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.27" length="0.3"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0.15 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.27" length="0.3"/></geometry></collision>
    <inertial><origin xyz="0 0.15 0"/><mass value="20"/><inertia ixx="0.5" iyy="0.7" izz="0.5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="torso">
    <visual><origin xyz="0 0 0"/><geometry><box size="0.34 0.56 0.22"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.34 0.56 0.22"/></geometry></collision>
    <!-- the column the torso stands on, from the base's top (0.30 m) to the torso's bottom (0.47 m);
         visual only, so that previews no longer show a floating torso; the arms' self-collision
         checks keep using the base's and the torso's shapes -->
    <visual><origin xyz="0 -0.365 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.09" length="0.17"/></geometry><material name="grey"/></visual>
    <inertial><mass value="8"/><inertia ixx="0.2" iyy="0.1" izz="0.2" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="base_to_torso" type="fixed"><parent link="base"/><child link="torso"/><origin xyz="0 0.75 0"/></joint>
  <link name="tablet">
    <visual><geometry><box size="0.22 0.15 0.012"/></geometry><material name="black"/></visual>
    <collision><geometry><box size="0.22 0.15 0.012"/></geometry></collision>
    <inertial><mass value="0.4"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="torso_to_tablet" type="fixed"><parent link="torso"/><child link="tablet"/><origin xyz="0 0.05 0.117"/></joint>
  <link name="neck_pan_link"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="head">
    <visual><origin xyz="0 0.12 0"/><geometry><sphere radius="0.12"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0.12 0"/><geometry><sphere radius="0.12"/></geometry></collision>
    <inertial><origin xyz="0 0.12 0"/><mass value="1.5"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="neck_pan" type="revolute">
    <parent link="torso"/><child link="neck_pan_link"/><origin xyz="0 0.3 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="5" velocity="0.2618"/>
  </joint>
  <joint name="neck_tilt" type="revolute">
    <parent link="neck_pan_link"/><child link="head"/><origin xyz="0 0.02 0"/><axis xyz="-1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="5" velocity="0.2618"/>
  </joint>
  <link name="head_camera">
    <visual><geometry><box size="0.08 0.03 0.03"/></geometry><material name="black"/></visual>
    <inertial><mass value="0.1"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="head_to_camera" type="fixed"><parent link="head"/><child link="head_camera"/><origin xyz="0 0.25 0.03"/></joint>

  <link name="right_shoulder_pitch_link"><inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="right_shoulder_roll_link"><inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="right_upper_arm">
    <visual><origin xyz="0 -0.13 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.045" length="0.26"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 -0.13 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.045" length="0.22"/></geometry></collision>
    <inertial><origin xyz="0 -0.13 0"/><mass value="0.6"/><inertia ixx="0.004" iyy="0.0006" izz="0.004" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="right_forearm">
    <visual><origin xyz="0 -0.12 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.04" length="0.24"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 -0.12 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.04" length="0.2"/></geometry></collision>
    <visual><origin xyz="0 -0.27 0"/><geometry><sphere radius="0.05"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 -0.27 0"/><geometry><sphere radius="0.05"/></geometry></collision>
    <inertial><origin xyz="0 -0.14 0"/><mass value="0.5"/><inertia ixx="0.003" iyy="0.0005" izz="0.003" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="right_shoulder_pitch" type="revolute">
    <parent link="torso"/><child link="right_shoulder_pitch_link"/>
    <origin xyz="-0.235 0.24 0"/><axis xyz="-1 0 0"/>
    <limit lower="-0.8" upper="3.05" effort="10" velocity="0.2618"/>
  </joint>
  <joint name="right_shoulder_roll" type="revolute">
    <parent link="right_shoulder_pitch_link"/><child link="right_shoulder_roll_link"/>
    <origin xyz="0 0 0"/><axis xyz="0 0 -1"/>
    <limit lower="-0.35" upper="2.6" effort="10" velocity="0.2618"/>
  </joint>
  <joint name="right_shoulder_yaw" type="revolute">
    <parent link="right_shoulder_roll_link"/><child link="right_upper_arm"/>
    <origin xyz="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="0.2618"/>
  </joint>
  <joint name="right_elbow" type="revolute">
    <parent link="right_upper_arm"/><child link="right_forearm"/>
    <origin xyz="0 -0.26 0"/><axis xyz="-1 0 0"/>
    <limit lower="0.0" upper="2.4" effort="10" velocity="0.2618"/>
  </joint>

  <link name="left_shoulder_pitch_link"><inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="left_shoulder_roll_link"><inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="left_upper_arm">
    <visual><origin xyz="0 -0.13 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.045" length="0.26"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 -0.13 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.045" length="0.22"/></geometry></collision>
    <inertial><origin xyz="0 -0.13 0"/><mass value="0.6"/><inertia ixx="0.004" iyy="0.0006" izz="0.004" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="left_forearm">
    <visual><origin xyz="0 -0.12 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.04" length="0.24"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 -0.12 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.04" length="0.2"/></geometry></collision>
    <visual><origin xyz="0 -0.27 0"/><geometry><sphere radius="0.05"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 -0.27 0"/><geometry><sphere radius="0.05"/></geometry></collision>
    <inertial><origin xyz="0 -0.14 0"/><mass value="0.5"/><inertia ixx="0.003" iyy="0.0005" izz="0.003" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="left_shoulder_pitch" type="revolute">
    <parent link="torso"/><child link="left_shoulder_pitch_link"/>
    <origin xyz="0.235 0.24 0"/><axis xyz="-1 0 0"/>
    <limit lower="-0.8" upper="3.05" effort="10" velocity="0.2618"/>
  </joint>
  <joint name="left_shoulder_roll" type="revolute">
    <parent link="left_shoulder_pitch_link"/><child link="left_shoulder_roll_link"/>
    <origin xyz="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.35" upper="2.6" effort="10" velocity="0.2618"/>
  </joint>
  <joint name="left_shoulder_yaw" type="revolute">
    <parent link="left_shoulder_roll_link"/><child link="left_upper_arm"/>
    <origin xyz="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-1.6" upper="1.6" effort="10" velocity="0.2618"/>
  </joint>
  <joint name="left_elbow" type="revolute">
    <parent link="left_upper_arm"/><child link="left_forearm"/>
    <origin xyz="0 -0.26 0"/><axis xyz="-1 0 0"/>
    <limit lower="0.0" upper="2.4" effort="10" velocity="0.2618"/>
  </joint>
</robot>
