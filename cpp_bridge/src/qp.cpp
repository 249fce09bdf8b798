#include "safe_teleop_core/qp.hpp"

#include <eiquadprog/eiquadprog-fast.hpp>

namespace safe_teleop {

const char* qpStatusName(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal: return "optimal";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kMaxIterations: return "max_iterations";
    case QpStatus::kNotFinite: return "not_finite";
    case QpStatus::kBadSize: return "bad_size";
  }
  return "unknown";
}

struct DenseQpSolver::Impl {
  eiquadprog::solvers::EiquadprogFast solver;
  Eigen::MatrixXd CE;
  Eigen::VectorXd ce0;
  Eigen::MatrixXd CI;
  long n = -1, m = -1;
};

DenseQpSolver::DenseQpSolver() : impl_(new Impl) {}
DenseQpSolver::~DenseQpSolver() = default;

QpStatus DenseQpSolver::solve(const Eigen::MatrixXd& H, const Eigen::VectorXd& g,
                              const Eigen::MatrixXd& G, const Eigen::VectorXd& h,
                              Eigen::VectorXd& x) {
  const long n = H.rows();
  const long m = G.rows();
  x.setZero(n);
  iterations_ = 0;
  active_ = 0;
  if (H.cols() != n || g.size() != n || (m > 0 && G.cols() != n) || h.size() != m) {
    return QpStatus::kBadSize;
  }
  if (!H.allFinite() || !g.allFinite() || !G.allFinite() || !h.allFinite()) {
    return QpStatus::kNotFinite;
  }
  if (impl_->n != n || impl_->m != m) {
    impl_->solver.reset(n, 0, m);
    impl_->CE.resize(0, n);
    impl_->ce0.resize(0);
    impl_->n = n;
    impl_->m = m;
  }
  // eiquadprog: CI x + ci0 >= 0.
  impl_->CI = -G;
  impl_->solver.setMaxIter(1000);
  const auto status =
      impl_->solver.solve_quadprog(H, g, impl_->CE, impl_->ce0, impl_->CI, h, x);  // ci0 = h
  iterations_ = impl_->solver.getIteratios();
  active_ = static_cast<int>(impl_->solver.getActiveSetSize());
  QpStatus out = QpStatus::kOptimal;
  switch (status) {
    case eiquadprog::solvers::EIQUADPROG_FAST_OPTIMAL: out = QpStatus::kOptimal; break;
    case eiquadprog::solvers::EIQUADPROG_FAST_MAX_ITER_REACHED:
      out = QpStatus::kMaxIterations;
      break;
    default: out = QpStatus::kInfeasible; break;
  }
  if (out == QpStatus::kOptimal && !x.allFinite()) out = QpStatus::kNotFinite;
  if (out != QpStatus::kOptimal) x.setZero(n);
  return out;
}

}  // namespace safe_teleop
