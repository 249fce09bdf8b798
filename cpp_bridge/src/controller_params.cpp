#include "safe_teleop_core/controller_params.hpp"

#include <cmath>
#include <stdexcept>

namespace safe_teleop {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("controller parameter " + what);
}

}  // namespace

ControllerParams ControllerParams::tiagoDefaults() {
  ControllerParams p;
  p.controlled_joints = {"torso_lift_joint"};
  for (const char* side : {"left", "right"}) {
    for (int i = 1; i <= 7; ++i) {
      p.controlled_joints.push_back(std::string("arm_") + side + "_" + std::to_string(i) +
                                    "_joint");
    }
  }
  p.controlled_joints.push_back("head_1_joint");
  p.controlled_joints.push_back("head_2_joint");
  return p;
}

void ControllerParams::validate() const {
  require(!controlled_joints.empty(), "controlled_joints must not be empty");
  require(!left_ee_link.empty() && !right_ee_link.empty(), "ee links must be named");
  auto finite_nonneg = [](double v) { return std::isfinite(v) && v >= 0.0; };
  require(finite_nonneg(weight_left) && finite_nonneg(weight_right), "weights must be >= 0");
  require(finite_nonneg(orientation_weight), "orientation_weight must be >= 0");
  require(finite_nonneg(gain_position) && finite_nonneg(gain_orientation), "gains must be >= 0");
  require(max_position_error_m > 0 && std::isfinite(max_position_error_m),
          "max_position_error_m must be > 0");
  require(max_orientation_error_rad > 0 && std::isfinite(max_orientation_error_rad),
          "max_orientation_error_rad must be > 0");
  require(damping_level1 > 0 && std::isfinite(damping_level1), "damping_level1 must be > 0");
  require(hold_weight_scale > 0 && std::isfinite(hold_weight_scale),
          "hold_weight_scale must be > 0");
  require(damping_level2 > 0 && std::isfinite(damping_level2), "damping_level2 must be > 0");
  require(finite_nonneg(posture_gain), "posture_gain must be >= 0");
  require(finite_nonneg(posture_weight) && finite_nonneg(posture_weight_base),
          "posture weights must be >= 0");
  require(velocity_scale > 0 && velocity_scale <= 1.0, "velocity_scale must be in (0, 1]");
  require(finite_nonneg(position_margin), "position_margin must be >= 0");
  require(base_linear_velocity_max > 0 && std::isfinite(base_linear_velocity_max),
          "base_linear_velocity_max must be > 0");
  require(base_angular_velocity_max > 0 && std::isfinite(base_angular_velocity_max),
          "base_angular_velocity_max must be > 0");
  require(std::isfinite(d_safety_m) && d_safety_m >= 0, "d_safety_m must be >= 0");
  require(std::isfinite(d_influence_m) && d_influence_m > d_safety_m,
          "d_influence_m must be > d_safety_m");
  require(std::isnan(self_d_safety_m) ||
              (std::isfinite(self_d_safety_m) && self_d_safety_m >= 0 &&
               self_d_safety_m < d_influence_m),
          "self_d_safety_m must be NaN (= d_safety_m) or in [0, d_influence_m)");
  require(epsilon > 0 && epsilon <= 1.0, "epsilon must be in (0, 1]");
  require(max_pairs >= 0, "max_pairs must be >= 0");
  require(max_separation_velocity_mps > 0 && std::isfinite(max_separation_velocity_mps),
          "max_separation_velocity_mps must be > 0");
  require(violation_weight > 0 && std::isfinite(violation_weight),
          "violation_weight must be > 0");
  require(max_recovery_depth_m >= 0 && std::isfinite(max_recovery_depth_m),
          "max_recovery_depth_m must be >= 0");
  require(finite_nonneg(command_horizon_s) && command_horizon_s <= 1.0,
          "command_horizon_s must be in [0, 1] s");
  require(finite_nonneg(command_check_tolerance_m), "command_check_tolerance_m must be >= 0");
  require(finite_nonneg(max_joint_acceleration), "max_joint_acceleration must be >= 0");
  require(max_feedforward_linear_mps >= 0 && std::isfinite(max_feedforward_linear_mps),
          "max_feedforward_linear_mps must be >= 0");
  require(max_feedforward_angular_radps >= 0 && std::isfinite(max_feedforward_angular_radps),
          "max_feedforward_angular_radps must be >= 0");
  for (const auto& kv : q_nominal) {
    require(std::isfinite(kv.second), "q_nominal[" + kv.first + "] must be finite");
  }
  require(!stack_levels.empty(), "stack_levels must name at least one level");
  for (const auto& level : stack_levels) {
    require(!level.empty(), "stack_levels: every level must name a task");
  }
  require(!qp_backend.empty(), "qp_backend must be named");
}

}  // namespace safe_teleop
