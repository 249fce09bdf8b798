// The velocity-damping row of one pair, shared by self_collision_damping and obstacle_damping.
//
// For a pair at signed distance d (m) with unit normal n from A toward B at the closest points
// p_a, p_b and point Jacobians J_a, J_b (linear, 3 x dof; J_b = 0 for an obstacle):
//   n^T (J_a - J_b) qdot <= rhs,   rhs = eps (d - d_s) / H
// (eps = epsilon, H the commanded horizon, d_s the pair's safety distance). A pair inside d_s
// but at most max_recovery_depth_m deep gets rhs >= -max_separation_velocity_mps and is
// relaxable; a deeper pair gets rhs = 0 (any motion that does not approach) and a note. A row
// no active dof moves (|g| < 1e-9) is left out, with a note if it excluded qdot = 0.
// Units: m/s along n.
#pragma once

#include "safe_teleop_core/stack/collision_model.hpp"
#include "safe_teleop_core/stack/constraint.hpp"

namespace safe_teleop {

// Appends the rows of the kept candidates of one kind (obstacle or self) to G/h/info/notes.
void appendDampingRows(const StackContext& ctx, bool obstacles, Eigen::MatrixXd& G,
                       Eigen::VectorXd& h, int& rows, std::vector<ConstraintRow>& info,
                       std::vector<ConstraintNote>& notes, Matrix3Xd& Ja, Matrix3Xd& Jb,
                       Eigen::RowVectorXd& g_full);

}  // namespace safe_teleop
