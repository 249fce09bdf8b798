#include "safe_teleop_core/stack/cartesian_task.hpp"

#include <cmath>

namespace safe_teleop {

namespace {

// Orientation error (rad, world frame) that rotates R_current toward R_target.
Eigen::Vector3d orientationError(const Eigen::Matrix3d& R_target, const Eigen::Matrix3d& R_current) {
  Eigen::Quaterniond qe(R_target * R_current.transpose());
  qe.normalize();
  if (qe.w() < 0) qe.coeffs() *= -1.0;
  return 2.0 * qe.vec();
}

Eigen::Vector3d saturate(const Eigen::Vector3d& v, double max_norm) {
  const double n = v.norm();
  return n > max_norm && n > 0 ? Eigen::Vector3d(v * (max_norm / n)) : v;
}

}  // namespace

CartesianTask::CartesianTask(const StackSetup&, int arm)
    : Task(arm == 0 ? "cartesian_left" : "cartesian_right"), arm_(arm) {}

void CartesianTask::update(const StackContext& ctx) {
  const ControllerParams& p = ctx.params;
  const int ee = ctx.ee_links[arm_];
  const int na = static_cast<int>(ctx.active.size());
  const Eigen::Isometry3d& T = ctx.model.linkPose(ee);
  ctx.model.pointJacobian(ee, T.translation(), J_);
  const ArmReference& r = ctx.references[arm_];
  const Eigen::Vector3d v_ff = saturate(r.twist.head<3>(), p.max_feedforward_linear_mps);
  const Eigen::Vector3d w_ff = saturate(r.twist.tail<3>(), p.max_feedforward_angular_radps);
  b_.resize(6);
  b_.head<3>() = v_ff + p.gain_position * saturate(r.T_world_ee.translation() - T.translation(),
                                                   p.max_position_error_m);
  b_.tail<3>() = w_ff + p.gain_orientation *
                            saturate(orientationError(r.T_world_ee.linear(), T.linear()),
                                     p.max_orientation_error_rad);
  const double held = (r.valid && r.engaged) ? 1.0 : p.hold_weight_scale;
  const double sw = std::sqrt(held * (arm_ == 0 ? p.weight_left : p.weight_right));
  const double sw_or = std::sqrt(p.orientation_weight);
  s_.resize(6);
  A_.resize(6, na);
  for (int row = 0; row < 6; ++row) {
    s_[row] = sw * (row < 3 ? 1.0 : sw_or);
    for (int j = 0; j < na; ++j) A_(row, j) = J_(row, ctx.active[j]);
  }
}

SAFE_TELEOP_REGISTER_TASK("cartesian_left", CartesianTask(setup, 0));
SAFE_TELEOP_REGISTER_TASK("cartesian_right", CartesianTask(setup, 1));

}  // namespace safe_teleop
