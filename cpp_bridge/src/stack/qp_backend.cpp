#include "safe_teleop_core/stack/qp_backend.hpp"

#include <stdexcept>

namespace safe_teleop {

namespace {

class EiquadprogBackend : public QpBackend {
 public:
  QpStatus solve(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& G,
                 const Eigen::VectorXd& h, Eigen::VectorXd& x) override {
    return solver_.solve(H, g, G, h, x);
  }
  const char* name() const override { return "eiquadprog"; }

 private:
  DenseQpSolver solver_;
};

}  // namespace

std::unique_ptr<QpBackend> makeQpBackend(const std::string& name) {
  if (name == "eiquadprog") return std::unique_ptr<QpBackend>(new EiquadprogBackend());
  throw std::invalid_argument("unknown qp_backend '" + name + "' (known: eiquadprog)");
}

}  // namespace safe_teleop
