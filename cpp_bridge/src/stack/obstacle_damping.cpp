#include "safe_teleop_core/stack/obstacle_damping.hpp"

namespace safe_teleop {

void ObstacleDamping::update(const StackContext& ctx) {
  appendDampingRows(ctx, true, G_, h_, rows_, info_, notes_, Ja_, Jb_, g_);
}

SAFE_TELEOP_REGISTER_CONSTRAINT("obstacle_damping", ObstacleDamping(setup));

}  // namespace safe_teleop
