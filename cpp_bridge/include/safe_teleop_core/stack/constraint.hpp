// A constraint of the stack: inequalities on the QP variables, applied to every level
// (ROS-free core).
//
// After update(ctx) a constraint provides
//   * bounds  lower <= qdot <= upper  (size na; -inf / +inf where it sets none), which the
//     stack intersects over all constraints into one box (rows [I; -I] of G), and/or
//   * general rows  G qdot <= h  (rows x na) with one RowInfo each: the stack orders all
//     general rows by ascending `rank` (for collision rows: the pair's rank in the closest-
//     first budget), relaxes the `relaxable` ones when level 1 is infeasible, and reports
//     `label`/`pair_index` (StepResult::active_pairs, PairInfo::in_qp / active);
//   * notes: messages for the step (a pair too deep to be pushed out, a pair no active dof
//     moves), ranked like rows.
// Units: rows of joint velocities (rad/s, m/s) against velocities (rad/s, m/s, m/s along n).
#pragma once

#include "safe_teleop_core/stack/context.hpp"
#include "safe_teleop_core/stack/registry.hpp"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace safe_teleop {

struct ConstraintRow {
  double rank = 0;         // rows are placed by ascending rank
  bool relaxable = false;  // may get a slack (0 <= s <= -h) if level 1 is infeasible
  const std::string* label = nullptr;  // "a|b" for a pair (owned by the CollisionModel)
  int pair_index = -1;     // index in CollisionModel::pairs(), -1 if none
};

struct ConstraintNote {
  enum Kind { kDeep, kImmovable };
  Kind kind;
  double rank;
  std::string text;
};

class Constraint {
 public:
  explicit Constraint(std::string name) : name_(std::move(name)) {}
  virtual ~Constraint() = default;
  Constraint(const Constraint&) = delete;
  Constraint& operator=(const Constraint&) = delete;

  const std::string& name() const { return name_; }
  virtual void update(const StackContext& ctx) = 0;
  bool hasBounds() const { return has_bounds_; }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  int rows() const { return rows_; }
  const Eigen::MatrixXd& G() const { return G_; }  // first rows() rows are valid
  const Eigen::VectorXd& h() const { return h_; }
  const std::vector<ConstraintRow>& rowInfo() const { return info_; }
  const std::vector<ConstraintNote>& notes() const { return notes_; }

 protected:
  std::string name_;
  bool has_bounds_ = false;
  Eigen::VectorXd lower_, upper_;
  int rows_ = 0;
  Eigen::MatrixXd G_;
  Eigen::VectorXd h_;
  std::vector<ConstraintRow> info_;
  std::vector<ConstraintNote> notes_;
};

}  // namespace safe_teleop
