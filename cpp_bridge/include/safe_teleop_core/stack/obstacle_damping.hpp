// Obstacle avoidance by velocity damping (type "obstacle_damping").
//
// One row per (capsule, convex obstacle) pair closer than d_i and kept by the closest-first
// budget (CollisionModel): n^T J_a qdot <= eps (d - d_s) / H, d_s the obstacle's own safety
// distance or d_safety_m; the rules for pairs inside d_s are those of damping_rows.hpp.
// Units: m/s along n.
#pragma once

#include "safe_teleop_core/stack/damping_rows.hpp"

namespace safe_teleop {

class ObstacleDamping : public Constraint {
 public:
  explicit ObstacleDamping(const StackSetup&) : Constraint("obstacle_damping") {}
  void update(const StackContext& ctx) override;

 private:
  Matrix3Xd Ja_, Jb_;
  Eigen::RowVectorXd g_;
};

}  // namespace safe_teleop
