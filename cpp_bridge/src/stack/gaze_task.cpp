#include "safe_teleop_core/stack/gaze_task.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace safe_teleop {

GazeTask::GazeTask(const StackSetup& setup) : Task("gaze") {
  const ControllerParams& p = setup.params;
  const std::string link = option(p, "link", std::string("xtion_rgb_optical_frame"));
  link_ = setup.model.linkIndex(link);
  if (link_ < 0) throw std::invalid_argument("gaze.link: unknown link " + link);
  axis_ = option(p, "axis", Eigen::Vector3d(Eigen::Vector3d::UnitZ()));
  if (!(axis_.norm() > 1e-9)) throw std::invalid_argument("gaze.axis must not be zero");
  axis_.normalize();
  gain_ = option(p, "gain", gain_);
  weight_ = option(p, "weight", weight_);
  if (!(gain_ >= 0) || !(weight_ >= 0)) {
    throw std::invalid_argument("gaze.gain and gaze.weight must be >= 0");
  }
  const std::string target = option(p, "target", std::string("hands"));
  target_hands_ = target == "hands";
  if (!target_hands_) target_ = option(p, "target", Eigen::Vector3d(Eigen::Vector3d::Zero()));
}

void GazeTask::update(const StackContext& ctx) {
  const int na = static_cast<int>(ctx.active.size());
  const Eigen::Isometry3d& T = ctx.model.linkPose(link_);
  const Eigen::Vector3d target =
      target_hands_ ? Eigen::Vector3d(0.5 * (ctx.model.linkPose(ctx.ee_links[0]).translation() +
                                             ctx.model.linkPose(ctx.ee_links[1]).translation()))
                    : target_;
  const Eigen::Vector3d a = T.linear() * axis_;
  Eigen::Vector3d d = target - T.translation();
  const double dn = d.norm();
  A_.setZero(3, na);
  b_.setZero(3);
  s_.setConstant(3, std::sqrt(weight_));
  if (!(dn > 1e-6)) {  // the target at the camera: no direction, no demand
    angle_ = 0.0;
    return;
  }
  d /= dn;
  const Eigen::Vector3d e = a.cross(d);
  angle_ = std::atan2(e.norm(), a.dot(d));
  ctx.model.pointJacobian(link_, T.translation(), J_);
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - a * a.transpose();
  for (int j = 0; j < na; ++j) A_.col(j) = P * J_.block<3, 1>(3, ctx.active[j]);
  const double en = e.norm();
  if (en > 1e-12) b_ = (gain_ * angle_ / en) * e;
}

SAFE_TELEOP_REGISTER_TASK("gaze", GazeTask(setup));

}  // namespace safe_teleop
