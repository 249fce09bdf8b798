#include "safe_teleop_core/controller.hpp"

#include <fnmatch.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace safe_teleop {

namespace {

using Clock = std::chrono::steady_clock;

double threadCpuMicros() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

double microsSince(const Clock::time_point& start) {
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

int armIndex(const std::string& arm) {
  if (arm == "left") return 0;
  if (arm == "right") return 1;
  throw std::invalid_argument("arm must be 'left' or 'right', got '" + arm + "'");
}

const ControllerParams& validated(const ControllerParams& p) {
  p.validate();
  return p;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> expandPairPatterns(
    const std::vector<CapsuleSpec>& capsules,
    const std::vector<std::pair<std::string, std::string>>& patterns,
    const std::vector<std::pair<std::string, std::string>>& exclude) {
  auto match = [](const std::string& pattern, const std::string& name) {
    return fnmatch(pattern.c_str(), name.c_str(), 0) == 0;
  };
  auto excluded = [&](const std::string& a, const std::string& b) {
    for (const auto& ex : exclude) {
      if ((match(ex.first, a) && match(ex.second, b)) || (match(ex.first, b) && match(ex.second, a))) {
        return true;
      }
    }
    return false;
  };
  std::vector<std::pair<std::string, std::string>> out;
  std::set<std::pair<std::string, std::string>> seen;
  for (const auto& pat : patterns) {
    bool any = false;
    for (const auto& ca : capsules) {
      if (!match(pat.first, ca.name)) continue;
      for (const auto& cb : capsules) {
        if (!match(pat.second, cb.name)) continue;
        any = true;
        if (ca.link == cb.link || ca.name == cb.name) continue;
        const auto key = ca.name < cb.name ? std::make_pair(ca.name, cb.name)
                                           : std::make_pair(cb.name, ca.name);
        if (excluded(ca.name, cb.name) || !seen.insert(key).second) continue;
        out.emplace_back(ca.name, cb.name);
      }
    }
    if (!any) {
      throw std::invalid_argument("collision pair pattern matches no capsule pair: " + pat.first +
                                  " | " + pat.second);
    }
  }
  return out;
}

Controller::Controller(const std::string& urdf_xml, const ControllerParams& params,
                       const std::vector<CapsuleSpec>& capsules,
                       const std::vector<std::pair<std::string, std::string>>& self_pairs)
    : model_(urdf_xml, validated(params).controlled_joints),
      params_(params),
      collision_(model_, capsules, self_pairs) {
  const int n = model_.dof();
  ee_link_[0] = model_.linkIndex(params_.left_ee_link);
  ee_link_[1] = model_.linkIndex(params_.right_ee_link);
  if (ee_link_[0] < 0) throw std::invalid_argument("unknown link " + params_.left_ee_link);
  if (ee_link_[1] < 0) throw std::invalid_argument("unknown link " + params_.right_ee_link);
  const auto& dofs = model_.dofs();
  bounds_.q_lower.resize(n);
  bounds_.q_upper.resize(n);
  bounds_.v_max.resize(n);
  bounds_.q_nominal.resize(n);
  for (int i = 0; i < n; ++i) {
    bounds_.q_lower[i] = dofs[i].lower + params_.position_margin;
    bounds_.q_upper[i] = dofs[i].upper - params_.position_margin;
    if (std::isfinite(dofs[i].lower) && bounds_.q_lower[i] > bounds_.q_upper[i]) {
      bounds_.q_lower[i] = bounds_.q_upper[i] = 0.5 * (dofs[i].lower + dofs[i].upper);
    }
    if (i < 2) {
      bounds_.v_max[i] = params_.base_linear_velocity_max;
    } else if (i == 2) {
      bounds_.v_max[i] = params_.base_angular_velocity_max;
    } else {
      bounds_.v_max[i] = (dofs[i].velocity > 0 ? dofs[i].velocity : 1.0) * params_.velocity_scale;
    }
    auto it = params_.q_nominal.find(dofs[i].name);
    if (it != params_.q_nominal.end()) {
      bounds_.q_nominal[i] = it->second;
    } else if (std::isfinite(dofs[i].lower) && std::isfinite(dofs[i].upper)) {
      bounds_.q_nominal[i] = 0.5 * (dofs[i].lower + dofs[i].upper);
    } else {
      bounds_.q_nominal[i] = 0.0;
    }
  }
  for (const auto& kv : params_.q_nominal) {
    bool known = false;
    for (const auto& d : dofs) known = known || d.name == kv.first;
    if (!known) throw std::invalid_argument("q_nominal names an unknown joint: " + kv.first);
  }
  const StackSetup setup{model_, params_};
  stack_.reset(new Stack(setup, params_.stack_levels, params_.stack_constraints,
                         params_.qp_backend));
  position_limits_ = stack_->constraint("joint_position_limits");  // looked up once, not per step
  self_rows_ = stack_->has("self_collision_damping");
  obstacle_rows_ = stack_->has("obstacle_damping");
  setUseBase(params_.use_base);
  q_ = Eigen::VectorXd::Zero(n);
  qdot_prev_ = Eigen::VectorXd::Zero(n);
}

std::vector<bool> Controller::activeMask() const {
  std::vector<bool> mask(model_.dof(), false);
  for (int d : active_) mask[d] = true;
  return mask;
}

void Controller::setUseBase(bool on) {
  params_.use_base = on;
  active_.clear();
  const auto& dofs = model_.dofs();
  for (int i = 0; i < model_.dof(); ++i) {
    if (i < KinematicModel::kBaseDofs && !params_.use_base) continue;
    if (!params_.use_head && (dofs[i].name == "head_1_joint" || dofs[i].name == "head_2_joint")) {
      continue;
    }
    active_.push_back(i);
  }
}

std::vector<std::pair<std::string, std::string>> Controller::selfPairs() const {
  std::vector<std::pair<std::string, std::string>> out;
  const auto& caps = collision_.capsules();
  for (const auto& p : collision_.selfPairs()) {
    out.emplace_back(caps[p.first].spec.name, caps[p.second].spec.name);
  }
  return out;
}

void Controller::setReference(const std::string& arm, const ArmReference& reference) {
  const int k = armIndex(arm);
  if (!reference.T_world_ee.matrix().allFinite() || !reference.twist.allFinite()) {
    throw std::invalid_argument("reference for the " + arm + " arm is not finite");
  }
  const Eigen::Matrix3d R = reference.T_world_ee.linear();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 ||
      std::abs(R.determinant() - 1.0) > 1e-6) {
    throw std::invalid_argument("reference for the " + arm + " arm is not a rigid transform");
  }
  if (reference.engaged) {
    ref_[k] = reference;
    ref_[k].valid = true;
    latched_[k] = false;
    return;
  }
  // Disengaged: the pose of the message is never a target. An arm that was engaged is released
  // here and holds the pose it has at the next step; an arm already held keeps its hold.
  holdArm(arm);
}

void Controller::holdArm(const std::string& arm) {
  const int k = armIndex(arm);
  if (ref_[k].valid && ref_[k].engaged) {
    ref_[k].engaged = false;
    latched_[k] = false;  // latchHeldArms() takes the measured pose at the next step
  } else if (!ref_[k].valid) {
    ref_[k].engaged = false;  // never referenced: latched at the next step
  }
}

bool Controller::armEngaged(const std::string& arm) const {
  const int k = armIndex(arm);
  return ref_[k].valid && ref_[k].engaged;
}

Eigen::Isometry3d Controller::heldPose(const std::string& arm) const {
  const int k = armIndex(arm);
  return ref_[k].T_world_ee;
}

void Controller::clearReferences() {
  for (int k = 0; k < 2; ++k) {
    ref_[k] = ArmReference();
    latched_[k] = false;
  }
}

void Controller::setObstacle(const std::string& id,
                             const std::vector<Eigen::Vector3d>& vertices_world,
                             const std::vector<Eigen::Vector3i>& triangles, double d_safety_m) {
  if (id.empty()) throw std::invalid_argument("obstacle id must not be empty");
  std::unique_ptr<ConvexObstacle> ob(new ConvexObstacle(vertices_world, triangles));
  setObstacle(id, std::move(ob), d_safety_m);
}

void Controller::setObstacle(const std::string& id, std::unique_ptr<ConvexObstacle> ob,
                             double d_safety_m) {
  collision_.setObstacle(id, std::move(ob), d_safety_m, params_.d_influence_m);
}

double Controller::obstacleSafetyDistance(const std::string& id) const {
  return collision_.obstacleSafetyDistance(id, params_.d_safety_m);
}

void Controller::setObstacleExcludedCapsules(const std::string& id,
                                             const std::vector<std::string>& patterns) {
  collision_.setObstacleExcludedCapsules(id, patterns);
}

std::vector<std::string> Controller::obstacleExcludedCapsules(const std::string& id) const {
  return collision_.obstacleExcludedCapsules(id);
}

bool Controller::removeObstacle(const std::string& id) { return collision_.removeObstacle(id); }
void Controller::clearObstacles() { collision_.clearObstacles(); }
std::vector<std::string> Controller::obstacleIds() const { return collision_.obstacleIds(); }
const ConvexObstacle* Controller::obstacle(const std::string& id) const {
  return collision_.obstacle(id);
}

void Controller::latchHeldArms() {
  for (int k = 0; k < 2; ++k) {
    const bool engaged = ref_[k].valid && ref_[k].engaged;
    if (!engaged && !latched_[k]) {
      ref_[k].T_world_ee = model_.linkPose(ee_link_[k]);
      ref_[k].twist.setZero();
      ref_[k].valid = true;
      ref_[k].engaged = false;
      latched_[k] = true;
    }
  }
}

std::vector<Controller::CapsuleWorld> Controller::capsulesAt(const Eigen::VectorXd& q) {
  model_.update(q);
  collision_.update(model_);
  std::vector<CapsuleWorld> out;
  for (const auto& c : collision_.capsules()) {
    out.push_back({c.spec.name, c.spec.link, c.a, c.b, c.spec.radius});
  }
  return out;
}

Eigen::Isometry3d Controller::linkPose(const Eigen::VectorXd& q, const std::string& link) {
  const int li = model_.linkIndex(link);
  if (li < 0) throw std::invalid_argument("unknown link " + link);
  model_.update(q);
  return model_.linkPose(li);
}

Matrix6Xd Controller::linkJacobian(const Eigen::VectorXd& q, const std::string& link) {
  const int li = model_.linkIndex(link);
  if (li < 0) throw std::invalid_argument("unknown link " + link);
  model_.update(q);
  Matrix6Xd J;
  model_.pointJacobian(li, model_.linkPose(li).translation(), J);
  return J;
}

StepResult Controller::step(const Eigen::VectorXd& q, double dt) {
  StepResult res = stepImpl(q, dt);
  // Acceleration limits start from what was commanded; after a failure that is zero.
  qdot_prev_ = res.status == "ok" ? res.qdot : Eigen::VectorXd::Zero(model_.dof());
  const double horizon = std::isfinite(dt) && dt > 0 ? std::max(dt, params_.command_horizon_s)
                                                      : params_.command_horizon_s;
  res.command_horizon_s = horizon;
  if (q.size() == model_.dof() && q.allFinite()) {
    res.q_command = q + res.qdot * horizon;
  } else {
    res.q_command = Eigen::VectorXd::Zero(model_.dof());
  }
  return res;
}

StepResult Controller::stepImpl(const Eigen::VectorXd& q, double dt) {
  const auto t_start = Clock::now();
  const double cpu_start = threadCpuMicros();
  const int n = model_.dof();
  StepResult res;
  res.qdot = Eigen::VectorXd::Zero(n);
  const double inf = std::numeric_limits<double>::infinity();
  res.min_self_distance_m = inf;
  res.min_obstacle_distance_m = inf;
  auto finish = [&]() {
    res.step_time_us = microsSince(t_start);
    res.step_cpu_us = threadCpuMicros() - cpu_start;
  };
  if (q.size() != n || !q.allFinite() || !std::isfinite(dt) || dt <= 0.0 || dt > 1.0) {
    res.status = "bad_input";
    res.message = q.size() != n ? "q has " + std::to_string(q.size()) + " entries, expected " +
                                      std::to_string(n)
                                : (!q.allFinite() ? "q is not finite"
                                                  : "dt must be in (0, 1] s");
    res.qp_status = "not_solved";
    finish();
    return res;
  }
  q_ = q;
  const double H = std::max(dt, params_.command_horizon_s);
  const StackContext ctx{model_,  params_,    q,       dt,      H,         active_,
                         bounds_, qdot_prev_, ref_,    ee_link_, collision_};

  // --- update the model, then the tasks ------------------------------------------------------
  auto t0 = Clock::now();
  model_.update(q);
  collision_.update(model_);
  const bool any_engaged = (ref_[0].valid && ref_[0].engaged) || (ref_[1].valid && ref_[1].engaged);
  latchHeldArms();
  stack_->updateTasks(ctx);
  res.kinematics_us = microsSince(t0);

  // --- distances ------------------------------------------------------------------------
  t0 = Clock::now();
  collision_.computeDistances(params_, self_rows_, obstacle_rows_, params_.avoidance);
  res.min_self_distance_m = collision_.minSelfDistance();
  res.min_obstacle_distance_m = collision_.minObstacleDistance();
  res.distance_queries = collision_.distanceQueries();
  res.dropped_pairs = collision_.droppedPairs();
  res.distances_us = microsSince(t0);

  if (!any_engaged) {
    res.pairs = std::move(collision_.pairs());
    res.status = "idle";
    res.message = "no arm engaged: holding position";
    res.qp_status = "not_solved";
    finish();
    return res;
  }

  // --- constraints, then the stack ----------------------------------------------------------
  const int na = static_cast<int>(active_.size());
  stack_->updateConstraints(ctx);
  stack_->assemble(na);
  std::vector<PairInfo>& pairs = collision_.pairs();
  res.active_pairs.reserve(stack_->rowInfo().size());
  for (const ConstraintRow* row : stack_->rowInfo()) {
    if (row->pair_index >= 0) pairs[row->pair_index].in_qp = true;
    if (row->label) res.active_pairs.push_back(*row->label);
  }
  res.constraint_rows = stack_->rows() - stack_->boxRows();
  const std::string& dropped = stack_->immovableNote();
  const std::string& deep = stack_->deepNote();
  StackSolution sol = stack_->solve(params_);
  res.qp_status = sol.qp_status;
  res.relaxed_rows = sol.relaxed_rows;
  res.message = sol.message;
  res.qp1_us = sol.qp1_us;
  res.qp2_us = sol.qp2_us;
  if (!sol.ok) {
    res.status = sol.level1_infeasible ? "qp_infeasible" : "qp_failed";
    res.message = std::string("level 1 QP: ") + res.qp_status +
                  (dropped.empty() ? "" : "; immovable pair below d_s: " + dropped) +
                  (deep.empty() ? "" : "; " + deep);
    res.pairs = std::move(pairs);
    finish();
    return res;
  }
  const Eigen::VectorXd& x = sol.x;

  // --- checks ---------------------------------------------------------------------------
  const Eigen::VectorXd slack = stack_->h() - stack_->G() * x;
  if (!x.allFinite() || (slack.size() > 0 && slack.minCoeff() < -1e-6)) {
    res.status = x.allFinite() ? "qp_failed" : "nan";
    res.message = x.allFinite() ? "solution violates a constraint by " +
                                      std::to_string(-slack.minCoeff())
                                : "solution is not finite";
    res.pairs = std::move(pairs);
    finish();
    return res;
  }
  const int nbox = stack_->boxRows();
  const auto& info = stack_->rowInfo();
  for (size_t r = 0; r < info.size(); ++r) {
    if (info[r]->pair_index >= 0 && slack[nbox + static_cast<int>(r)] < 1e-6) {
      pairs[info[r]->pair_index].active = true;
    }
  }
  for (int j = 0; j < na; ++j) res.qdot[active_[j]] = x[j];
  if (position_limits_ != nullptr) {
    std::vector<std::string> dof_names;  // filled on the first dof at its limit (rarely)
    for (int j = 0; j < na; ++j) {
      if (x[j] >= position_limits_->upper()[j] - 1e-6 ||
          x[j] <= position_limits_->lower()[j] + 1e-6) {
        if (dof_names.empty()) dof_names = model_.dofNames();
        res.limiting_joints.push_back(dof_names[active_[j]]);
      }
    }
  }
  if (!deep.empty()) res.message = res.message.empty() ? deep : res.message + "; " + deep;
  res.pairs = std::move(pairs);
  // --- certify the commanded point q + qdot H with exact distances --------------------------
  res.min_command_margin_m = inf;
  if (stack_->certify() && params_.avoidance &&
      (!collision_.selfPairs().empty() || collision_.hasObstacles())) {
    t0 = Clock::now();
    const CertifyResult c = certifier_.certify(model_, collision_, params_, q, res.qdot, H);
    res.command_scale = c.scale;
    res.min_command_margin_m = c.margin;
    res.certify_us = microsSince(t0);
  }
  res.status = "ok";
  finish();
  return res;
}

}  // namespace safe_teleop
