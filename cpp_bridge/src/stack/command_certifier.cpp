#include "safe_teleop_core/stack/command_certifier.hpp"

namespace safe_teleop {

CertifyResult CommandCertifier::certify(KinematicModel& model, CollisionModel& collision,
                                        const ControllerParams& params, const Eigen::VectorXd& q,
                                        Eigen::VectorXd& qdot, double horizon) {
  CertifyResult out;
  auto margin_at = [&](double alpha) {
    q_c_ = q + qdot * (alpha * horizon);
    model.update(q_c_);
    return collision.commandMargin(model, params);
  };
  model.stashPoses();  // the poses at q, restored at the end
  q_c_ = q + qdot * horizon;
  model.update(q_c_);
  double margin = collision.commandMargin(model, params);
  if (margin < 0) {
    double lo = 0.0, hi = 1.0;  // q itself passes: required <= d_now
    for (int it = 0; it < 10; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (margin_at(mid) >= 0) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    out.scale = lo;
    qdot *= lo;
    q_c_ = q + qdot * horizon;
    model.update(q_c_);
    margin = collision.commandMargin(model, params);
  }
  out.margin = margin;
  model.restorePoses();  // leave the model at the measured q
  collision.restoreCapsules();
  return out;
}

}  // namespace safe_teleop
