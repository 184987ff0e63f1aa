<?xml version="1.0"?>
<!-- kauthpy's MADAR-like mobile manipulator for the bartender scenario (problems/bar/).
     Our own model, written from primitives: an omnidirectional base (x, y, yaw come from the SE3
     base of the Kautham problem, not from URDF joints), a torso with a shoulder bar and two 6-DoF arms
     with UR5 link lengths (d1 0.089159, a2 0.425, a3 0.39225, d4 0.10915, d5 0.09465, d6 0.0823) in
     our own zero convention (every arm points straight up at zero), each with a parallel gripper
     (palm + two prismatic fingers) and a tool link at the grasp point.

     Robot frame: x forward, y left, z up; origin on the floor under the base centre.
     Kautham link indices (document order; link 0 is the base):
        0 base_link   1 torso_link
        left arm   2 mount  3 shoulder  4 upper arm  5 forearm  6 wrist 1  7 wrist 2  8 wrist 3
                   9 palm  10 finger a  11 finger b  12 left_tool_link   <- attach link of LEFT-HAND
        right arm 13 mount 14 shoulder 15 upper arm 16 forearm 17 wrist 1 18 wrist 2 19 wrist 3
                  20 palm  21 finger a  22 finger b  23 right_tool_link  <- attach link of RIGHT-HAND
     A Conf row of this robot is 7 base numbers + 23 joint values (fixed links count, as 0).
     The right arm's mount is turned by pi about z, so joint values q on the left arm and -q on the
     right arm give mirror-image postures (shoulder offsets point outwards on both sides at q = 0).
     Arm joints: revolute, limits [-pi, pi] (the UR5 "limited" range); fingers: 0 .. 0.05 m each
     (inner faces 0.005 m from the palm centre line when closed, 0.055 m when open).
     Links are in parent-before-child order; every link has a visual (Kautham requires one). -->
<robot name="madar">
  <!-- link 0: omnidirectional base, 0.6 x 0.6 x 0.4 m footprint box -->
  <link name="base_link">
    <visual>
        <origin xyz="0 0 0.2" rpy="0 0 0"/>
        <geometry><box size="0.6 0.6 0.4"/></geometry>
        <material name="madar_base"><color rgba="0.25 0.27 0.30 1"/></material>
    </visual>
    <visual>
        <origin xyz="0.2 0.2 0.03" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.07" length="0.05"/></geometry>
        <material name="madar_base"><color rgba="0.25 0.27 0.30 1"/></material>
    </visual>
    <visual>
        <origin xyz="0.2 -0.2 0.03" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.07" length="0.05"/></geometry>
        <material name="madar_base"><color rgba="0.25 0.27 0.30 1"/></material>
    </visual>
    <visual>
        <origin xyz="-0.2 0.2 0.03" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.07" length="0.05"/></geometry>
        <material name="madar_base"><color rgba="0.25 0.27 0.30 1"/></material>
    </visual>
    <visual>
        <origin xyz="-0.2 -0.2 0.03" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.07" length="0.05"/></geometry>
        <material name="madar_base"><color rgba="0.25 0.27 0.30 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0 0.2" rpy="0 0 0"/>
        <geometry><box size="0.6 0.6 0.4"/></geometry>
    </collision>
  </link>
  <joint name="torso_joint" type="fixed">
    <parent link="base_link"/>
    <child link="torso_link"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
  </joint>
  <!-- link 1: torso column (0.4 .. 0.95 m) and shoulder bar (0.95 .. 1.0 m), fixed -->
  <link name="torso_link">
    <visual>
        <origin xyz="-0.05 0 0.275" rpy="0 0 0"/>
        <geometry><box size="0.22 0.3 0.55"/></geometry>
        <material name="madar_torso"><color rgba="0.70 0.72 0.75 1"/></material>
    </visual>
    <visual>
        <origin xyz="0.03 0 0.575" rpy="0 0 0"/>
        <geometry><box size="0.2 0.56 0.05"/></geometry>
        <material name="madar_torso"><color rgba="0.70 0.72 0.75 1"/></material>
    </visual>
    <collision>
        <origin xyz="-0.05 0 0.275" rpy="0 0 0"/>
        <geometry><box size="0.22 0.3 0.55"/></geometry>
    </collision>
    <collision>
        <origin xyz="0.03 0 0.575" rpy="0 0 0"/>
        <geometry><box size="0.2 0.56 0.05"/></geometry>
    </collision>
  </link>
  <joint name="left_arm_mount_joint" type="fixed">
    <parent link="torso_link"/>
    <child link="left_arm_mount"/>
    <origin xyz="0.05 0.2 0.6" rpy="0 0 0"/>
  </joint>
  <!-- link 2: left arm: mount pad on the shoulder bar (UR5 base), fixed -->
  <link name="left_arm_mount">
    <visual>
        <origin xyz="0 0 0.04" rpy="0 0 0"/>
        <geometry><cylinder radius="0.075" length="0.08"/></geometry>
        <material name="madar_joint"><color rgba="0.20 0.22 0.25 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0 0.04" rpy="0 0 0"/>
        <geometry><cylinder radius="0.075" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="left_shoulder_pan_joint" type="revolute">
    <parent link="left_arm_mount"/>
    <child link="left_shoulder_link"/>
    <origin xyz="0 0 0.089159" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141593" upper="3.141593" effort="150" velocity="3.15"/>
  </joint>
  <!-- link 3: left shoulder: pan about z -->
  <link name="left_shoulder_link">
    <visual>
        <origin xyz="0 0 0.01" rpy="0 0 0"/>
        <geometry><cylinder radius="0.06" length="0.12"/></geometry>
        <material name="madar_joint"><color rgba="0.20 0.22 0.25 1"/></material>
    </visual>
    <visual>
        <origin xyz="0 0.0425 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.055" length="0.085"/></geometry>
        <material name="madar_joint"><color rgba="0.20 0.22 0.25 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0 0.01" rpy="0 0 0"/>
        <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
    <collision>
        <origin xyz="0 0.0425 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.055" length="0.085"/></geometry>
    </collision>
  </link>
  <joint name="left_shoulder_lift_joint" type="revolute">
    <parent link="left_shoulder_link"/>
    <child link="left_upper_arm_link"/>
    <origin xyz="0 0.13585 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="3.141593" effort="150" velocity="3.15"/>
  </joint>
  <!-- link 4: left upper arm: shoulder lift about y, 0.425 long, straight up at 0 -->
  <link name="left_upper_arm_link">
    <visual>
        <origin xyz="0 0.0075 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.055" length="0.105"/></geometry>
        <material name="madar_arm"><color rgba="0.55 0.70 0.85 1"/></material>
    </visual>
    <visual>
        <origin xyz="0 0 0.2125" rpy="0 0 0"/>
        <geometry><cylinder radius="0.045" length="0.3"/></geometry>
        <material name="madar_arm"><color rgba="0.55 0.70 0.85 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0.0075 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.055" length="0.105"/></geometry>
    </collision>
    <collision>
        <origin xyz="0 0 0.2125" rpy="0 0 0"/>
        <geometry><cylinder radius="0.045" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="left_elbow_joint" type="revolute">
    <parent link="left_upper_arm_link"/>
    <child link="left_forearm_link"/>
    <origin xyz="0 -0.1197 0.425" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="3.141593" effort="150" velocity="3.15"/>
  </joint>
  <!-- link 5: left forearm: elbow about y, 0.39225 long -->
  <link name="left_forearm_link">
    <visual>
        <origin xyz="0 0 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.05" length="0.1"/></geometry>
        <material name="madar_arm"><color rgba="0.55 0.70 0.85 1"/></material>
    </visual>
    <visual>
        <origin xyz="0 0 0.205" rpy="0 0 0"/>
        <geometry><cylinder radius="0.038" length="0.3"/></geometry>
        <material name="madar_arm"><color rgba="0.55 0.70 0.85 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.05" length="0.1"/></geometry>
    </collision>
    <collision>
        <origin xyz="0 0 0.205" rpy="0 0 0"/>
        <geometry><cylinder radius="0.038" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="left_wrist_1_joint" type="revolute">
    <parent link="left_forearm_link"/>
    <child link="left_wrist_1_link"/>
    <origin xyz="0 0 0.39225" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="3.141593" effort="28" velocity="3.2"/>
  </joint>
  <!-- link 6: left wrist 1 about y -->
  <link name="left_wrist_1_link">
    <visual>
        <origin xyz="0 0.0025 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.04" length="0.095"/></geometry>
        <material name="madar_joint"><color rgba="0.20 0.22 0.25 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0.0025 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.04" length="0.095"/></geometry>
    </collision>
  </link>
  <joint name="left_wrist_2_joint" type="revolute">
    <parent link="left_wrist_1_link"/>
    <child link="left_wrist_2_link"/>
    <origin xyz="0 0.093 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141593" upper="3.141593" effort="28" velocity="3.2"/>
  </joint>
  <!-- link 7: left wrist 2 about z -->
  <link name="left_wrist_2_link">
    <visual>
        <origin xyz="0 0 0.0075" rpy="0 0 0"/>
        <geometry><cylinder radius="0.04" length="0.095"/></geometry>
        <material name="madar_joint"><color rgba="0.20 0.22 0.25 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0 0.0075" rpy="0 0 0"/>
        <geometry><cylinder radius="0.04" length="0.095"/></geometry>
    </collision>
  </link>
  <joint name="left_wrist_3_joint" type="revolute">
    <parent link="left_wrist_2_link"/>
    <child link="left_wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="3.141593" effort="28" velocity="3.2"/>
  </joint>
  <!-- link 8: left wrist 3 about y (the tool flange is 0.0823 along y) -->
  <link name="left_wrist_3_link">
    <visual>
        <origin xyz="0 0.0175 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.04" length="0.11"/></geometry>
        <material name="madar_joint"><color rgba="0.20 0.22 0.25 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0.0175 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.04" length="0.11"/></geometry>
    </collision>
  </link>
  <joint name="left_palm_joint" type="fixed">
    <parent link="left_wrist_3_link"/>
    <child link="left_palm_link"/>
    <origin xyz="0 0.0823 0" rpy="-1.570796 0 0"/>
  </joint>
  <!-- link 9: left gripper palm on the flange: z = approach, y = closing direction -->
  <link name="left_palm_link">
    <visual>
        <origin xyz="0 0 0.025" rpy="0 0 0"/>
        <geometry><box size="0.06 0.14 0.05"/></geometry>
        <material name="madar_grip"><color rgba="0.15 0.15 0.15 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0 0.025" rpy="0 0 0"/>
        <geometry><box size="0.06 0.14 0.05"/></geometry>
    </collision>
  </link>
  <joint name="left_finger_a_joint" type="prismatic">
    <parent link="left_palm_link"/>
    <child link="left_finger_a_link"/>
    <origin xyz="0 0.005 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.05" effort="40" velocity="0.1"/>
  </joint>
  <!-- link 10: left finger a: prismatic along +y of the palm, 0 (closed) .. 0.05 (open) -->
  <link name="left_finger_a_link">
    <visual>
        <origin xyz="0 0.006 0.035" rpy="0 0 0"/>
        <geometry><box size="0.04 0.012 0.07"/></geometry>
        <material name="madar_grip"><color rgba="0.15 0.15 0.15 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0.006 0.035" rpy="0 0 0"/>
        <geometry><box size="0.04 0.012 0.07"/></geometry>
    </collision>
  </link>
  <joint name="left_finger_b_joint" type="prismatic">
    <parent link="left_palm_link"/>
    <child link="left_finger_b_link"/>
    <origin xyz="0 -0.005 0.05" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.05" effort="40" velocity="0.1"/>
  </joint>
  <!-- link 11: left finger b: prismatic along -y of the palm (couple it with finger a in the .cntr; mimic is ignored) -->
  <link name="left_finger_b_link">
    <visual>
        <origin xyz="0 -0.006 0.035" rpy="0 0 0"/>
        <geometry><box size="0.04 0.012 0.07"/></geometry>
        <material name="madar_grip"><color rgba="0.15 0.15 0.15 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 -0.006 0.035" rpy="0 0 0"/>
        <geometry><box size="0.04 0.012 0.07"/></geometry>
    </collision>
  </link>
  <joint name="left_tool_joint" type="fixed">
    <parent link="left_palm_link"/>
    <child link="left_tool_link"/>
    <origin xyz="0 0 0.095" rpy="0 0 0"/>
  </joint>
  <!-- link 12: left TOOL (attach link): frame at the grasp point between the fingertips; its only geometry is a 1 cm marker buried inside the palm -->
  <link name="left_tool_link">
    <visual>
        <origin xyz="0 0 -0.07" rpy="0 0 0"/>
        <geometry><box size="0.01 0.01 0.01"/></geometry>
        <material name="madar_tool"><color rgba="1 0.5 0 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0 -0.07" rpy="0 0 0"/>
        <geometry><box size="0.01 0.01 0.01"/></geometry>
    </collision>
  </link>
  <joint name="right_arm_mount_joint" type="fixed">
    <parent link="torso_link"/>
    <child link="right_arm_mount"/>
    <origin xyz="0.05 -0.2 0.6" rpy="0 0 3.141593"/>
  </joint>
  <!-- link 13: right arm: mount pad on the shoulder bar (UR5 base), fixed -->
  <link name="right_arm_mount">
    <visual>
        <origin xyz="0 0 0.04" rpy="0 0 0"/>
        <geometry><cylinder radius="0.075" length="0.08"/></geometry>
        <material name="madar_joint"><color rgba="0.20 0.22 0.25 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0 0.04" rpy="0 0 0"/>
        <geometry><cylinder radius="0.075" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="right_shoulder_pan_joint" type="revolute">
    <parent link="right_arm_mount"/>
    <child link="right_shoulder_link"/>
    <origin xyz="0 0 0.089159" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141593" upper="3.141593" effort="150" velocity="3.15"/>
  </joint>
  <!-- link 14: right shoulder: pan about z -->
  <link name="right_shoulder_link">
    <visual>
        <origin xyz="0 0 0.01" rpy="0 0 0"/>
        <geometry><cylinder radius="0.06" length="0.12"/></geometry>
        <material name="madar_joint"><color rgba="0.20 0.22 0.25 1"/></material>
    </visual>
    <visual>
        <origin xyz="0 0.0425 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.055" length="0.085"/></geometry>
        <material name="madar_joint"><color rgba="0.20 0.22 0.25 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0 0.01" rpy="0 0 0"/>
        <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
    <collision>
        <origin xyz="0 0.0425 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.055" length="0.085"/></geometry>
    </collision>
  </link>
  <joint name="right_shoulder_lift_joint" type="revolute">
    <parent link="right_shoulder_link"/>
    <child link="right_upper_arm_link"/>
    <origin xyz="0 0.13585 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="3.141593" effort="150" velocity="3.15"/>
  </joint>
  <!-- link 15: right upper arm: shoulder lift about y, 0.425 long, straight up at 0 -->
  <link name="right_upper_arm_link">
    <visual>
        <origin xyz="0 0.0075 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.055" length="0.105"/></geometry>
        <material name="madar_arm"><color rgba="0.55 0.70 0.85 1"/></material>
    </visual>
    <visual>
        <origin xyz="0 0 0.2125" rpy="0 0 0"/>
        <geometry><cylinder radius="0.045" length="0.3"/></geometry>
        <material name="madar_arm"><color rgba="0.55 0.70 0.85 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0.0075 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.055" length="0.105"/></geometry>
    </collision>
    <collision>
        <origin xyz="0 0 0.2125" rpy="0 0 0"/>
        <geometry><cylinder radius="0.045" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="right_elbow_joint" type="revolute">
    <parent link="right_upper_arm_link"/>
    <child link="right_forearm_link"/>
    <origin xyz="0 -0.1197 0.425" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="3.141593" effort="150" velocity="3.15"/>
  </joint>
  <!-- link 16: right forearm: elbow about y, 0.39225 long -->
  <link name="right_forearm_link">
    <visual>
        <origin xyz="0 0 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.05" length="0.1"/></geometry>
        <material name="madar_arm"><color rgba="0.55 0.70 0.85 1"/></material>
    </visual>
    <visual>
        <origin xyz="0 0 0.205" rpy="0 0 0"/>
        <geometry><cylinder radius="0.038" length="0.3"/></geometry>
        <material name="madar_arm"><color rgba="0.55 0.70 0.85 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.05" length="0.1"/></geometry>
    </collision>
    <collision>
        <origin xyz="0 0 0.205" rpy="0 0 0"/>
        <geometry><cylinder radius="0.038" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="right_wrist_1_joint" type="revolute">
    <parent link="right_forearm_link"/>
    <child link="right_wrist_1_link"/>
    <origin xyz="0 0 0.39225" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="3.141593" effort="28" velocity="3.2"/>
  </joint>
  <!-- link 17: right wrist 1 about y -->
  <link name="right_wrist_1_link">
    <visual>
        <origin xyz="0 0.0025 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.04" length="0.095"/></geometry>
        <material name="madar_joint"><color rgba="0.20 0.22 0.25 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0.0025 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.04" length="0.095"/></geometry>
    </collision>
  </link>
  <joint name="right_wrist_2_joint" type="revolute">
    <parent link="right_wrist_1_link"/>
    <child link="right_wrist_2_link"/>
    <origin xyz="0 0.093 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141593" upper="3.141593" effort="28" velocity="3.2"/>
  </joint>
  <!-- link 18: right wrist 2 about z -->
  <link name="right_wrist_2_link">
    <visual>
        <origin xyz="0 0 0.0075" rpy="0 0 0"/>
        <geometry><cylinder radius="0.04" length="0.095"/></geometry>
        <material name="madar_joint"><color rgba="0.20 0.22 0.25 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0 0.0075" rpy="0 0 0"/>
        <geometry><cylinder radius="0.04" length="0.095"/></geometry>
    </collision>
  </link>
  <joint name="right_wrist_3_joint" type="revolute">
    <parent link="right_wrist_2_link"/>
    <child link="right_wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="3.141593" effort="28" velocity="3.2"/>
  </joint>
  <!-- link 19: right wrist 3 about y (the tool flange is 0.0823 along y) -->
  <link name="right_wrist_3_link">
    <visual>
        <origin xyz="0 0.0175 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.04" length="0.11"/></geometry>
        <material name="madar_joint"><color rgba="0.20 0.22 0.25 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0.0175 0" rpy="1.570796 0 0"/>
        <geometry><cylinder radius="0.04" length="0.11"/></geometry>
    </collision>
  </link>
  <joint name="right_palm_joint" type="fixed">
    <parent link="right_wrist_3_link"/>
    <child link="right_palm_link"/>
    <origin xyz="0 0.0823 0" rpy="-1.570796 0 0"/>
  </joint>
  <!-- link 20: right gripper palm on the flange: z = approach, y = closing direction -->
  <link name="right_palm_link">
    <visual>
        <origin xyz="0 0 0.025" rpy="0 0 0"/>
        <geometry><box size="0.06 0.14 0.05"/></geometry>
        <material name="madar_grip"><color rgba="0.15 0.15 0.15 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0 0.025" rpy="0 0 0"/>
        <geometry><box size="0.06 0.14 0.05"/></geometry>
    </collision>
  </link>
  <joint name="right_finger_a_joint" type="prismatic">
    <parent link="right_palm_link"/>
    <child link="right_finger_a_link"/>
    <origin xyz="0 0.005 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.05" effort="40" velocity="0.1"/>
  </joint>
  <!-- link 21: right finger a: prismatic along +y of the palm, 0 (closed) .. 0.05 (open) -->
  <link name="right_finger_a_link">
    <visual>
        <origin xyz="0 0.006 0.035" rpy="0 0 0"/>
        <geometry><box size="0.04 0.012 0.07"/></geometry>
        <material name="madar_grip"><color rgba="0.15 0.15 0.15 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0.006 0.035" rpy="0 0 0"/>
        <geometry><box size="0.04 0.012 0.07"/></geometry>
    </collision>
  </link>
  <joint name="right_finger_b_joint" type="prismatic">
    <parent link="right_palm_link"/>
    <child link="right_finger_b_link"/>
    <origin xyz="0 -0.005 0.05" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.05" effort="40" velocity="0.1"/>
  </joint>
  <!-- link 22: right finger b: prismatic along -y of the palm (couple it with finger a in the .cntr; mimic is ignored) -->
  <link name="right_finger_b_link">
    <visual>
        <origin xyz="0 -0.006 0.035" rpy="0 0 0"/>
        <geometry><box size="0.04 0.012 0.07"/></geometry>
        <material name="madar_grip"><color rgba="0.15 0.15 0.15 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 -0.006 0.035" rpy="0 0 0"/>
        <geometry><box size="0.04 0.012 0.07"/></geometry>
    </collision>
  </link>
  <joint name="right_tool_joint" type="fixed">
    <parent link="right_palm_link"/>
    <child link="right_tool_link"/>
    <origin xyz="0 0 0.095" rpy="0 0 0"/>
  </joint>
  <!-- link 23: right TOOL (attach link): frame at the grasp point between the fingertips; its only geometry is a 1 cm marker buried inside the palm -->
  <link name="right_tool_link">
    <visual>
        <origin xyz="0 0 -0.07" rpy="0 0 0"/>
        <geometry><box size="0.01 0.01 0.01"/></geometry>
        <material name="madar_tool"><color rgba="1 0.5 0 1"/></material>
    </visual>
    <collision>
        <origin xyz="0 0 -0.07" rpy="0 0 0"/>
        <geometry><box size="0.01 0.01 0.01"/></geometry>
    </collision>
  </link>
</robot>
