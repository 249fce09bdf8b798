#include "safe_teleop_core/stack/joint_velocity_limits.hpp"

namespace safe_teleop {

void JointVelocityLimits::update(const StackContext& ctx) {
  const int na = static_cast<int>(ctx.active.size());
  has_bounds_ = true;
  lower_.resize(na);
  upper_.resize(na);
  for (int j = 0; j < na; ++j) {
    const double v = ctx.bounds.v_max[ctx.active[j]];
    lower_[j] = -v;
    upper_[j] = v;
  }
}

SAFE_TELEOP_REGISTER_CONSTRAINT("joint_velocity_limits", JointVelocityLimits(setup));

}  // namespace safe_teleop
