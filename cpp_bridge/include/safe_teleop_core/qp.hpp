// Dense convex QP:  min 0.5 x'Hx + g'x  s.t.  G x <= h,  solved with eiquadprog's
// Goldfarb-Idnani dual active-set method (EiquadprogFast). No ROS headers.
#pragma once

#include <Eigen/Dense>

#include <memory>
#include <string>

namespace safe_teleop {

enum class QpStatus { kOptimal = 0, kInfeasible, kMaxIterations, kNotFinite, kBadSize };

const char* qpStatusName(QpStatus status);

class DenseQpSolver {
 public:
  DenseQpSolver();
  ~DenseQpSolver();
  DenseQpSolver(const DenseQpSolver&) = delete;
  DenseQpSolver& operator=(const DenseQpSolver&) = delete;

  // H must be symmetric positive definite. On anything but kOptimal, x is set to zero.
  QpStatus solve(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& G,
                 const Eigen::VectorXd& h, Eigen::VectorXd& x);
  int iterations() const { return iterations_; }
  int activeSetSize() const { return active_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int iterations_ = 0;
  int active_ = 0;
};

}  // namespace safe_teleop
