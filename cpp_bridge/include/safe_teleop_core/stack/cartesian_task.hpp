// Cartesian 6-DoF pose task of one end effector (types "cartesian_left", "cartesian_right").
//
//   A = J_ee (6 x na: [linear; angular] point Jacobian of the ee link origin, world-aligned,
//       columns of the active dofs)
//   b = xdot* = [v_ff + K_p sat(p_ref - p, max_position_error_m);
//                w_ff + K_o sat(e_R, max_orientation_error_rad)]
//       e_R = 2 vec(q_e), q_e = quat(R_ref R^T) with w >= 0 (rad: rotates R toward R_ref);
//       v_ff, w_ff: the reference twist saturated to max_feedforward_linear_mps /
//       max_feedforward_angular_radps; K_p = gain_position, K_o = gain_orientation (1/s).
//   s = sqrt(w_arm h) [1, 1, 1, sqrt(orientation_weight) x 3]
//       w_arm = weight_left / weight_right; h = 1 for an engaged arm, hold_weight_scale for a
//       held one (its target is the latched pose, zero twist). orientation_weight (m^2) makes
//       the angular rows (rad/s) commensurate with the linear ones (m/s).
// Units: A qdot and b in m/s (rows 0-2) and rad/s (rows 3-5).
#pragma once

#include "safe_teleop_core/stack/task.hpp"

namespace safe_teleop {

class CartesianTask : public Task {
 public:
  CartesianTask(const StackSetup& setup, int arm);  // arm 0 = left, 1 = right
  void update(const StackContext& ctx) override;

 private:
  int arm_;
  Matrix6Xd J_;
};

}  // namespace safe_teleop
