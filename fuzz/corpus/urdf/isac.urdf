<?xml version="1.0"?>
<!--
  ISAC-like dual-arm humanoid for cogil. Metres and radians (URDF standard); cogil converts to cm
  on load (src/robot/robot_model.h says what the reader expects of this file).

  Base frame (base_link): origin midway between the shoulders, x forward, y to the robot's left,
  z up; the table top is at z = -0.46. The left arm is the mirror image of the right (y -> -y, joint
  axes a -> -M a with M = diag(1, -1, 1)), so equal joint angles give mirror-image poses.

  Joint numbering follows eqs 77-80 of the dissertation (P1..P6):
    1 shoulder pitch  at (0, -+0.20, 0)   P1
    2 shoulder roll   0.05 further out    P2 = the shoulder, (0, -+0.25, 0)
    3 elbow           0.44 below P2       P3   Link 2 = upper arm P2 -> P3, radius w2 = 0.06
    4 wrist roll      0.44 below P3       P4   Link 3 = forearm  P3 -> P4, radius w3 = 0.05
    5 wrist pitch     at P4               P5
    6 hand roll       at P4               P6   end-effector = hand P6 -> tool point, 0.18 long,
                                               radius we = 0.04
  The tool point (right_tool / left_tool) is the hand's manipulation point; its frame's z axis is
  the tool axis. At q = 0 the arm hangs straight down and the tool axis points down.

  Calibration (Experiment 3A, Table 6): with the tool axis down and the tool point at half the box
  height, the right arm reaches boxes at (40, -40), (70, -40), (70, 0); the left arm reaches (40, 0),
  (40, 25), (40, 50), (70, 25), (70, 50) but not (40, 90); neither arm reaches (70, 90)
  (src/robot/test/reachability_test.cpp).
-->
<robot name="isac">
  <link name="base_link">
    <inertial>
      <origin xyz="-0.05 0 -0.2"/>
      <mass value="30"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="0.5"/>
    </inertial>
    <visual>
      <origin xyz="-0.05 0 -0.2" rpy="0 0 0"/>
      <geometry><box size="0.2 0.36 0.5"/></geometry>
    </visual>
  </link>
  <!-- joint 1: shoulder pitch (flexion), positive raises the arm forward -->
  <joint name="r_shoulder_pitch" type="revolute">
    <parent link="base_link"/>
    <child link="r_shoulder_link"/>
    <origin xyz="0 -0.2 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.75" upper="2.9" effort="80" velocity="1.5"/>
  </joint>
  <link name="r_shoulder_link">
    <inertial>
      <origin xyz="0 -0.025 0"/>
      <mass value="1"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.025 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.05"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.025 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.05"/></geometry>
    </visual>
  </link>
  <!-- joint 2: shoulder roll (abduction), positive moves the arm away from the body; adduction
       across the body is limited to 0.25 rad (14 deg), as ISAC's pneumatic arms could not fold far
       across the chest: calibrated on Experiment 3A (Table 6), see README -->
  <joint name="r_shoulder_roll" type="revolute">
    <parent link="r_shoulder_link"/>
    <child link="r_upper_arm"/>
    <origin xyz="0 -0.05 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.25" upper="1.9" effort="80" velocity="1.5"/>
  </joint>
  <!-- Link 2 (upper arm, P2 -> P3): radius = w2 of eq 78 -->
  <link name="r_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.22"/>
      <mass value="3"/>
      <inertia ixx="0.0511" ixy="0" ixz="0" iyy="0.0511" iyz="0" izz="0.0054"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.22" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.44"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.22" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.44"/></geometry>
    </visual>
  </link>
  <!-- joint 3: elbow flexion toward the body midline (upper arm turned inward 90 deg);
       with the shoulder abducted the forearm hangs forward-down, the elbow-out push posture -->
  <joint name="r_elbow" type="revolute">
    <parent link="r_upper_arm"/>
    <child link="r_forearm"/>
    <origin xyz="0 0 -0.44" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="2.6" effort="50" velocity="2"/>
  </joint>
  <!-- Link 3 (forearm, P3 -> P4): radius = w3 of eq 79 -->
  <link name="r_forearm">
    <inertial>
      <origin xyz="0 0 -0.22"/>
      <mass value="2"/>
      <inertia ixx="0.03352" ixy="0" ixz="0" iyy="0.03352" iyz="0" izz="0.0025"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.22" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.44"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.22" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.44"/></geometry>
    </visual>
  </link>
  <!-- joint 4: forearm roll (pronation) about the forearm -->
  <joint name="r_wrist_roll" type="revolute">
    <parent link="r_forearm"/>
    <child link="r_wrist_link"/>
    <origin xyz="0 0 -0.44" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2" upper="2" effort="15" velocity="3"/>
  </joint>
  <link name="r_wrist_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <!-- joint 5: wrist pitch; joints 4-6 meet at the wrist centre P4 = P5 = P6 -->
  <joint name="r_wrist_pitch" type="revolute">
    <parent link="r_wrist_link"/>
    <child link="r_wrist_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.75" upper="1.75" effort="15" velocity="3"/>
  </joint>
  <link name="r_wrist_pitch_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <!-- joint 6: hand roll about the tool axis -->
  <joint name="r_hand_roll" type="revolute">
    <parent link="r_wrist_pitch_link"/>
    <child link="r_hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.9" upper="2.9" effort="10" velocity="3"/>
  </joint>
  <!-- end-effector (hand, P6 -> manipulation point): radius = we of eq 80 -->
  <link name="r_hand">
    <inertial>
      <origin xyz="0 0 -0.09"/>
      <mass value="1"/>
      <inertia ixx="0.0031" ixy="0" ixz="0" iyy="0.0031" iyz="0" izz="0.0008"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.18"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.18"/></geometry>
    </visual>
  </link>
  <!-- the manipulation point; the tool frame's z axis points out of the hand -->
  <joint name="r_tool_joint" type="fixed">
    <parent link="r_hand"/>
    <child link="right_tool"/>
    <origin xyz="0 0 -0.18" rpy="3.141592653589793 0 0"/>
  </joint>
  <link name="right_tool"/>
  <!-- joint 1: shoulder pitch (flexion), positive raises the arm forward -->
  <joint name="l_shoulder_pitch" type="revolute">
    <parent link="base_link"/>
    <child link="l_shoulder_link"/>
    <origin xyz="0 0.2 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.75" upper="2.9" effort="80" velocity="1.5"/>
  </joint>
  <link name="l_shoulder_link">
    <inertial>
      <origin xyz="0 0.025 0"/>
      <mass value="1"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/>
    </inertial>
    <collision>
      <origin xyz="0 0.025 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.05"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0.025 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.05"/></geometry>
    </visual>
  </link>
  <!-- joint 2: shoulder roll (abduction), positive moves the arm away from the body; adduction
       across the body is limited to 0.25 rad (14 deg), as ISAC's pneumatic arms could not fold far
       across the chest: calibrated on Experiment 3A (Table 6), see README -->
  <joint name="l_shoulder_roll" type="revolute">
    <parent link="l_shoulder_link"/>
    <child link="l_upper_arm"/>
    <origin xyz="0 0.05 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.25" upper="1.9" effort="80" velocity="1.5"/>
  </joint>
  <!-- Link 2 (upper arm, P2 -> P3): radius = w2 of eq 78 -->
  <link name="l_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.22"/>
      <mass value="3"/>
      <inertia ixx="0.0511" ixy="0" ixz="0" iyy="0.0511" iyz="0" izz="0.0054"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.22" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.44"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.22" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.44"/></geometry>
    </visual>
  </link>
  <!-- joint 3: elbow flexion toward the body midline (upper arm turned inward 90 deg);
       with the shoulder abducted the forearm hangs forward-down, the elbow-out push posture -->
  <joint name="l_elbow" type="revolute">
    <parent link="l_upper_arm"/>
    <child link="l_forearm"/>
    <origin xyz="0 0 -0.44" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="2.6" effort="50" velocity="2"/>
  </joint>
  <!-- Link 3 (forearm, P3 -> P4): radius = w3 of eq 79 -->
  <link name="l_forearm">
    <inertial>
      <origin xyz="0 0 -0.22"/>
      <mass value="2"/>
      <inertia ixx="0.03352" ixy="0" ixz="0" iyy="0.03352" iyz="0" izz="0.0025"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.22" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.44"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.22" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.44"/></geometry>
    </visual>
  </link>
  <!-- joint 4: forearm roll (pronation) about the forearm -->
  <joint name="l_wrist_roll" type="revolute">
    <parent link="l_forearm"/>
    <child link="l_wrist_link"/>
    <origin xyz="0 0 -0.44" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="15" velocity="3"/>
  </joint>
  <link name="l_wrist_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <!-- joint 5: wrist pitch; joints 4-6 meet at the wrist centre P4 = P5 = P6 -->
  <joint name="l_wrist_pitch" type="revolute">
    <parent link="l_wrist_link"/>
    <child link="l_wrist_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.75" upper="1.75" effort="15" velocity="3"/>
  </joint>
  <link name="l_wrist_pitch_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <!-- joint 6: hand roll about the tool axis -->
  <joint name="l_hand_roll" type="revolute">
    <parent link="l_wrist_pitch_link"/>
    <child link="l_hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="10" velocity="3"/>
  </joint>
  <!-- end-effector (hand, P6 -> manipulation point): radius = we of eq 80 -->
  <link name="l_hand">
    <inertial>
      <origin xyz="0 0 -0.09"/>
      <mass value="1"/>
      <inertia ixx="0.0031" ixy="0" ixz="0" iyy="0.0031" iyz="0" izz="0.0008"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.18"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.18"/></geometry>
    </visual>
  </link>
  <!-- the manipulation point; the tool frame's z axis points out of the hand -->
  <joint name="l_tool_joint" type="fixed">
    <parent link="l_hand"/>
    <child link="left_tool"/>
    <origin xyz="0 0 -0.18" rpy="3.141592653589793 0 0"/>
  </joint>
  <link name="left_tool"/>
</robot>
