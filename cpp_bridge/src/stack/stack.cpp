#include "safe_teleop_core/stack/stack.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace safe_teleop {

namespace {

using Clock = std::chrono::steady_clock;

double microsSince(const Clock::time_point& start) {
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

const char* kCertified = "certified_command";

}  // namespace

Stack::Stack(const StackSetup& setup, const std::vector<std::vector<std::string>>& levels,
             const std::vector<std::string>& constraints, const std::string& qp_backend) {
  if (levels.empty()) throw std::invalid_argument("stack_levels: at least one level is needed");
  std::set<std::string> seen;
  for (size_t l = 0; l < levels.size(); ++l) {
    if (levels[l].empty()) {
      throw std::invalid_argument("stack_levels: level " + std::to_string(l + 1) + " is empty");
    }
    Level level;
    for (const auto& name : levels[l]) {
      if (!seen.insert(name).second) {
        throw std::invalid_argument("stack_levels: task " + name + " appears twice");
      }
      level.tasks.push_back(TaskRegistry::instance().make(name, setup));
      level.names.push_back(name);
    }
    levels_.push_back(std::move(level));
  }
  for (const auto& name : constraints) {
    if (!seen.insert(name).second) {
      throw std::invalid_argument("stack_constraints: " + name + " appears twice");
    }
    constraint_names_.push_back(name);
    if (name == kCertified) {
      certify_ = true;
      continue;
    }
    constraints_.push_back(ConstraintRegistry::instance().make(name, setup));
  }
  for (size_t i = 0; i <= levels_.size(); ++i) backends_.push_back(makeQpBackend(qp_backend));
  problems_.resize(levels_.size());
}

bool Stack::has(const std::string& type) const {
  for (const auto& level : levels_) {
    for (const auto& n : level.names) {
      if (n == type) return true;
    }
  }
  return std::find(constraint_names_.begin(), constraint_names_.end(), type) !=
         constraint_names_.end();
}

std::vector<std::vector<std::string>> Stack::levelNames() const {
  std::vector<std::vector<std::string>> out;
  for (const auto& level : levels_) out.push_back(level.names);
  return out;
}

std::vector<std::string> Stack::constraintNames() const { return constraint_names_; }

const QpProblem& Stack::problem(int level) const {
  static const QpProblem empty;
  if (level < 1 || level > static_cast<int>(problems_.size())) return empty;
  return problems_[level - 1];
}

void Stack::clearProblemsFrom(int level) {
  for (int l = std::max(level, 1); l <= static_cast<int>(problems_.size()); ++l) {
    problems_[l - 1] = QpProblem();
  }
}

void Stack::updateTasks(const StackContext& ctx) {
  const int na = static_cast<int>(ctx.active.size());
  for (auto& level : levels_) {
    for (auto& task : level.tasks) task->update(ctx);
    level.stack(na);
  }
}

void Stack::Level::stack(int na) {
  int rows = 0;
  for (const auto& t : tasks) rows += static_cast<int>(t->b().size());
  A.resize(rows, na);
  b.resize(rows);
  int r0 = 0;
  for (const auto& t : tasks) {
    const Eigen::MatrixXd& At = t->A();
    const Eigen::VectorXd& bt = t->b();
    const Eigen::VectorXd& st = t->rowScale();
    for (int r = 0; r < bt.size(); ++r) {
      const double w = st[r];
      for (int j = 0; j < na; ++j) A(r0 + r, j) = w * At(r, j);
      b[r0 + r] = w * bt[r];
    }
    r0 += static_cast<int>(bt.size());
  }
}

void Stack::updateConstraints(const StackContext& ctx) {
  for (auto& c : constraints_) c->update(ctx);
}

void Stack::assemble(int na) {
  const double inf = std::numeric_limits<double>::infinity();
  lo_.setConstant(na, -inf);
  hi_.setConstant(na, inf);
  order_.clear();
  deep_.clear();
  immovable_.clear();
  double deep_rank = inf, immovable_rank = -inf;
  for (size_t ci = 0; ci < constraints_.size(); ++ci) {
    const Constraint& c = *constraints_[ci];
    if (c.hasBounds()) {
      lo_ = lo_.cwiseMax(c.lower());
      hi_ = hi_.cwiseMin(c.upper());
    }
    for (int r = 0; r < c.rows(); ++r) {
      order_.push_back({c.rowInfo()[r].rank, {static_cast<int>(ci), r}});
    }
    for (const auto& note : c.notes()) {
      if (note.kind == ConstraintNote::kDeep && note.rank < deep_rank) {
        deep_rank = note.rank;
        deep_ = note.text;
      } else if (note.kind == ConstraintNote::kImmovable && note.rank > immovable_rank) {
        immovable_rank = note.rank;
        immovable_ = note.text;
      }
    }
  }
  std::stable_sort(order_.begin(), order_.end(),
                   [](const std::pair<double, std::pair<int, int>>& x,
                      const std::pair<double, std::pair<int, int>>& y) {
                     return x.first < y.first;
                   });
  int nup = 0, nlo = 0;
  for (int j = 0; j < na; ++j) {
    nup += std::isfinite(hi_[j]);
    nlo += std::isfinite(lo_[j]);
  }
  box_rows_ = nup + nlo;
  const int nrows = box_rows_ + static_cast<int>(order_.size());
  G_.setZero(nrows, na);
  h_.resize(nrows);
  int r = 0;
  for (int j = 0; j < na; ++j) {
    if (!std::isfinite(hi_[j])) continue;
    G_(r, j) = 1.0;
    h_[r++] = hi_[j];
  }
  for (int j = 0; j < na; ++j) {
    if (!std::isfinite(lo_[j])) continue;
    G_(r, j) = -1.0;
    h_[r++] = -lo_[j];
  }
  row_info_.clear();
  for (const auto& o : order_) {
    const Constraint& c = *constraints_[o.second.first];
    G_.row(r) = c.G().row(o.second.second);
    h_[r++] = c.h()[o.second.second];
    row_info_.push_back(&c.rowInfo()[o.second.second]);
  }
}

const Constraint* Stack::constraint(const std::string& type) const {
  for (size_t i = 0; i < constraints_.size(); ++i) {
    if (constraint_names_[i] == type) return constraints_[i].get();
  }
  return nullptr;
}

StackSolution Stack::solve(const ControllerParams& params) {
  StackSolution out;
  const int na = static_cast<int>(G_.cols());
  const int nrows = static_cast<int>(h_.size());
  const int nbox = box_rows_;
  auto t0 = Clock::now();
  // --- level 1 ---------------------------------------------------------------------------
  Level& l1 = levels_[0];
  QpProblem& qp1 = problems_[0];
  qp1.H.noalias() = l1.A.transpose() * l1.A;  // noalias: no temporary, the same product
  qp1.H.diagonal().array() += params.damping_level1;
  qp1.g.noalias() = -l1.A.transpose() * l1.b;
  qp1.G = G_;
  qp1.h = h_;
  QpStatus s1 = backends_[0]->solve(qp1.H, qp1.g, G_, h_, qp1.x);
  qp1.status = qpStatusName(s1);
  out.qp_status = qp1.status;
  if (s1 == QpStatus::kInfeasible) {
    // Rows with h < 0 (pairs inside d_s) exclude qdot = 0, the only other rows (limits,
    // pairs outside d_s) all admit it: soften just the violated rows, keeping "do not
    // approach" hard, and solve again. That problem is feasible whenever 0 is within the limits.
    std::vector<int> soft;
    bool any_deep = false;
    for (int r = nbox; r < nrows; ++r) {
      const bool relaxable = row_info_[r - nbox]->relaxable;
      if (relaxable) soft.push_back(r);
      any_deep = any_deep || (h_[r] < 0 && !relaxable);
    }
    if (!soft.empty() && !any_deep) {
      const int ns = static_cast<int>(soft.size());
      const double w = params.violation_weight;
      Eigen::MatrixXd Hr = Eigen::MatrixXd::Zero(na + ns, na + ns);
      Eigen::VectorXd gr = Eigen::VectorXd::Zero(na + ns);
      Hr.topLeftCorner(na, na) = qp1.H;
      gr.head(na) = qp1.g;
      Eigen::MatrixXd Gr = Eigen::MatrixXd::Zero(nrows + 2 * ns, na + ns);
      Eigen::VectorXd hr(nrows + 2 * ns);
      Gr.topLeftCorner(nrows, na) = G_;
      hr.head(nrows) = h_;
      for (int i = 0; i < ns; ++i) {
        Hr(na + i, na + i) = w;
        Gr(soft[i], na + i) = -1.0;       // g qdot - s <= rhs
        Gr(nrows + i, na + i) = -1.0;     // s >= 0
        hr[nrows + i] = 0.0;
        Gr(nrows + ns + i, na + i) = 1.0;  // s <= -rhs, i.e. g qdot <= 0
        hr[nrows + ns + i] = -h_[soft[i]];
      }
      Eigen::VectorXd xr;
      const QpStatus sr = backends_.back()->solve(Hr, gr, Gr, hr, xr);
      if (sr == QpStatus::kOptimal) {
        s1 = sr;
        qp1.x = xr.head(na);
        std::string names;
        for (int i = 0; i < ns; ++i) {
          h_[soft[i]] += std::max(0.0, xr[na + i]);  // later levels keep this relaxation
          const std::string* label = row_info_[soft[i] - nbox]->label;
          names += (i ? ", " : "") + (label ? *label : std::string("row"));
        }
        out.relaxed_rows = ns;
        out.qp_status = "relaxed";
        out.message = "level 1 QP infeasible with " + std::to_string(ns) +
                      " pair(s) inside d_s; their rows relaxed (no approach): " + names;
      } else {
        out.qp_status += "; relaxed: " + std::string(qpStatusName(sr));
      }
    }
  }
  out.qp1_us = microsSince(t0);
  if (s1 != QpStatus::kOptimal) {
    out.ok = false;
    out.level1_infeasible = s1 == QpStatus::kInfeasible;
    out.x = Eigen::VectorXd::Zero(na);
    clearProblemsFrom(2);
    return out;
  }
  out.ok = true;
  out.x = qp1.x;

  // --- levels 2..L: each in the null space of the levels before it ------------------------
  t0 = Clock::now();
  A_acc_ = l1.A;  // stacked task matrices of the solved levels
  for (size_t l = 1; l < levels_.size(); ++l) {
    Level& level = levels_[l];
    QpProblem& qp = problems_[l];
    qp.status.clear();
    qr_.setThreshold(1e-9);
    qr_.compute(A_acc_.transpose());
    const int rank = static_cast<int>(qr_.rank());
    const int k = na - rank;
    if (k <= 0) {
      qp = QpProblem();
      qp.status = "no_null_space";
      clearProblemsFrom(static_cast<int>(l) + 2);
      for (size_t m = l + 1; m < levels_.size(); ++m) problems_[m].status = "no_null_space";
      break;
    }
    Q_ = qr_.householderQ();
    N_ = Q_.rightCols(k);
    const Eigen::MatrixXd& N = N_;
    M_.noalias() = level.A.transpose() * level.A;
    M_.diagonal().array() += params.damping_level2;
    const Eigen::MatrixXd& M = M_;
    qp.H.noalias() = N.transpose() * M * N;
    qp.g.noalias() = N.transpose() * (M * out.x - level.A.transpose() * level.b);
    qp.G.noalias() = G_ * N;
    qp.h = h_ - G_ * out.x;
    const QpStatus s = backends_[l]->solve(qp.H, qp.g, qp.G, qp.h, qp.x);
    qp.status = qpStatusName(s);
    if (s != QpStatus::kOptimal) {
      out.qp_status += "; level " + std::to_string(l + 1) + ": " + qp.status + " (level " +
                       std::to_string(l) + " solution kept)";
      break;
    }
    out.x += N * qp.x;
    if (l + 1 < levels_.size()) {
      Eigen::MatrixXd next(A_acc_.rows() + level.A.rows(), na);
      next << A_acc_, level.A;
      A_acc_.swap(next);
    }
  }
  out.qp2_us = levels_.size() > 1 ? microsSince(t0) : 0.0;
  return out;
}

}  // namespace safe_teleop
