# Whole-body QP controller of the bridge (safe_teleop_bridge node and the pybind module).
# Loaded by roslaunch (bridge.launch, into the node's private namespace) and by
# safe_teleop.controller.load_params (Python). Units in the comments; frames: world.
controller:
  use_base: false                # the planar virtual base (x, y, yaw) moves (omni base) (bool)
  use_head: false                # head_1/head_2 are QP variables (bool)
  left_ee_link: hand_left_grasping_frame    # frame tracking the left reference (URDF link)
  right_ee_link: hand_right_grasping_frame  # frame tracking the right reference (URDF link)
  weight_left: 1.0               # level-1 task weight of the left arm (-)
  weight_right: 1.0              # level-1 task weight of the right arm (-)
  orientation_weight: 0.5        # weight of the angular rows relative to the linear ones (m^2)
  gain_position: 5.0             # K_C, position error feedback (1/s)
  gain_orientation: 5.0          # K_C, orientation error feedback (1/s)
  max_position_error_m: 0.10     # the fed-back position error is saturated to this (m)
  max_orientation_error_rad: 0.5 # the fed-back orientation error is saturated to this (rad)
  damping_level1: 0.001          # level-1 damping lambda_1 on ||qdot||^2 (-)
  hold_weight_scale: 10.0        # a held (disengaged) arm's task weight = its weight x this (-)
  posture_gain: 1.0              # postural task gain toward q_nominal (1/s)
  posture_weight: 1.0            # weight of the postural rows of torso/arms/head (-)
  posture_weight_base: 0.0       # weight of the postural rows of the base (-)
  damping_level2: 0.01           # level-2 damping lambda_2 on ||qdot||^2 (-)
  velocity_scale: 1.0            # fraction of the URDF joint velocity limits used (-)
  position_margin: 0.02          # stay this far inside the joint position limits (rad or m)
  base_linear_velocity_max: 0.5  # base velocity bound per world axis (m/s)
  base_angular_velocity_max: 1.0 # base yaw rate bound (rad/s)
  avoidance: true                # self- and obstacle-collision constraints on (bool)
  d_influence_m: 0.15            # d_i: pairs closer than this become constraints (m)
  d_safety_m: 0.03               # d_s: distance the velocity damping never lets a pair cross (m)
  # self_d_safety_m: 0.01        # d_s of the robot's own pairs (m); unset = d_safety_m
  epsilon: 0.5                   # velocity damping gain eps (-), in (0, 1]
  max_pairs: 40                  # most constraint rows kept, closest first (-)
  max_separation_velocity_mps: 0.1  # a pair already inside d_s is asked to separate at most this fast (m/s)
  max_recovery_depth_m: 0.10     # only pairs at most this deep inside get the cap and the relaxation; deeper: stop (m)
  violation_weight: 10000.0      # infeasible level 1: penalty on the slack of the rows inside d_s (-, slack in m/s)
  command_horizon_s: 0.1         # H: rows written over it, q + qdot H checked exactly (s; the node sets it to node/trajectory_lead_s)
  command_check_tolerance_m: 0.0005  # the checked point may be this much closer than d_s (linearisation) (m)
  max_joint_acceleration: 10.0   # speed-up bound per dof (rad/s^2, m/s^2; 0 = off); slowing down is never bound
  max_feedforward_linear_mps: 0.5    # reference feedforward twist saturated to this (m/s)
  max_feedforward_angular_radps: 1.5 # (rad/s)
  # The stack (docs/controller.md, "Stack"): task types per priority level (level 1 first), the
  # constraint types of every level, the QP back end. Gaze (head camera toward the hands; needs
  # use_head): level 2 = [posture, gaze].
  stack_levels: [[cartesian_left, cartesian_right], [posture]]
  stack_constraints: [joint_position_limits, joint_velocity_limits, joint_acceleration_limits,
                      self_collision_damping, obstacle_damping, certified_command]
  qp_backend: eiquadprog
  task_options: {gaze.link: xtion_rgb_optical_frame, gaze.axis: [0, 0, 1], gaze.gain: 2.0,
                 gaze.weight: 100.0, gaze.target: hands}  # gain 1/s; target: hands or [x, y, z] (m, world)
  q_nominal:                     # postural task target (rad, torso m); missing joints: mid-range
    torso_lift_joint: 0.15       # m
    arm_left_1_joint: 0.37       # rad
    arm_left_2_joint: -0.17      # rad
    arm_left_3_joint: 1.49       # rad
    arm_left_4_joint: 1.98       # rad
    arm_left_5_joint: 0.02       # rad
    arm_left_6_joint: -0.10      # rad
    arm_left_7_joint: 0.23       # rad
    arm_right_1_joint: 0.37      # rad
    arm_right_2_joint: -0.17     # rad
    arm_right_3_joint: 1.49      # rad
    arm_right_4_joint: 1.98      # rad
    arm_right_5_joint: 0.02      # rad
    arm_right_6_joint: -0.10     # rad
    arm_right_7_joint: 0.23      # rad
    head_1_joint: 0.0            # rad
    head_2_joint: 0.0            # rad
node:
  rate_hz: 500.0                 # control rate, closed loop on /joint_states (Hz)
  status_rate_hz: 50.0           # ControllerStatus rate (Hz)
  marker_rate_hz: 10.0           # MarkerArray rate (Hz)
  realtime_priority: 0           # > 0: the control thread runs SCHED_FIFO at this priority, where permitted (1-99, 0 = off)
  command_timeout_s: 0.25        # a reference older than this stops the arms (s)
  joint_state_timeout_s: 1.0     # no /joint_states this long before start: HALT_STALE_JOINT_STATE, keep waiting (s)
  joint_state_stale_s: 0.5       # after start: no /joint_states this long -> hold (HALT_STALE_JOINT_STATE) (s)
  integration_tolerance: 0.2     # |q_integration - q_measured| within this: continue from the command, else from the measurement (rad or m)
  max_tracking_error: 0.5        # beyond this: HALT_TRACKING_DIVERGED, hold the measured pose (rad or m)
  divergence_resume_s: 0.25      # resume after this long back within integration_tolerance of the hold point (s)
  tracking_latency_s: 0.2        # a measurement is compared with the commands of this window before its stamp (s)
  divergence_window_s: 2.0       # the commanded-vs-measured mismatch is forgotten over this time (leak) (s)
  max_reference_jump_m: 0.25     # a reference this far from the previous one is dropped (m)
  trajectory_lead_s: 0.1         # time_from_start of the single JointTrajectory point, = controller/command_horizon_s (s)
  # world_frame (frame of the references and obstacles, tf2): not set here, so the node uses the
  # global /safe_teleop/world_frame (config/robot.yaml: odom), else "world"; ~node/world_frame wins.
  obstacle_d_safety_m:           # own safety distance of these CollisionObject ids (m); others: d_safety_m
    support_surface: 0.01        # m
    support_board: 0.01          # m: a shelf board over it (support_surface_node, furniture)
    support_back: 0.01           # m: a shelf's back panel behind it
