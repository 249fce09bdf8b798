// Joint velocity limits (type "joint_velocity_limits").
//
//   -v_max <= qdot <= v_max per active dof: velocity_scale x the URDF limit for joints,
//   base_linear_velocity_max (m/s, per world axis) and base_angular_velocity_max (rad/s) for
//   the planar base. Units: rad/s, m/s.
#pragma once

#include "safe_teleop_core/stack/constraint.hpp"

namespace safe_teleop {

class JointVelocityLimits : public Constraint {
 public:
  explicit JointVelocityLimits(const StackSetup&) : Constraint("joint_velocity_limits") {}
  void update(const StackContext& ctx) override;
};

}  // namespace safe_teleop
