// Parameters of the whole-body controller and the reference of one arm (ROS-free core).
// Units: m, rad, s; every pose and twist in the world frame.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace safe_teleop {

struct ControllerParams {
  // Model.
  std::vector<std::string> controlled_joints;  // after the 3 base dofs; defaults: TIAGo++
  bool use_base = false;        // the planar virtual base moves (else its velocity is 0)
  bool use_head = false;        // head_1/head_2 move (else held)
  std::string left_ee_link = "hand_left_grasping_frame";
  std::string right_ee_link = "hand_right_grasping_frame";
  // Level 1.
  double weight_left = 1.0;            // task weight (-)
  double weight_right = 1.0;           // task weight (-)
  double orientation_weight = 0.5;     // relative weight of the angular rows (m^2 -> -)
  double gain_position = 5.0;          // K_C position (1/s)
  double gain_orientation = 5.0;       // K_C orientation (1/s)
  double max_position_error_m = 0.10;  // feedback error is saturated to this norm (m)
  double max_orientation_error_rad = 0.5;  // (rad)
  double damping_level1 = 1e-3;        // lambda_1 (-)
  // A held (disengaged) arm's task weight is its weight times this factor, so an engaged arm
  // that moves the torso does not drag the held hand along (-).
  double hold_weight_scale = 10.0;
  // Level 2.
  double posture_gain = 1.0;           // (1/s)
  double posture_weight = 1.0;         // weight of the postural rows of the arms/torso/head (-)
  double posture_weight_base = 0.0;    // weight of the postural rows of the base (-)
  double damping_level2 = 1e-2;        // lambda_2 (-)
  std::map<std::string, double> q_nominal;  // joint -> rad or m; missing joints: mid-range
  // Limits.
  double velocity_scale = 1.0;         // fraction of the URDF velocity limits used (-)
  double position_margin = 0.02;       // keep this far inside the position limits (rad or m)
  double base_linear_velocity_max = 0.5;    // (m/s), per world axis
  double base_angular_velocity_max = 1.0;   // (rad/s)
  // Collision avoidance (velocity damping).
  bool avoidance = true;
  double d_influence_m = 0.15;         // d_i: pairs closer than this enter the QP (m)
  double d_safety_m = 0.03;            // d_s: the distance never to cross (m)
  // d_s of the robot's own pairs (m, in [0, d_influence_m)); NaN = d_safety_m. The self
  // geometry is known exactly (the capsules contain the link meshes), so it needs no margin for
  // perception error; obstacles keep d_safety_m (or their own, setObstacle).
  double self_d_safety_m = std::numeric_limits<double>::quiet_NaN();
  // The d_s every self pair uses: self_d_safety_m, or d_safety_m where it is NaN (m).
  double selfSafetyDistance() const {
    return std::isnan(self_d_safety_m) ? d_safety_m : self_d_safety_m;
  }
  double epsilon = 0.5;                // damping gain eps (-), in (0, 1]
  int max_pairs = 40;                  // most constraint rows kept (closest first)
  // A pair already closer than d_s (an obstacle that arrived around a link, an overshoot) is
  // asked to separate at eps (d_s - d) / dt, capped to this speed (m/s), so the demand does not
  // grow with the rate (at 500 Hz a 45 mm violation would ask for 11 m/s).
  double max_separation_velocity_mps = 0.1;
  // Only pairs at most this deep inside an obstacle or another capsule (d >= -depth) get the cap
  // and the relaxation below; a deeper pair (an obstacle placed on the robot, a wrong frame)
  // keeps the uncapped row, so the QP is infeasible and the robot stops and says why (m).
  double max_recovery_depth_m = 0.10;
  // When the level-1 QP is infeasible, the rows of pairs closer than d_s become soft: slack s
  // with 0 <= s <= -rhs (the pair may not approach: n^T J qdot <= 0 stays hard) and cost
  // violation_weight * s^2 / 2 (s in m/s; quadratic only: a linear term made the arm race at
  // its velocity limits for a few um/s of extra separation); every other row stays hard. (-)
  double violation_weight = 1e4;
  // What is commanded is what was certified (docs/controller.md, "Certified command"):
  // the node publishes q + qdot * H (H = max(dt, command_horizon_s), its trajectory lead), so
  // the damping rows and the position-limit rows are written over H, and the point q + qdot H
  // is checked with exact distances after the solve; if any pair there is closer than
  // min(its d_s, its distance now) - command_check_tolerance_m, qdot is scaled down (bisection)
  // until none is. 0 = the control period dt (s).
  double command_horizon_s = 0.1;
  double command_check_tolerance_m = 0.0005;  // (m)
  // Acceleration limit of every active dof (rad/s^2, m/s^2; 0 = off): the speed may grow by at
  // most a dt per step, |qdot| toward 0 is never limited (a stop is always allowed), i.e.
  // qdot_j in [min(0, qdot_prev_j - a dt), max(0, qdot_prev_j + a dt)].
  double max_joint_acceleration = 10.0;
  // The feedforward twist of a reference is saturated to these norms (m/s, rad/s).
  double max_feedforward_linear_mps = 0.5;
  double max_feedforward_angular_radps = 1.5;

  // The stack (docs/controller.md, "Stack"): task types per priority level (level 1 first;
  // names of the task registry: cartesian_left, cartesian_right, posture, gaze, ...), the
  // constraint types applied to every level (joint_position_limits, joint_velocity_limits,
  // joint_acceleration_limits, self_collision_damping, obstacle_damping) and the post-solve
  // check certified_command, the QP back end, and per-task options "<task>.<key>" -> value
  // (text; each task parses its own). The defaults are the controller as it was before the
  // stack: two Cartesian tasks in level 1, the posture in level 2, every constraint.
  std::vector<std::vector<std::string>> stack_levels = {{"cartesian_left", "cartesian_right"},
                                                        {"posture"}};
  std::vector<std::string> stack_constraints = {
      "joint_position_limits", "joint_velocity_limits", "joint_acceleration_limits",
      "self_collision_damping", "obstacle_damping", "certified_command"};
  std::string qp_backend = "eiquadprog";
  std::map<std::string, std::string> task_options;

  static ControllerParams tiagoDefaults();
  // Throws std::invalid_argument naming the first bad value.
  void validate() const;
};

struct ArmReference {
  Eigen::Isometry3d T_world_ee = Eigen::Isometry3d::Identity();
  Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();  // [v (m/s); w (rad/s)]
  bool engaged = false;
  bool valid = false;
};

}  // namespace safe_teleop
