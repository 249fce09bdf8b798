// Joint position limits as velocity bounds over the commanded horizon (type
// "joint_position_limits").
//
//   min(0, (q_lower - q) / H) <= qdot <= max(0, (q_upper - q) / H)
// per active dof with finite limits (q_lower/q_upper after position_margin), H the horizon of
// the commanded point q + qdot H. The clamps to 0 keep a stop feasible when q is already
// beyond a limit (it may then move back, never further out). Units: rad/s, m/s.
#pragma once

#include "safe_teleop_core/stack/constraint.hpp"

namespace safe_teleop {

class JointPositionLimits : public Constraint {
 public:
  explicit JointPositionLimits(const StackSetup&) : Constraint("joint_position_limits") {}
  void update(const StackContext& ctx) override;
};

}  // namespace safe_teleop
