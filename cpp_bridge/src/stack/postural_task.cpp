#include "safe_teleop_core/stack/postural_task.hpp"

#include <cmath>

namespace safe_teleop {

PosturalTask::PosturalTask(const StackSetup&) : Task("posture") {}

void PosturalTask::update(const StackContext& ctx) {
  const ControllerParams& p = ctx.params;
  const int na = static_cast<int>(ctx.active.size());
  if (A_.rows() != na || A_.cols() != na) A_.setIdentity(na, na);
  b_.resize(na);
  s_.resize(na);
  for (int j = 0; j < na; ++j) {
    const int d = ctx.active[j];
    s_[j] = std::sqrt(d < KinematicModel::kBaseDofs ? p.posture_weight_base : p.posture_weight);
    b_[j] = p.posture_gain * (ctx.bounds.q_nominal[d] - ctx.q[d]);
  }
}

SAFE_TELEOP_REGISTER_TASK("posture", PosturalTask(setup));

}  // namespace safe_teleop
