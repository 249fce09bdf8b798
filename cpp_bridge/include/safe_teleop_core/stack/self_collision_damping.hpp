// Self-collision avoidance by velocity damping (type "self_collision_damping").
//
// One row per self pair (capsule A, capsule B) closer than d_i and kept by the closest-first
// budget (CollisionModel): n^T (J_a - J_b) qdot <= eps (d - d_s) / H, d_s = d_safety_m; the
// rules for pairs inside d_s are those of damping_rows.hpp. Units: m/s along n.
#pragma once

#include "safe_teleop_core/stack/damping_rows.hpp"

namespace safe_teleop {

class SelfCollisionDamping : public Constraint {
 public:
  explicit SelfCollisionDamping(const StackSetup&) : Constraint("self_collision_damping") {}
  void update(const StackContext& ctx) override;

 private:
  Matrix3Xd Ja_, Jb_;
  Eigen::RowVectorXd g_;
};

}  // namespace safe_teleop
