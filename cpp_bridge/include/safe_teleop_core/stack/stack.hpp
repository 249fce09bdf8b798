// The stack of task levels and its solution (OpenSoT style; ROS-free core).
//
// Composed from the configuration (ControllerParams::stack_levels, stack_constraints,
// qp_backend): level l has tasks T_l1..T_lk (each (A, b, s), task.hpp), every level has the
// constraints C (constraint.hpp), and the levels are solved in order, each in the null space of
// the levels before it (strict priority):
//
//   level 1:  x_1 = argmin  sum_t ||diag(s_t)(A_t x - b_t)||^2 + lambda_1 ||x||^2
//                    s.t.   G x <= h
//   level l:  z_l = argmin  sum_t ||diag(s_t)(A_t (x + N z) - b_t)||^2 + lambda_l ||x + N z||^2
//                    s.t.   G (x + N z) <= h,       x <- x + N z_l
//             N: an orthonormal basis of ker [A_1; ...; A_{l-1}] (rank-revealing QR of the
//             stacked, weighted task matrices, threshold 1e-9), so no later level changes the
//             task velocities of an earlier one.
//
// lambda_1 = damping_level1, lambda_l = damping_level2 (l >= 2). G, h: the intersection of all
// constraints' bounds as rows [I; -I] (finite bounds only), then the general rows by ascending
// rank. If level 1 is infeasible, the relaxable rows (pairs inside d_s, h < 0) get a slack
// 0 <= s <= -h with cost violation_weight s^2 / 2 and level 1 is solved again; the later levels
// keep that relaxation. A level l >= 2 that fails keeps the solution of the levels before it.
// Units: x in rad/s, m/s (active dofs); h in the units of each row.
#pragma once

#include "safe_teleop_core/stack/constraint.hpp"
#include "safe_teleop_core/stack/qp_backend.hpp"
#include "safe_teleop_core/stack/task.hpp"

#include <Eigen/Dense>

#include <memory>
#include <string>
#include <vector>

namespace safe_teleop {

// The last QP of a level, for inspection and for checking against another solver.
struct QpProblem {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd G;
  Eigen::VectorXd h;
  Eigen::VectorXd x;
  std::string status;
};

struct StackSolution {
  Eigen::VectorXd x;             // size na (zero unless ok)
  bool ok = false;               // level 1 solved (possibly relaxed)
  bool level1_infeasible = false;
  std::string qp_status;         // the solver's word for level 1 (and later levels if they differ)
  std::string message;           // which rows were relaxed, if any
  int relaxed_rows = 0;
  double qp1_us = 0, qp2_us = 0; // level 1 (with the relaxation) and the later levels
};

class Stack {
 public:
  // Throws std::invalid_argument on an unknown type, an empty level, no level, a type twice.
  Stack(const StackSetup& setup, const std::vector<std::vector<std::string>>& levels,
        const std::vector<std::string>& constraints, const std::string& qp_backend);

  void updateTasks(const StackContext& ctx);
  void updateConstraints(const StackContext& ctx);
  // G, h of every level from the constraints (after updateConstraints), na columns.
  void assemble(int na);
  StackSolution solve(const ControllerParams& params);

  bool has(const std::string& type) const;  // a task or constraint type in the stack
  bool certify() const { return certify_; }  // "certified_command" configured
  std::vector<std::vector<std::string>> levelNames() const;
  std::vector<std::string> constraintNames() const;
  const char* backendName() const { return backends_[0]->name(); }

  // After assemble(): the rows (h as relaxed by the last solve()).
  int boxRows() const { return box_rows_; }
  // The constraint of this type in the stack, nullptr if none.
  const Constraint* constraint(const std::string& type) const;
  int rows() const { return static_cast<int>(h_.size()); }
  const Eigen::MatrixXd& G() const { return G_; }
  const Eigen::VectorXd& h() const { return h_; }
  // Per general row (after the box rows): its info.
  const std::vector<const ConstraintRow*>& rowInfo() const { return row_info_; }
  // The first "deep" note and the last "immovable" note by rank, empty if none.
  const std::string& deepNote() const { return deep_; }
  const std::string& immovableNote() const { return immovable_; }
  const QpProblem& problem(int level) const;  // 1-based; an empty problem if none
  void clearProblemsFrom(int level);          // 1-based: forget the QPs of level >= `level`

 private:
  struct Level {
    std::vector<std::unique_ptr<Task>> tasks;
    std::vector<std::string> names;
    Eigen::MatrixXd A;  // weighted, stacked
    Eigen::VectorXd b;
    void stack(int na);
  };
  std::vector<Level> levels_;
  std::vector<std::unique_ptr<Constraint>> constraints_;
  std::vector<std::string> constraint_names_;
  bool certify_ = false;
  std::vector<std::unique_ptr<QpBackend>> backends_;  // one per level, then the relaxation
  std::vector<QpProblem> problems_;
  Eigen::MatrixXd G_;
  Eigen::VectorXd h_;
  int box_rows_ = 0;
  std::vector<const ConstraintRow*> row_info_;
  std::vector<std::pair<double, std::pair<int, int>>> order_;  // (rank, (constraint, row))
  std::string deep_, immovable_;
  Eigen::VectorXd lo_, hi_;
  // Workspaces of solve(), kept across steps (no allocation once the sizes are reached).
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_;
  Eigen::MatrixXd A_acc_, Q_, N_, M_;
};

}  // namespace safe_teleop
