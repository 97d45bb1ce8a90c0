<?xml version="1.0"?>
<!-- The simulated robot (thesis §1.2.1, §6.6): a 6-d.o.f. arm with UR5-like link lengths and
     limits, a flange, and a parallel-jaw gripper whose fingers close along the tcp frame's X.
     Our own model (docs/sim.md, "The robot model"). Collision shapes are boxes and cylinders;
     inertias are those of solid cylinders and boxes of the given masses. The `tcp` link is the
     calibration's end-effector frame e: midway between the fingertips, Z along the approach. -->
<robot name="agarre_arm">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.0445"/>
      <mass value="4.0"/>
      <inertia ixx="0.008265" ixy="0" ixz="0" iyy="0.008265" iyz="0" izz="0.01125"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0445"/>
      <geometry><cylinder radius="0.075" length="0.089"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_pan" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.089"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.967" upper="2.967" velocity="3.15" effort="150"/>
  </joint>
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 0.068 0"/>
      <mass value="3.7"/>
      <inertia ixx="0.00903" ixy="0" ixz="0" iyy="0.00666" iyz="0" izz="0.00903"/>
    </inertial>
    <collision>
      <origin xyz="0 0.068 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.136"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_lift" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0.136 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1" upper="0.2" velocity="3.15" effort="150"/>
  </joint>
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="0.2125 0 0"/>
      <mass value="8.4"/>
      <inertia ixx="0.01225" ixy="0" ixz="0" iyy="0.13256" iyz="0" izz="0.13256"/>
    </inertial>
    <collision>
      <origin xyz="0.2125 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.054" length="0.31"/></geometry>
    </collision>
  </link>

  <joint name="elbow" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0.425 -0.12 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.8" upper="2.8" velocity="3.15" effort="150"/>
  </joint>
  <link name="forearm_link">
    <inertial>
      <origin xyz="0.196 0 0"/>
      <mass value="2.3"/>
      <inertia ixx="0.00184" ixy="0" ixz="0" iyy="0.03037" iyz="0" izz="0.03037"/>
    </inertial>
    <collision>
      <origin xyz="0.196 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.30"/></geometry>
    </collision>
  </link>

  <joint name="wrist_1" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="0.392 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" velocity="3.2" effort="28"/>
  </joint>
  <link name="wrist_1_link">
    <inertial>
      <origin xyz="0 0.0545 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.001668" ixy="0" ixz="0" iyy="0.00096" iyz="0" izz="0.001668"/>
    </inertial>
    <collision>
      <origin xyz="0 0.0545 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.04" length="0.06"/></geometry>
    </collision>
  </link>

  <joint name="wrist_2" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0.109 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-3.1416" upper="3.1416" velocity="3.2" effort="28"/>
  </joint>
  <link name="wrist_2_link">
    <inertial>
      <origin xyz="0 0 -0.0475"/>
      <mass value="1.2"/>
      <inertia ixx="0.0013825" ixy="0" ixz="0" iyy="0.0013825" iyz="0" izz="0.00096"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.0475"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
    </collision>
  </link>

  <joint name="wrist_3" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 -0.095"/>
    <axis xyz="1 0 0"/>
    <limit lower="-6.2832" upper="6.2832" velocity="3.2" effort="28"/>
  </joint>
  <link name="wrist_3_link">
    <inertial>
      <origin xyz="0.041 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.00024" iyz="0" izz="0.00024"/>
    </inertial>
    <collision>
      <origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.06"/></geometry>
    </collision>
  </link>

  <!-- The tool flange: Z along the wrist_3 axis, out of the wrist. -->
  <joint name="flange_mount" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="flange"/>
    <origin xyz="0.082 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="flange"/>

  <!-- The parallel-jaw gripper. Palm frame = flange frame; the fingers slide along the palm's X
       (each joint coordinate is the half opening: 0 closed, 0.05 open, width = 2 q). -->
  <joint name="gripper_mount" type="fixed">
    <parent link="flange"/>
    <child link="palm"/>
    <origin xyz="0 0 0"/>
  </joint>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.015"/>
      <mass value="0.4"/>
      <inertia ixx="0.0001133" ixy="0" ixz="0" iyy="0.000683" iyz="0" izz="0.000737"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.015"/>
      <geometry><box size="0.14 0.05 0.03"/></geometry>
    </collision>
  </link>

  <joint name="finger_left_joint" type="prismatic">
    <parent link="palm"/>
    <child link="finger_left"/>
    <origin xyz="0 0 0.03"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.05" velocity="0.2" effort="20"/>
  </joint>
  <link name="finger_left">
    <inertial>
      <origin xyz="0.005 0 0.03"/>
      <mass value="0.05"/>
      <inertia ixx="1.667e-5" ixy="0" ixz="0" iyy="1.542e-5" iyz="0" izz="2.083e-6"/>
    </inertial>
    <collision>
      <origin xyz="0.005 0 0.03"/>
      <geometry><box size="0.01 0.02 0.06"/></geometry>
    </collision>
  </link>

  <joint name="finger_right_joint" type="prismatic">
    <parent link="palm"/>
    <child link="finger_right"/>
    <origin xyz="0 0 0.03"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.05" velocity="0.2" effort="20"/>
  </joint>
  <link name="finger_right">
    <inertial>
      <origin xyz="-0.005 0 0.03"/>
      <mass value="0.05"/>
      <inertia ixx="1.667e-5" ixy="0" ixz="0" iyy="1.542e-5" iyz="0" izz="2.083e-6"/>
    </inertial>
    <collision>
      <origin xyz="-0.005 0 0.03"/>
      <geometry><box size="0.01 0.02 0.06"/></geometry>
    </collision>
  </link>

  <!-- The end-effector frame e of the calibration: midway between the fingertips. -->
  <joint name="tcp_mount" type="fixed">
    <parent link="palm"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.09"/>
  </joint>
  <link name="tcp"/>
</robot>
