# The robot, for every node and for `safe-teleop doctor --live`: load it first, into /safe_teleop
#   rosparam load $(rospack find safe_teleop)/config/robot.yaml /safe_teleop
# TIAGo++ with Hey5 hands and a fixed base (config/robot_pal_gripper.yaml: PAL grippers).
# Frames are tf frames of the robot's URDF; topics are the robot's ros_control controllers.
# Checked against /robot_description by `safe-teleop fit-capsules --from-param` and
# `generate-pairs --from-param`: a missing link or joint is named and stops them (exit 2).
world_frame: odom              # the shared world frame (safe_teleop.frames): the mobile base
                               # controller publishes odom -> base_footprint; `world` is the twin's
robot:
  end_effector: hey5
  base_frame: base_footprint
  ee_links:                    # frames tracking the references: the recipe copies them to the
                               # bridge's controller/{left,right}_ee_link and vr_node's tool_frames
    left: hand_left_grasping_frame
    right: hand_right_grasping_frame
  # The bridge reads controllers, optional_controllers, command_topic, base_command_topic and
  # base_frame from here (/safe_teleop/robot/*, or its own ~robot/*), checked at start: every
  # joint a controller names must be a joint of the QP, none in two controllers, and every joint
  # that moves in the QP must be in one.
  controllers:                 # JointTrajectory controllers the bridge commands: name -> joints
    arm_left_controller: [arm_left_1_joint, arm_left_2_joint, arm_left_3_joint, arm_left_4_joint,
                          arm_left_5_joint, arm_left_6_joint, arm_left_7_joint]
    arm_right_controller: [arm_right_1_joint, arm_right_2_joint, arm_right_3_joint,
                           arm_right_4_joint, arm_right_5_joint, arm_right_6_joint,
                           arm_right_7_joint]
    torso_controller: [torso_lift_joint]
  optional_controllers:        # commanded only when enabled (bridge.yaml use_head / use_base)
    head_controller: [head_1_joint, head_2_joint]
  command_topic: "/{controller}/command"   # trajectory_msgs/JointTrajectory topic of each
  base_command_topic: /mobile_base_controller/cmd_vel  # geometry_msgs/Twist of the base (use_base)
  gripper_controllers: {left: hand_left_controller, right: hand_right_controller}
