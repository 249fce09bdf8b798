#include "safe_teleop_core/stack/joint_acceleration_limits.hpp"

#include <algorithm>
#include <limits>

namespace safe_teleop {

void JointAccelerationLimits::update(const StackContext& ctx) {
  const int na = static_cast<int>(ctx.active.size());
  const double inf = std::numeric_limits<double>::infinity();
  const double a_dt = ctx.params.max_joint_acceleration * ctx.dt;
  has_bounds_ = true;
  lower_.setConstant(na, -inf);
  upper_.setConstant(na, inf);
  if (!(a_dt > 0)) return;
  for (int j = 0; j < na; ++j) {
    const double prev = ctx.qdot_prev[ctx.active[j]];
    lower_[j] = std::min(0.0, prev - a_dt);
    upper_[j] = std::max(0.0, prev + a_dt);
  }
}

SAFE_TELEOP_REGISTER_CONSTRAINT("joint_acceleration_limits", JointAccelerationLimits(setup));

}  // namespace safe_teleop
