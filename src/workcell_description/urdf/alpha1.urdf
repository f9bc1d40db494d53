<?xml version="1.0"?>
<!--
  Microbot Alpha I: a 5-axis, stepper-driven educational arm (the robot of Sanborn et al., MITRE 1989).

  Dimensions follow the published figures of the Microbot TeachMover / Alpha family:
    - Microbot Inc., "TeachMover Robot User Reference Manual" (1982), kinematic constants of the
      inverse-kinematics appendix: H = 7.68 in (0.195 m) from the base plate to the shoulder axis,
      L = 7.0 in (0.178 m) for the upper arm and for the forearm, LL = 3.8 in (0.0965 m) from the wrist
      pitch axis to the finger tips; gripper opening up to 3 in (0.076 m); rated payload 1 lb (0.45 kg).
      Reach with the arm stretched out: H-plane radius about 0.44 m (17.5 in) from the base axis.
    - F. Jack, "Microbot overview" (engineeronadisk.com, mechatronics notes, section 1.6): five axes
      driven by stepper motors through gears and cables, no joint feedback; the only sensor is a
      spring-loaded contact switch in the gripper that closes on a large force between the fingers.
  Joint ranges are the manual's approximate travel, rounded inwards; velocities are the slow, safe
  speeds of the stepper drives (about 0.6 rad/s for the large axes): this project's choice within the
  0.15 to 2 rad/s that the TeachMover II manual gives by joint and load (as issue #12 quotes it), not
  a measured figure: base 0.8, shoulder and elbow 0.6, wrist pitch and roll 1.0 rad/s, each finger
  0.02 m/s. The plant moves at these limits and TLRPS's cycle-time bound (/tlrps/cycle) uses them. Masses are estimates for an
  aluminium arm of this size and are used only for the inertia tags (the plant is kinematic).

  Conventions: the base_link origin is the centre of the base plate on the tabletop, x forward, z up.
  With every joint at zero the arm points straight forward, horizontally, along +x. Positive shoulder,
  elbow and wrist pitch raise the next link. tool_link is the grasp point: the centre of the finger
  pads. The gripper is modelled as two prismatic fingers; finger_right_joint mimics finger_left_joint,
  each position being half the opening.
-->
<robot name="alpha1">
  <material name="microbot_grey"><color rgba="0.55 0.57 0.60 1.0"/></material>
  <material name="microbot_dark"><color rgba="0.20 0.22 0.25 1.0"/></material>
  <material name="microbot_orange"><color rgba="0.90 0.45 0.10 1.0"/></material>

  <!-- base_link carries no inertia (KDL, and so robot_state_publisher, cannot have one on the root):
       the base plate hangs from it by a fixed joint. -->
  <link name="base_link"/>

  <joint name="base_plate_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_plate_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="base_plate_link">
    <visual>
      <origin xyz="0 0 0.03"/>
      <geometry><cylinder radius="0.075" length="0.06"/></geometry>
      <material name="microbot_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.03"/>
      <geometry><cylinder radius="0.075" length="0.06"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0.03"/>
      <mass value="2.0"/>
      <inertia ixx="0.003413" ixy="0" ixz="0" iyy="0.003413" iyz="0" izz="0.005625"/>
    </inertial>
  </link>

  <joint name="base_joint" type="revolute">
    <parent link="base_link"/>
    <child link="turret_link"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="1.57" effort="4.0" velocity="0.8"/>
  </joint>

  <link name="turret_link">
    <visual>
      <origin xyz="0 0 0.0675"/>
      <geometry><box size="0.09 0.09 0.135"/></geometry>
      <material name="microbot_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0675"/>
      <geometry><box size="0.09 0.09 0.135"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0.0675"/>
      <mass value="0.8"/>
      <inertia ixx="0.001755" ixy="0" ixz="0" iyy="0.001755" iyz="0" izz="0.00108"/>
    </inertial>
  </link>

  <joint name="shoulder_joint" type="revolute">
    <parent link="turret_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.135" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.60" upper="2.50" effort="3.0" velocity="0.6"/>
  </joint>

  <link name="upper_arm_link">
    <visual>
      <origin xyz="0.089 0 0"/>
      <geometry><box size="0.178 0.04 0.035"/></geometry>
      <material name="microbot_orange"/>
    </visual>
    <collision>
      <origin xyz="0.089 0 0"/>
      <geometry><box size="0.178 0.04 0.035"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.089 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.0000824" ixy="0" ixz="0" iyy="0.0009598" iyz="0" izz="0.0009708"/>
    </inertial>
  </link>

  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0.178 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.60" upper="0.60" effort="2.0" velocity="0.6"/>
  </joint>

  <link name="forearm_link">
    <visual>
      <origin xyz="0.089 0 0"/>
      <geometry><box size="0.178 0.032 0.03"/></geometry>
      <material name="microbot_orange"/>
    </visual>
    <collision>
      <origin xyz="0.089 0 0"/>
      <geometry><box size="0.178 0.032 0.03"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.089 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0000401" ixy="0" ixz="0" iyy="0.0006788" iyz="0" izz="0.0006814"/>
    </inertial>
  </link>

  <joint name="wrist_pitch_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_link"/>
    <origin xyz="0.178 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.90" upper="1.90" effort="1.0" velocity="1.0"/>
  </joint>

  <link name="wrist_link">
    <visual>
      <origin xyz="0.0075 0 0"/>
      <geometry><box size="0.015 0.03 0.03"/></geometry>
      <material name="microbot_grey"/>
    </visual>
    <collision>
      <origin xyz="0.0075 0 0"/>
      <geometry><box size="0.015 0.03 0.03"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.0075 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.0000075" ixy="0" ixz="0" iyy="0.0000047" iyz="0" izz="0.0000047"/>
    </inertial>
  </link>

  <joint name="wrist_roll_joint" type="revolute">
    <parent link="wrist_link"/>
    <child link="hand_link"/>
    <origin xyz="0.015 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.14" upper="3.14" effort="1.0" velocity="1.0"/>
  </joint>

  <link name="hand_link">
    <visual>
      <origin xyz="0.0225 0 0"/>
      <geometry><box size="0.045 0.05 0.025"/></geometry>
      <material name="microbot_dark"/>
    </visual>
    <collision>
      <origin xyz="0.0225 0 0"/>
      <geometry><box size="0.045 0.05 0.025"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.0225 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="0.0000208" ixy="0" ixz="0" iyy="0.0000177" iyz="0" izz="0.0000302"/>
    </inertial>
  </link>

  <!-- The grasp point: centre of the finger pads, 0.0965 m - 0.01825 m from the wrist pitch axis. -->
  <joint name="tool_joint" type="fixed">
    <parent link="hand_link"/>
    <child link="tool_link"/>
    <origin xyz="0.06325 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool_link"/>

  <!-- Each finger position is half the opening: 0 = closed, 0.038 = open 0.076 m (3 in). -->
  <joint name="finger_left_joint" type="prismatic">
    <parent link="hand_link"/>
    <child link="finger_left_link"/>
    <origin xyz="0.045 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.038" effort="10.0" velocity="0.02"/>
  </joint>

  <link name="finger_left_link">
    <visual>
      <origin xyz="0.01825 0.003 0"/>
      <geometry><box size="0.0365 0.006 0.02"/></geometry>
      <material name="microbot_grey"/>
    </visual>
    <collision>
      <origin xyz="0.01825 0.003 0"/>
      <geometry><box size="0.0365 0.006 0.02"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.01825 0.003 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.00000036" ixy="0" ixz="0" iyy="0.00000144" iyz="0" izz="0.00000114"/>
    </inertial>
  </link>

  <joint name="finger_right_joint" type="prismatic">
    <parent link="hand_link"/>
    <child link="finger_right_link"/>
    <origin xyz="0.045 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.038" effort="10.0" velocity="0.02"/>
    <mimic joint="finger_left_joint" multiplier="1.0" offset="0.0"/>
  </joint>

  <link name="finger_right_link">
    <visual>
      <origin xyz="0.01825 -0.003 0"/>
      <geometry><box size="0.0365 0.006 0.02"/></geometry>
      <material name="microbot_grey"/>
    </visual>
    <collision>
      <origin xyz="0.01825 -0.003 0"/>
      <geometry><box size="0.0365 0.006 0.02"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.01825 -0.003 0"/>
      <mass value="0.01"/>
      <inertia ixx="0.00000036" ixy="0" ixz="0" iyy="0.00000144" iyz="0" izz="0.00000114"/>
    </inertial>
  </link>
</robot>
