// A task of the stack: a least-squares objective on the QP variables (ROS-free core).
//
// After update(ctx) a task provides A (rows x na, na = number of active dofs), b (rows) and
// the square root of a weight per row, s (rows), so that its level minimises
//     sum over its tasks of || diag(s) (A qdot - b) ||^2
// (plus the level's damping lambda ||qdot||^2). Units: each row's A qdot and b are the same
// velocity (m/s, rad/s or the like), s is dimensionless or converts units (see each task).
#pragma once

#include "safe_teleop_core/stack/context.hpp"
#include "safe_teleop_core/stack/registry.hpp"

#include <Eigen/Dense>

#include <string>

namespace safe_teleop {

class Task {
 public:
  explicit Task(std::string name) : name_(std::move(name)) {}
  virtual ~Task() = default;
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  const std::string& name() const { return name_; }
  virtual void update(const StackContext& ctx) = 0;
  const Eigen::MatrixXd& A() const { return A_; }
  const Eigen::VectorXd& b() const { return b_; }
  const Eigen::VectorXd& rowScale() const { return s_; }  // sqrt of the row weights

 protected:
  // Parses ControllerParams::task_options["<name>.<key>"] (default when absent); throws
  // std::invalid_argument on a malformed value.
  double option(const ControllerParams& p, const std::string& key, double fallback) const;
  std::string option(const ControllerParams& p, const std::string& key,
                     const std::string& fallback) const;
  Eigen::Vector3d option(const ControllerParams& p, const std::string& key,
                         const Eigen::Vector3d& fallback) const;

  std::string name_;
  Eigen::MatrixXd A_;
  Eigen::VectorXd b_;
  Eigen::VectorXd s_;
};

}  // namespace safe_teleop
