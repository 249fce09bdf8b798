// The QP back end of the stack behind one interface (ROS-free core).
//
//     min 0.5 x'Hx + g'x   s.t.   G x <= h
// H symmetric positive definite (n x n), G (m x n). On anything but kOptimal, x is zero.
// Back ends by name (ControllerParams::qp_backend): "eiquadprog" (Goldfarb-Idnani dual active
// set, dense; the DenseQpSolver of qp.hpp). One instance per QP of the stack, so each keeps its
// own workspace across steps.
#pragma once

#include "safe_teleop_core/qp.hpp"

#include <Eigen/Dense>

#include <memory>
#include <string>

namespace safe_teleop {

class QpBackend {
 public:
  virtual ~QpBackend() = default;
  virtual QpStatus solve(const Eigen::MatrixXd& H, const Eigen::VectorXd& g,
                         const Eigen::MatrixXd& G, const Eigen::VectorXd& h,
                         Eigen::VectorXd& x) = 0;
  virtual const char* name() const = 0;
};

// Throws std::invalid_argument on an unknown name.
std::unique_ptr<QpBackend> makeQpBackend(const std::string& name);

}  // namespace safe_teleop
