// The certified-command check, applied after the stack is solved (ROS-free core).
//
// The node publishes q_c = q + qdot H (H = max(dt, command_horizon_s)). The damping rows keep
// it outside d_s only to first order, so this check evaluates every pair at q_c exactly
// (CollisionModel::commandMargin): margin = min over pairs of d(q_c) - (min(d_s, d(q)) - tol),
// tol = command_check_tolerance_m. If margin < 0, qdot is scaled by the largest alpha in [0, 1]
// found by 10 bisection steps for which the margin is >= 0 (alpha = 0 always passes: then
// d(q_c) = d(q) >= required). Scaling keeps every linear row (each admits qdot = 0 and is
// convex). Not a (G, h) constraint: a post-solve check on exact distances. It is part of the
// stack's configuration as "certified_command" and runs when avoidance is on and there is at
// least one pair. Units: m, s; qdot in rad/s, m/s.
#pragma once

#include "safe_teleop_core/stack/collision_model.hpp"

#include <Eigen/Dense>

namespace safe_teleop {

struct CertifyResult {
  double scale = 1.0;   // alpha
  double margin = 0.0;  // m, at the final q_c
};

class CommandCertifier {
 public:
  // qdot (size dof) is scaled in place. Expects the model updated at q and the capsules as
  // the last computeDistances() saw them (at q); both are left so (restored, not recomputed).
  CertifyResult certify(KinematicModel& model, CollisionModel& collision,
                        const ControllerParams& params, const Eigen::VectorXd& q,
                        Eigen::VectorXd& qdot, double horizon);

 private:
  Eigen::VectorXd q_c_;
};

}  // namespace safe_teleop
