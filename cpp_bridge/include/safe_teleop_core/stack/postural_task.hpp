// Postural task toward the nominal posture (type "posture").
//
//   A = I (na x na), b_j = posture_gain (q_nominal_d - q_d)  (d = active dof j)
//   s_j = sqrt(posture_weight_base) for a base dof, sqrt(posture_weight) otherwise.
// Units: rad/s or m/s per row; posture_gain in 1/s.
#pragma once

#include "safe_teleop_core/stack/task.hpp"

namespace safe_teleop {

class PosturalTask : public Task {
 public:
  explicit PosturalTask(const StackSetup& setup);
  void update(const StackContext& ctx) override;
};

}  // namespace safe_teleop
