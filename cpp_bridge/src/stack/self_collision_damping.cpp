#include "safe_teleop_core/stack/self_collision_damping.hpp"

namespace safe_teleop {

void SelfCollisionDamping::update(const StackContext& ctx) {
  appendDampingRows(ctx, false, G_, h_, rows_, info_, notes_, Ja_, Jb_, g_);
}

SAFE_TELEOP_REGISTER_CONSTRAINT("self_collision_damping", SelfCollisionDamping(setup));

}  // namespace safe_teleop
