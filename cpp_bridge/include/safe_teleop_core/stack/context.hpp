// What every task and constraint of the stack reads in a step (ROS-free core).
//
// The controller builds one StackContext per step after updating the kinematic model and the
// collision model at the measured q; tasks and constraints only read it. QP variables are the
// "active" dofs (a subset of q, see Controller::activeMask): every (A, b) and (G, h) of the
// stack has one column per active dof, in the order of `active`.
#pragma once

#include "safe_teleop_core/controller_params.hpp"
#include "safe_teleop_core/kinematics.hpp"

#include <Eigen/Dense>

#include <vector>

namespace safe_teleop {

class CollisionModel;

// Per-dof bounds of the controller (size dof(), after margin and scale).
struct JointBounds {
  Eigen::VectorXd q_lower, q_upper;  // position limits (rad or m; +-inf when unlimited)
  Eigen::VectorXd v_max;             // velocity limits (rad/s or m/s)
  Eigen::VectorXd q_nominal;         // the postural target (rad or m)
};

struct StackContext {
  const KinematicModel& model;        // updated to q
  const ControllerParams& params;
  const Eigen::VectorXd& q;           // measured q (size dof)
  double dt;                          // control period (s)
  double horizon;                     // H = max(dt, command_horizon_s): commanded point q + qdot H (s)
  const std::vector<int>& active;     // dof index of each QP variable
  const JointBounds& bounds;
  const Eigen::VectorXd& qdot_prev;   // last commanded qdot (size dof; 0 after a failure)
  const ArmReference* references;     // [left, right]: targets (a held arm: its latched pose)
  const int* ee_links;                // [left, right]: link indices of the end effectors
  const CollisionModel& collision;    // distances at q (updated before the constraints)
};

// What a task or constraint may read when it is built (once, from the configuration).
struct StackSetup {
  const KinematicModel& model;
  const ControllerParams& params;
};

}  // namespace safe_teleop
