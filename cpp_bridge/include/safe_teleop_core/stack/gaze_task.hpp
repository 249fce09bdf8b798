// Gaze task: keep a camera axis pointed at a target (type "gaze"; off unless configured,
// e.g. stack_levels: [[cartesian_left, cartesian_right], [posture, gaze]] with use_head).
//
// With a = R_cam u (unit camera axis in the world, u in the camera frame), p the camera
// origin, t the target and d = (t - p) / |t - p|, the pointing error is
// e = theta (a x d) / |a x d|, theta = atan2(|a x d|, a . d) the angle between a and d (rad),
// about the axis that turns a toward d. The axis turns with the
// camera's angular velocity, a_dot = w x a, so the rows ask the angular velocity orthogonal to
// a (turning about a changes nothing) to close the error:
//   A = P J_w,  P = I - a a^T  (3 x na; J_w: angular Jacobian of the camera link)
//   b = K e                   (rad/s; K = gaze.gain, 1/s; 0 when |a x d| = 0)
//   s = sqrt(gaze.weight) x 3
// (The target's motion relative to the camera is left to the feedback.)
// Options (ControllerParams::task_options): gaze.link (default xtion_rgb_optical_frame),
// gaze.axis (u, default "0 0 1", the optical axis), gaze.gain (2.0 1/s), gaze.weight (100),
// gaze.target ("hands": the midpoint of the two end effectors, default; or "x y z", world m).
#pragma once

#include "safe_teleop_core/stack/task.hpp"

namespace safe_teleop {

class GazeTask : public Task {
 public:
  explicit GazeTask(const StackSetup& setup);
  void update(const StackContext& ctx) override;
  // The angle (rad) between the camera axis and the direction to the target at the last update.
  double angleError() const { return angle_; }

 private:
  int link_ = -1;
  Eigen::Vector3d axis_ = Eigen::Vector3d::UnitZ();
  double gain_ = 2.0;
  double weight_ = 100.0;
  bool target_hands_ = true;
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
  double angle_ = 0.0;
  Matrix6Xd J_;
};

}  // namespace safe_teleop
