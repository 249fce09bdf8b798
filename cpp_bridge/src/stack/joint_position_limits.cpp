#include "safe_teleop_core/stack/joint_position_limits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace safe_teleop {

void JointPositionLimits::update(const StackContext& ctx) {
  const int na = static_cast<int>(ctx.active.size());
  const double inf = std::numeric_limits<double>::infinity();
  has_bounds_ = true;
  lower_.setConstant(na, -inf);
  upper_.setConstant(na, inf);
  for (int j = 0; j < na; ++j) {
    const int d = ctx.active[j];
    const double lo = ctx.bounds.q_lower[d], hi = ctx.bounds.q_upper[d];
    if (std::isfinite(lo)) lower_[j] = std::min(0.0, (lo - ctx.q[d]) / ctx.horizon);
    if (std::isfinite(hi)) upper_[j] = std::max(0.0, (hi - ctx.q[d]) / ctx.horizon);
  }
}

SAFE_TELEOP_REGISTER_CONSTRAINT("joint_position_limits", JointPositionLimits(setup));

}  // namespace safe_teleop
