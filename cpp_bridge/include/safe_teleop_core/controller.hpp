// Whole-body velocity controller of the TIAGo++ (ROS-free core).
//
// Stack (OpenSoT style, two levels, each a dense QP in qdot):
//   level 1: two soft-priority 6-DoF end-effector velocity tasks
//            xdot* = [v_r; w_r] + K_C e (position + quaternion orientation error), weights per
//            arm, plus a small damping lambda_1 ||qdot||^2;
//   level 2: a postural task toward q_nominal solved in the null space of level 1
//            (qdot = qdot_1 + N z, N an orthonormal basis of ker A_1), so it cannot change the
//            level-1 task velocities, plus damping lambda_2.
//   constraints on both levels: joint position limits as velocity bounds over H, joint
//            velocity limits, acceleration bounds (a stop always allowed), and velocity damping
//            for self- and obstacle pairs with d < d_i:
//            n^T (J_a - J_b) qdot <= eps (d - d_s) / H   (J_b = 0 for obstacles),
//            H = max(dt, command_horizon_s): the horizon of the commanded point q + qdot H,
//            which is then checked with exact distances (qdot scaled down until it passes).
// Failure (bad input, NaN, infeasible QP) => qdot = 0 and a status saying why.
#pragma once

#include "safe_teleop_core/collision.hpp"
#include "safe_teleop_core/kinematics.hpp"
#include "safe_teleop_core/qp.hpp"

#include <Eigen/Dense>

#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>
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

struct PairInfo {
  std::string a;  // capsule name
  std::string b;  // capsule name, or "obstacle:<id>"
  bool obstacle = false;
  double distance = 0.0;  // m, signed
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero();  // world (m)
  Eigen::Vector3d point_b = Eigen::Vector3d::Zero();
  bool in_qp = false;     // d < d_i and kept: a constraint row
  bool active = false;    // the row is tight at the solution (within 1e-6)
};

struct StepResult {
  Eigen::VectorXd qdot;     // size dof(): rad/s or m/s; base part in the world frame
  std::string status;       // "ok", "idle", "bad_input", "qp_infeasible", "qp_failed", "nan"
  std::string message;      // human-readable reason when not ok
  std::string qp_status;    // the solver's word for level 1 (and level 2 if it differs)
  double step_time_us = 0;  // whole step: kinematics, distances, both QPs
  double kinematics_us = 0, distances_us = 0, qp1_us = 0, qp2_us = 0;
  double step_cpu_us = 0;   // CPU time of this thread for the step (excludes preemption)
  int distance_queries = 0; // capsule-obstacle narrow-phase queries (after the broad phase)
  double min_self_distance_m = 0;      // smallest capsule-capsule distance (m)
  double min_obstacle_distance_m = 0;  // smallest capsule-obstacle distance (m); inf if none;
                                       // exact below d_i, a lower bound above it
  int constraint_rows = 0;
  int relaxed_rows = 0;     // damping rows made soft because the hard QP was infeasible
  int dropped_pairs = 0;    // pairs closer than d_i left out beyond max_pairs (the farthest ones)
  // The certified command: q_command = q + qdot * command_horizon_s (what the node publishes),
  // checked with exact distances; command_scale in [0, 1] is the factor qdot was scaled by so
  // that it passed (1: untouched); min_command_margin_m: the smallest distance minus required
  // distance over the checked pairs at q_command (inf when nothing was checked).
  Eigen::VectorXd q_command;
  double command_horizon_s = 0;
  double command_scale = 1.0;
  double min_command_margin_m = 0;
  double certify_us = 0;
  std::vector<std::string> active_pairs;  // "a|b" of the rows in the QP
  std::vector<PairInfo> pairs;            // every pair evaluated this step
};

// The last QP of a level, for inspection and for checking against another solver.
struct QpProblem {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd G;
  Eigen::VectorXd h;
  Eigen::VectorXd x;
  std::string status;
};

// Self-collision pairs from glob patterns (fnmatch(3) on capsule names): every capsule matching
// pattern A against every capsule matching pattern B, minus capsules on the same link, minus the
// pairs matching an `exclude` pattern pair (either order). Deduplicated, in a stable order.
std::vector<std::pair<std::string, std::string>> expandPairPatterns(
    const std::vector<CapsuleSpec>& capsules,
    const std::vector<std::pair<std::string, std::string>>& patterns,
    const std::vector<std::pair<std::string, std::string>>& exclude);

class Controller {
 public:
  Controller(const std::string& urdf_xml, const ControllerParams& params,
             const std::vector<CapsuleSpec>& capsules,
             const std::vector<std::pair<std::string, std::string>>& self_pairs);

  const KinematicModel& model() const { return model_; }
  std::vector<std::string> jointNames() const { return model_.dofNames(); }
  int dof() const { return model_.dof(); }
  const ControllerParams& params() const { return params_; }
  // Position / velocity bounds used for each dof (after margin and scale).
  Eigen::VectorXd lowerLimits() const { return q_lower_; }
  Eigen::VectorXd upperLimits() const { return q_upper_; }
  Eigen::VectorXd velocityLimits() const { return v_max_; }
  Eigen::VectorXd nominalPosture() const { return q_nominal_; }
  // Dofs that move ("active"): base when use_base, head when use_head, all controlled joints.
  std::vector<bool> activeMask() const;

  // Hold semantics (docs/controller.md, "Hold"):
  //  * an engaged reference is the arm's target (pose + feedforward twist);
  //  * a disengaged reference releases an engaged arm: from the next step it holds the pose it
  //    has then (measured), with zero twist; for an arm already held it changes nothing (its
  //    pose is never a target);
  //  * holdArm() orders the same for a bad, jumped, stale or unresolvable reference: an engaged
  //    arm holds its current measured pose, a held arm keeps its hold.
  // arm: "left" or "right". Throws std::invalid_argument on a bad arm or non-finite input
  // (the stored reference is unchanged then).
  void setReference(const std::string& arm, const ArmReference& reference);
  void holdArm(const std::string& arm);
  bool armEngaged(const std::string& arm) const;
  // The held target (world) of a disengaged arm once latched; the target of an engaged arm.
  Eigen::Isometry3d heldPose(const std::string& arm) const;
  void clearReferences();
  // Forget the last commanded velocity (the acceleration bounds start from rest): after a halt.
  void resetMotion() { qdot_prev_.setZero(); }
  // d_safety_m: this obstacle's own safety distance (m, in [0, d_influence_m)); NaN (the
  // default) means the global params().d_safety_m. Throws std::invalid_argument otherwise.
  void setObstacle(const std::string& id, const std::vector<Eigen::Vector3d>& vertices_world,
                   const std::vector<Eigen::Vector3i>& triangles,
                   double d_safety_m = std::numeric_limits<double>::quiet_NaN());
  // The same with an obstacle built (and validated) by the caller, e.g. on another thread, so
  // that handing it over is a map insertion.
  void setObstacle(const std::string& id, std::unique_ptr<ConvexObstacle> obstacle,
                   double d_safety_m = std::numeric_limits<double>::quiet_NaN());
  // The safety distance used for an obstacle (m): its own, or the global d_s.
  double obstacleSafetyDistance(const std::string& id) const;
  bool removeObstacle(const std::string& id);
  void clearObstacles();
  std::vector<std::string> obstacleIds() const;
  const ConvexObstacle* obstacle(const std::string& id) const;
  void setAvoidance(bool on) { params_.avoidance = on; }
  bool avoidance() const { return params_.avoidance; }
  void setUseBase(bool on);

  StepResult step(const Eigen::VectorXd& q, double dt);

  // Geometry at q (world): capsules as (name, a, b, radius).
  struct CapsuleWorld {
    std::string name;
    std::string link;
    Eigen::Vector3d a, b;
    double radius;
  };
  std::vector<CapsuleWorld> capsulesAt(const Eigen::VectorXd& q);
  Eigen::Isometry3d linkPose(const Eigen::VectorXd& q, const std::string& link);
  Matrix6Xd linkJacobian(const Eigen::VectorXd& q, const std::string& link);
  const QpProblem& lastQp(int level) const { return level == 1 ? qp1_ : qp2_; }
  const std::vector<CapsuleSpec>& capsules() const { return capsules_; }
  std::vector<std::pair<std::string, std::string>> selfPairs() const;

 private:
  struct Capsule {
    CapsuleSpec spec;
    int link;
    Eigen::Vector3d a, b;  // world, updated each step
  };
  struct Row {
    double distance;
    int capsule_a;
    int capsule_b;  // -1 for an obstacle
    Eigen::Vector3d point_a, point_b, normal;
    size_t pair_index;
    double d_safety;  // m: the pair's safety distance
  };
  StepResult stepImpl(const Eigen::VectorXd& q, double dt);
  void updateCapsules();
  void latchHeldArms();
  // Smallest (distance - required) over the pairs at q (model updated to q): required =
  // min(pair d_s, d_now) - command_check_tolerance_m, d_now from the step's pairs.
  double commandMargin(const Eigen::VectorXd& q, const std::vector<double>& self_now,
                       const std::vector<std::vector<double>>& obstacle_now);

  KinematicModel model_;
  ControllerParams params_;
  std::vector<Capsule> caps_;
  std::vector<CapsuleSpec> capsules_;
  std::vector<std::pair<int, int>> self_pairs_;
  std::map<std::string, std::unique_ptr<ConvexObstacle>> obstacles_;
  std::map<std::string, double> obstacle_d_safety_;  // own d_s of an obstacle (m), if any
  ArmReference ref_[2];
  bool latched_[2] = {false, false};
  int ee_link_[2] = {-1, -1};
  Eigen::VectorXd q_lower_, q_upper_, v_max_, q_nominal_;
  std::vector<int> active_;  // dof indices that are QP variables
  Eigen::VectorXd q_;        // last q
  Eigen::VectorXd qdot_prev_;  // last commanded qdot (0 after a failure): acceleration limits
  DenseQpSolver solver1_, solver1r_, solver2_;
  QpProblem qp1_, qp2_;
};

}  // namespace safe_teleop
