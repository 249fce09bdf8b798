// Joint acceleration limits that never limit a stop (type "joint_acceleration_limits").
//
//   min(0, qdot_prev - a dt) <= qdot <= max(0, qdot_prev + a dt)
// per active dof, a = max_joint_acceleration (rad/s^2, m/s^2; 0 = no bounds), qdot_prev the
// last commanded velocity (0 after a failure): a speed grows by at most a dt per step, slowing
// toward 0 is free, so qdot = 0 is always feasible. Units: rad/s, m/s.
#pragma once

#include "safe_teleop_core/stack/constraint.hpp"

namespace safe_teleop {

class JointAccelerationLimits : public Constraint {
 public:
  explicit JointAccelerationLimits(const StackSetup&)
      : Constraint("joint_acceleration_limits") {}
  void update(const StackContext& ctx) override;
};

}  // namespace safe_teleop
