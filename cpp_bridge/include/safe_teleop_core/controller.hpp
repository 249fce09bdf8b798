// Whole-body velocity controller of the TIAGo++ (ROS-free core).
//
// Controller::step(q, dt) = update the model (kinematics and capsules at q, held arms
// latched) -> update the tasks and the constraints of the stack -> solve the stack -> certify
// the commanded point. The stack (stack/stack.hpp, OpenSoT style) is composed from
// ControllerParams::stack_levels / stack_constraints; by default:
//   level 1: cartesian_left, cartesian_right (stack/cartesian_task.hpp): 6-DoF end-effector
//            velocity tasks with soft priority, plus damping lambda_1 ||qdot||^2;
//   level 2: posture (stack/postural_task.hpp) in the null space of level 1, plus lambda_2;
//            optional: gaze (stack/gaze_task.hpp), the head camera toward a target;
//   constraints on every level: joint position limits over H, joint velocity limits,
//            acceleration bounds (a stop always allowed), self-collision and obstacle damping
//            n^T (J_a - J_b) qdot <= eps (d - d_s) / H  (stack/*.hpp), H = max(dt,
//            command_horizon_s): the horizon of the commanded point q + qdot H,
//   then the certified command (stack/command_certifier.hpp): q + qdot H checked with exact
//            distances, qdot scaled down until it passes.
// Failure (bad input, NaN, infeasible QP) => qdot = 0 and a status saying why.
#pragma once

#include "safe_teleop_core/collision.hpp"
#include "safe_teleop_core/controller_params.hpp"
#include "safe_teleop_core/kinematics.hpp"
#include "safe_teleop_core/qp.hpp"
#include "safe_teleop_core/stack/collision_model.hpp"
#include "safe_teleop_core/stack/command_certifier.hpp"
#include "safe_teleop_core/stack/stack.hpp"

#include <Eigen/Dense>

#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace safe_teleop {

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
  // Dofs held at a position limit: qdot at the joint_position_limits bound (q + qdot H at the
  // limit, within 1e-6) at the solution. What stops a hand whose reference is out of reach.
  std::vector<std::string> limiting_joints;
  std::vector<PairInfo> pairs;            // every pair evaluated this step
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
  Eigen::VectorXd lowerLimits() const { return bounds_.q_lower; }
  Eigen::VectorXd upperLimits() const { return bounds_.q_upper; }
  Eigen::VectorXd velocityLimits() const { return bounds_.v_max; }
  Eigen::VectorXd nominalPosture() const { return bounds_.q_nominal; }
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
  // Capsules an obstacle does not apply to: every capsule whose name matches one of the
  // fnmatch(3) patterns has no pair with it (no damping row, no distance, not certified), e.g.
  // the gripper for an object it may touch. Empty: every capsule (the default). setObstacle of
  // the id clears it (call this after). Throws std::invalid_argument on an unknown obstacle or
  // a pattern that matches no capsule.
  void setObstacleExcludedCapsules(const std::string& id,
                                   const std::vector<std::string>& patterns);
  std::vector<std::string> obstacleExcludedCapsules(const std::string& id) const;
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
  // The last QP of a level (1-based; an empty problem for a level that was not solved).
  const QpProblem& lastQp(int level) const { return stack_->problem(level); }
  const std::vector<CapsuleSpec>& capsules() const { return collision_.capsuleSpecs(); }
  // The stack as composed from the configuration: task types per level, constraint types.
  const Stack& stack() const { return *stack_; }
  std::vector<std::pair<std::string, std::string>> selfPairs() const;

 private:
  StepResult stepImpl(const Eigen::VectorXd& q, double dt);
  void latchHeldArms();

  KinematicModel model_;
  ControllerParams params_;
  CollisionModel collision_;
  std::unique_ptr<Stack> stack_;
  const Constraint* position_limits_ = nullptr;  // stack_'s joint_position_limits, if any
  bool self_rows_ = false, obstacle_rows_ = false;  // the stack's damping constraints (fixed)
  CommandCertifier certifier_;
  ArmReference ref_[2];
  bool latched_[2] = {false, false};
  int ee_link_[2] = {-1, -1};
  JointBounds bounds_;
  std::vector<int> active_;  // dof indices that are QP variables
  Eigen::VectorXd q_;        // last q
  Eigen::VectorXd qdot_prev_;  // last commanded qdot (0 after a failure): acceleration limits
};

}  // namespace safe_teleop
