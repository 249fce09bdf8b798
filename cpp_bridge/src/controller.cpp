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

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("controller parameter " + what);
}

int armIndex(const std::string& arm) {
  if (arm == "left") return 0;
  if (arm == "right") return 1;
  throw std::invalid_argument("arm must be 'left' or 'right', got '" + arm + "'");
}

// Orientation error (rad, world frame) that rotates R_current toward R_target.
Eigen::Vector3d orientationError(const Eigen::Matrix3d& R_target, const Eigen::Matrix3d& R_current) {
  Eigen::Quaterniond qe(R_target * R_current.transpose());
  qe.normalize();
  if (qe.w() < 0) qe.coeffs() *= -1.0;
  return 2.0 * qe.vec();
}

Eigen::Vector3d saturate(const Eigen::Vector3d& v, double max_norm) {
  const double n = v.norm();
  return n > max_norm && n > 0 ? Eigen::Vector3d(v * (max_norm / n)) : v;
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

ControllerParams ControllerParams::tiagoDefaults() {
  ControllerParams p;
  p.controlled_joints = {"torso_lift_joint"};
  for (const char* side : {"left", "right"}) {
    for (int i = 1; i <= 7; ++i) {
      p.controlled_joints.push_back(std::string("arm_") + side + "_" + std::to_string(i) +
                                    "_joint");
    }
  }
  p.controlled_joints.push_back("head_1_joint");
  p.controlled_joints.push_back("head_2_joint");
  return p;
}

void ControllerParams::validate() const {
  require(!controlled_joints.empty(), "controlled_joints must not be empty");
  require(!left_ee_link.empty() && !right_ee_link.empty(), "ee links must be named");
  auto finite_nonneg = [](double v) { return std::isfinite(v) && v >= 0.0; };
  require(finite_nonneg(weight_left) && finite_nonneg(weight_right), "weights must be >= 0");
  require(finite_nonneg(orientation_weight), "orientation_weight must be >= 0");
  require(finite_nonneg(gain_position) && finite_nonneg(gain_orientation), "gains must be >= 0");
  require(max_position_error_m > 0 && std::isfinite(max_position_error_m),
          "max_position_error_m must be > 0");
  require(max_orientation_error_rad > 0 && std::isfinite(max_orientation_error_rad),
          "max_orientation_error_rad must be > 0");
  require(damping_level1 > 0 && std::isfinite(damping_level1), "damping_level1 must be > 0");
  require(hold_weight_scale > 0 && std::isfinite(hold_weight_scale),
          "hold_weight_scale must be > 0");
  require(damping_level2 > 0 && std::isfinite(damping_level2), "damping_level2 must be > 0");
  require(finite_nonneg(posture_gain), "posture_gain must be >= 0");
  require(finite_nonneg(posture_weight) && finite_nonneg(posture_weight_base),
          "posture weights must be >= 0");
  require(velocity_scale > 0 && velocity_scale <= 1.0, "velocity_scale must be in (0, 1]");
  require(finite_nonneg(position_margin), "position_margin must be >= 0");
  require(base_linear_velocity_max > 0 && std::isfinite(base_linear_velocity_max),
          "base_linear_velocity_max must be > 0");
  require(base_angular_velocity_max > 0 && std::isfinite(base_angular_velocity_max),
          "base_angular_velocity_max must be > 0");
  require(std::isfinite(d_safety_m) && d_safety_m >= 0, "d_safety_m must be >= 0");
  require(std::isfinite(d_influence_m) && d_influence_m > d_safety_m,
          "d_influence_m must be > d_safety_m");
  require(epsilon > 0 && epsilon <= 1.0, "epsilon must be in (0, 1]");
  require(max_pairs >= 0, "max_pairs must be >= 0");
  require(max_separation_velocity_mps > 0 && std::isfinite(max_separation_velocity_mps),
          "max_separation_velocity_mps must be > 0");
  require(violation_weight > 0 && std::isfinite(violation_weight),
          "violation_weight must be > 0");
  require(max_recovery_depth_m >= 0 && std::isfinite(max_recovery_depth_m),
          "max_recovery_depth_m must be >= 0");
  require(finite_nonneg(command_horizon_s) && command_horizon_s <= 1.0,
          "command_horizon_s must be in [0, 1] s");
  require(finite_nonneg(command_check_tolerance_m), "command_check_tolerance_m must be >= 0");
  require(finite_nonneg(max_joint_acceleration), "max_joint_acceleration must be >= 0");
  require(max_feedforward_linear_mps >= 0 && std::isfinite(max_feedforward_linear_mps),
          "max_feedforward_linear_mps must be >= 0");
  require(max_feedforward_angular_radps >= 0 && std::isfinite(max_feedforward_angular_radps),
          "max_feedforward_angular_radps must be >= 0");
  for (const auto& kv : q_nominal) {
    require(std::isfinite(kv.second), "q_nominal[" + kv.first + "] must be finite");
  }
}

Controller::Controller(const std::string& urdf_xml, const ControllerParams& params,
                       const std::vector<CapsuleSpec>& capsules,
                       const std::vector<std::pair<std::string, std::string>>& self_pairs)
    : model_(urdf_xml, params.controlled_joints), params_(params), capsules_(capsules) {
  params_.validate();
  const int n = model_.dof();
  ee_link_[0] = model_.linkIndex(params_.left_ee_link);
  ee_link_[1] = model_.linkIndex(params_.right_ee_link);
  if (ee_link_[0] < 0) throw std::invalid_argument("unknown link " + params_.left_ee_link);
  if (ee_link_[1] < 0) throw std::invalid_argument("unknown link " + params_.right_ee_link);
  std::map<std::string, int> by_name;
  for (const auto& spec : capsules) {
    const int link = model_.linkIndex(spec.link);
    if (link < 0) throw std::invalid_argument("capsule " + spec.name + ": unknown link " + spec.link);
    if (!(spec.radius > 0) || !std::isfinite(spec.radius) || !spec.p0.allFinite() ||
        !spec.p1.allFinite()) {
      throw std::invalid_argument("capsule " + spec.name + ": bad geometry");
    }
    if (by_name.count(spec.name)) throw std::invalid_argument("capsule named twice: " + spec.name);
    by_name[spec.name] = static_cast<int>(caps_.size());
    caps_.push_back({spec, link, spec.p0, spec.p1});
  }
  std::set<std::pair<int, int>> seen;
  for (const auto& pr : self_pairs) {
    auto ia = by_name.find(pr.first);
    auto ib = by_name.find(pr.second);
    if (ia == by_name.end() || ib == by_name.end()) {
      throw std::invalid_argument("self-collision pair names an unknown capsule: " + pr.first +
                                  "|" + pr.second);
    }
    if (ia->second == ib->second) continue;
    const auto key = std::make_pair(std::min(ia->second, ib->second),
                                    std::max(ia->second, ib->second));
    if (seen.insert(key).second) self_pairs_.push_back(std::make_pair(ia->second, ib->second));
  }
  const auto& dofs = model_.dofs();
  q_lower_.resize(n);
  q_upper_.resize(n);
  v_max_.resize(n);
  q_nominal_.resize(n);
  for (int i = 0; i < n; ++i) {
    q_lower_[i] = dofs[i].lower + params_.position_margin;
    q_upper_[i] = dofs[i].upper - params_.position_margin;
    if (std::isfinite(dofs[i].lower) && q_lower_[i] > q_upper_[i]) {
      q_lower_[i] = q_upper_[i] = 0.5 * (dofs[i].lower + dofs[i].upper);
    }
    if (i < 2) {
      v_max_[i] = params_.base_linear_velocity_max;
    } else if (i == 2) {
      v_max_[i] = params_.base_angular_velocity_max;
    } else {
      v_max_[i] = (dofs[i].velocity > 0 ? dofs[i].velocity : 1.0) * params_.velocity_scale;
    }
    auto it = params_.q_nominal.find(dofs[i].name);
    if (it != params_.q_nominal.end()) {
      q_nominal_[i] = it->second;
    } else if (std::isfinite(dofs[i].lower) && std::isfinite(dofs[i].upper)) {
      q_nominal_[i] = 0.5 * (dofs[i].lower + dofs[i].upper);
    } else {
      q_nominal_[i] = 0.0;
    }
  }
  for (const auto& kv : params_.q_nominal) {
    bool known = false;
    for (const auto& d : dofs) known = known || d.name == kv.first;
    if (!known) throw std::invalid_argument("q_nominal names an unknown joint: " + kv.first);
  }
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
  for (const auto& p : self_pairs_) out.emplace_back(caps_[p.first].spec.name, caps_[p.second].spec.name);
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
  if (id.empty()) throw std::invalid_argument("obstacle id must not be empty");
  if (!ob) throw std::invalid_argument("obstacle " + id + " is null");
  if (!std::isnan(d_safety_m) &&
      !(std::isfinite(d_safety_m) && d_safety_m >= 0 && d_safety_m < params_.d_influence_m)) {
    throw std::invalid_argument("obstacle " + id + ": d_safety_m must be in [0, d_influence_m)");
  }
  obstacles_[id] = std::move(ob);
  if (std::isnan(d_safety_m)) {
    obstacle_d_safety_.erase(id);
  } else {
    obstacle_d_safety_[id] = d_safety_m;
  }
}

double Controller::obstacleSafetyDistance(const std::string& id) const {
  if (!obstacles_.count(id)) throw std::invalid_argument("no obstacle " + id);
  auto it = obstacle_d_safety_.find(id);
  return it == obstacle_d_safety_.end() ? params_.d_safety_m : it->second;
}

bool Controller::removeObstacle(const std::string& id) {
  obstacle_d_safety_.erase(id);
  return obstacles_.erase(id) > 0;
}
void Controller::clearObstacles() {
  obstacles_.clear();
  obstacle_d_safety_.clear();
}

std::vector<std::string> Controller::obstacleIds() const {
  std::vector<std::string> ids;
  for (const auto& kv : obstacles_) ids.push_back(kv.first);
  return ids;
}

const ConvexObstacle* Controller::obstacle(const std::string& id) const {
  auto it = obstacles_.find(id);
  return it == obstacles_.end() ? nullptr : it->second.get();
}

void Controller::updateCapsules() {
  for (auto& c : caps_) {
    const Eigen::Isometry3d& T = model_.linkPose(c.link);
    c.a = T * c.spec.p0;
    c.b = T * c.spec.p1;
  }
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
  updateCapsules();
  std::vector<CapsuleWorld> out;
  for (const auto& c : caps_) out.push_back({c.spec.name, c.spec.link, c.a, c.b, c.spec.radius});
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

double Controller::commandMargin(const Eigen::VectorXd& q, const std::vector<double>& self_now,
                                 const std::vector<std::vector<double>>& obstacle_now) {
  model_.update(q);
  updateCapsules();
  const double tol = params_.command_check_tolerance_m;
  double margin = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < self_pairs_.size(); ++i) {
    const Capsule& ca = caps_[self_pairs_[i].first];
    const Capsule& cb = caps_[self_pairs_[i].second];
    const double required = std::min(params_.d_safety_m, self_now[i]) - tol;
    // Cheap bound first: segment distance minus radii is exact for capsules, so compute it.
    const DistanceResult d =
        capsuleCapsuleDistance(ca.a, ca.b, ca.spec.radius, cb.a, cb.b, cb.spec.radius);
    margin = std::min(margin, d.distance - required);
  }
  size_t k = 0;
  for (const auto& kv : obstacles_) {
    const ConvexObstacle& ob = *kv.second;
    const auto own = obstacle_d_safety_.find(kv.first);
    const double d_s = own == obstacle_d_safety_.end() ? params_.d_safety_m : own->second;
    for (size_t ci = 0; ci < caps_.size(); ++ci) {
      const Capsule& c = caps_[ci];
      const double required = std::min(d_s, obstacle_now[k][ci]) - tol;
      double s = 0, t = 0;
      closestPointsSegments(c.a, c.b, ob.center(), ob.center(), s, t);
      const double lower_bound =
          (c.a + s * (c.b - c.a) - ob.center()).norm() - c.spec.radius - ob.boundingRadius();
      if (lower_bound - required > margin || lower_bound > required + d_s) continue;
      const double plane_bound = ob.separationLowerBound(c.a, c.b, c.spec.radius);
      if (plane_bound - required > margin || plane_bound > required + d_s) continue;
      margin = std::min(margin, ob.distanceToCapsule(c.a, c.b, c.spec.radius).distance - required);
    }
    ++k;
  }
  return margin;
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
  if (q.size() != n || !q.allFinite() || !std::isfinite(dt) || dt <= 0.0 || dt > 1.0) {
    res.status = "bad_input";
    res.message = q.size() != n ? "q has " + std::to_string(q.size()) + " entries, expected " +
                                      std::to_string(n)
                                : (!q.allFinite() ? "q is not finite"
                                                  : "dt must be in (0, 1] s");
    res.qp_status = "not_solved";
    res.step_time_us = microsSince(t_start);
    res.step_cpu_us = threadCpuMicros() - cpu_start;
    return res;
  }
  q_ = q;

  // --- kinematics -----------------------------------------------------------------------
  auto t0 = Clock::now();
  model_.update(q);
  updateCapsules();
  const bool any_engaged = (ref_[0].valid && ref_[0].engaged) || (ref_[1].valid && ref_[1].engaged);
  latchHeldArms();
  const int na = static_cast<int>(active_.size());
  Eigen::MatrixXd A(12, na);
  Eigen::VectorXd b(12);
  Matrix6Xd J;
  const double sw_or = std::sqrt(params_.orientation_weight);
  for (int k = 0; k < 2; ++k) {
    const Eigen::Isometry3d& T = model_.linkPose(ee_link_[k]);
    model_.pointJacobian(ee_link_[k], T.translation(), J);
    const ArmReference& r = ref_[k];
    Eigen::Matrix<double, 6, 1> xdot;
    const Eigen::Vector3d v_ff = saturate(r.twist.head<3>(), params_.max_feedforward_linear_mps);
    const Eigen::Vector3d w_ff = saturate(r.twist.tail<3>(), params_.max_feedforward_angular_radps);
    xdot.head<3>() = v_ff +
                     params_.gain_position *
                         saturate(r.T_world_ee.translation() - T.translation(),
                                  params_.max_position_error_m);
    xdot.tail<3>() = w_ff +
                     params_.gain_orientation *
                         saturate(orientationError(r.T_world_ee.linear(), T.linear()),
                                  params_.max_orientation_error_rad);
    const double held = (r.valid && r.engaged) ? 1.0 : params_.hold_weight_scale;
    const double sw = std::sqrt(held * (k == 0 ? params_.weight_left : params_.weight_right));
    for (int row = 0; row < 6; ++row) {
      const double w = sw * (row < 3 ? 1.0 : sw_or);
      for (int j = 0; j < na; ++j) A(6 * k + row, j) = w * J(row, active_[j]);
      b[6 * k + row] = w * xdot[row];
    }
  }
  res.kinematics_us = microsSince(t0);

  // --- distances ------------------------------------------------------------------------
  t0 = Clock::now();
  std::vector<Row> rows;
  const double d_i = params_.d_influence_m;
  const double inf_d = std::numeric_limits<double>::infinity();
  std::vector<double> self_now(self_pairs_.size(), inf_d);
  std::vector<std::vector<double>> obstacle_now(obstacles_.size(),
                                                std::vector<double>(caps_.size(), inf_d));
  size_t obstacle_k = 0;
  for (const auto& pr : self_pairs_) {
    const Capsule& ca = caps_[pr.first];
    const Capsule& cb = caps_[pr.second];
    const DistanceResult d =
        capsuleCapsuleDistance(ca.a, ca.b, ca.spec.radius, cb.a, cb.b, cb.spec.radius);
    res.min_self_distance_m = std::min(res.min_self_distance_m, d.distance);
    self_now[res.pairs.size()] = d.distance;
    PairInfo info;
    info.a = ca.spec.name;
    info.b = cb.spec.name;
    info.distance = d.distance;
    info.point_a = d.point_a;
    info.point_b = d.point_b;
    res.pairs.push_back(info);
    if (d.distance < d_i) {
      rows.push_back({d.distance, pr.first, pr.second, d.point_a, d.point_b, d.normal,
                      res.pairs.size() - 1, params_.d_safety_m});
    }
  }
  for (const auto& kv : obstacles_) {
    const ConvexObstacle& ob = *kv.second;
    const auto own = obstacle_d_safety_.find(kv.first);
    const double d_s_ob = own == obstacle_d_safety_.end() ? params_.d_safety_m : own->second;
    for (int ci = 0; ci < static_cast<int>(caps_.size()); ++ci) {
      const Capsule& c = caps_[ci];
      // Broad phase: obstacle bounding sphere against the capsule.
      double s = 0, t = 0;
      closestPointsSegments(c.a, c.b, ob.center(), ob.center(), s, t);
      const double lower_bound =
          (c.a + s * (c.b - c.a) - ob.center()).norm() - c.spec.radius - ob.boundingRadius();
      if (lower_bound > d_i) {
        res.min_obstacle_distance_m = std::min(res.min_obstacle_distance_m, lower_bound);
        continue;
      }
      // Second broad phase: the capsule's box grown by d_i against the obstacle's box.
      const double grow = c.spec.radius + d_i;
      const Eigen::Vector3d c_lo = c.a.cwiseMin(c.b).array() - grow;
      const Eigen::Vector3d c_hi = c.a.cwiseMax(c.b).array() + grow;
      const Eigen::Vector3d gap =
          (ob.boxMin() - c_hi).cwiseMax(c_lo - ob.boxMax()).cwiseMax(0.0);
      if (gap.maxCoeff() > 0.0) {
        // The boxes are apart along an axis: distance > d_i (+ the gap along that axis).
        res.min_obstacle_distance_m =
            std::min(res.min_obstacle_distance_m, std::max(lower_bound, d_i + gap.maxCoeff()));
        continue;
      }
      // Third: the separating plane normal to the centre-to-capsule axis.
      const double plane_bound = ob.separationLowerBound(c.a, c.b, c.spec.radius);
      if (plane_bound > d_i) {
        res.min_obstacle_distance_m = std::min(res.min_obstacle_distance_m, plane_bound);
        continue;
      }
      ++res.distance_queries;
      const DistanceResult d = ob.distanceToCapsule(c.a, c.b, c.spec.radius);
      obstacle_now[obstacle_k][ci] = d.distance;
      res.min_obstacle_distance_m = std::min(res.min_obstacle_distance_m, d.distance);
      PairInfo info;
      info.a = c.spec.name;
      info.b = "obstacle:" + kv.first;
      info.obstacle = true;
      info.distance = d.distance;
      info.point_a = d.point_a;
      info.point_b = d.point_b;
      res.pairs.push_back(info);
      if (d.distance < d_i) {
        rows.push_back({d.distance, ci, -1, d.point_a, d.point_b, d.normal, res.pairs.size() - 1,
                        d_s_ob});
      }
    }
    ++obstacle_k;
  }
  res.distances_us = microsSince(t0);

  if (!any_engaged) {
    res.status = "idle";
    res.message = "no arm engaged: holding position";
    res.qp_status = "not_solved";
    res.step_time_us = microsSince(t_start);
    res.step_cpu_us = threadCpuMicros() - cpu_start;
    return res;
  }

  // --- constraints ----------------------------------------------------------------------
  std::vector<Row> kept;
  if (params_.avoidance) {
    std::sort(rows.begin(), rows.end(),
              [](const Row& x, const Row& y) { return x.distance < y.distance; });
    Matrix3Xd Ja, Jb;
    for (const Row& r : rows) {
      if (static_cast<int>(kept.size()) >= params_.max_pairs) break;
      kept.push_back(r);
    }
    res.dropped_pairs = static_cast<int>(rows.size() - kept.size());  // the farthest ones
  }
  const int nc = static_cast<int>(kept.size());
  Eigen::MatrixXd G(2 * na + nc, na);
  Eigen::VectorXd h(2 * na + nc);
  G.setZero();
  // Every row is written over the commanded horizon H: the point q + qdot H is what is sent.
  const double H = std::max(dt, params_.command_horizon_s);
  const double a_dt = params_.max_joint_acceleration * dt;
  for (int j = 0; j < na; ++j) {
    const int d = active_[j];
    const double v = v_max_[d];
    double lo = -v, hi = v;
    if (std::isfinite(q_lower_[d])) lo = std::max(-v, std::min(0.0, (q_lower_[d] - q[d]) / H));
    if (std::isfinite(q_upper_[d])) hi = std::min(v, std::max(0.0, (q_upper_[d] - q[d]) / H));
    if (a_dt > 0) {  // speed up by at most a dt; slowing toward 0 is free (0 stays feasible)
      lo = std::max(lo, std::min(0.0, qdot_prev_[d] - a_dt));
      hi = std::min(hi, std::max(0.0, qdot_prev_[d] + a_dt));
    }
    G(j, j) = 1.0;
    h[j] = hi;
    G(na + j, j) = -1.0;
    h[na + j] = -lo;
  }
  std::vector<int> row_of_kept(nc, -1);
  int nrows = 2 * na;
  std::string dropped;
  std::string deep;                // the first pair too deep to relax, for the failure message
  std::vector<bool> relaxable;     // per QP damping row: inside d_s but recoverable
  {
    Matrix3Xd Ja, Jb;
    for (int r = 0; r < nc; ++r) {
      const Row& row = kept[r];
      model_.pointJacobianLinear(caps_[row.capsule_a].link, row.point_a, Ja);
      Eigen::RowVectorXd g_full = row.normal.transpose() * Ja;
      if (row.capsule_b >= 0) {
        model_.pointJacobianLinear(caps_[row.capsule_b].link, row.point_b, Jb);
        g_full -= row.normal.transpose() * Jb;
      }
      Eigen::RowVectorXd g_row(na);
      for (int j = 0; j < na; ++j) g_row[j] = g_full[active_[j]];
      // Velocity damping; a pair already inside d_s (but not deeper than max_recovery_depth_m
      // into the other body) is asked to separate at most max_separation_velocity_mps.
      double rhs = params_.epsilon * (row.distance - row.d_safety) / H;
      const bool recoverable = row.distance >= -params_.max_recovery_depth_m;
      if (recoverable) rhs = std::max(rhs, -params_.max_separation_velocity_mps);
      if (!recoverable) {
        // Deeper than max_recovery_depth_m (an obstacle placed on the robot, a wrong frame):
        // no separation speed is demanded, any motion that does not approach is allowed
        // (n^T J qdot <= 0), so the robot can be driven out instead of freezing.
        rhs = 0.0;
        if (deep.empty()) {
          deep = res.pairs[row.pair_index].a + "|" + res.pairs[row.pair_index].b + " is " +
                 std::to_string(static_cast<int>(std::round(-row.distance * 1000))) +
                 " mm inside (deeper than max_recovery_depth_m: only motions that do not "
                 "approach are allowed)";
        }
      }
      if (g_row.norm() < 1e-9) {
        // The pair cannot move relative to each other with the active dofs: nothing to constrain.
        if (rhs < 0) dropped = res.pairs[row.pair_index].a + "|" + res.pairs[row.pair_index].b;
        continue;
      }
      G.row(nrows) = g_row;
      h[nrows] = rhs;
      relaxable.push_back(recoverable && rhs < 0);
      row_of_kept[r] = nrows;
      res.pairs[row.pair_index].in_qp = true;
      res.active_pairs.push_back(res.pairs[row.pair_index].a + "|" + res.pairs[row.pair_index].b);
      ++nrows;
    }
  }
  G.conservativeResize(nrows, na);
  h.conservativeResize(nrows);
  res.constraint_rows = nrows - 2 * na;

  // --- level 1 --------------------------------------------------------------------------
  t0 = Clock::now();
  qp1_.H = A.transpose() * A;
  qp1_.H.diagonal().array() += params_.damping_level1;
  qp1_.g = -A.transpose() * b;
  qp1_.G = G;
  qp1_.h = h;
  QpStatus s1 = solver1_.solve(qp1_.H, qp1_.g, G, h, qp1_.x);
  qp1_.status = qpStatusName(s1);
  res.qp_status = qp1_.status;
  if (s1 == QpStatus::kInfeasible) {
    // Rows with rhs < 0 (pairs inside d_s) exclude qdot = 0, the only other rows (limits,
    // pairs outside d_s) all admit it: soften just the violated rows, keeping "do not
    // approach" hard, and solve again. That problem is feasible whenever 0 is within the limits.
    std::vector<int> soft;
    bool any_deep = false;
    for (int r = 2 * na; r < nrows; ++r) {
      if (relaxable[r - 2 * na]) soft.push_back(r);
      any_deep = any_deep || (h[r] < 0 && !relaxable[r - 2 * na]);
    }
    if (!soft.empty() && !any_deep) {
      const int ns = static_cast<int>(soft.size());
      const double w = params_.violation_weight;
      Eigen::MatrixXd Hr = Eigen::MatrixXd::Zero(na + ns, na + ns);
      Eigen::VectorXd gr = Eigen::VectorXd::Zero(na + ns);
      Hr.topLeftCorner(na, na) = qp1_.H;
      gr.head(na) = qp1_.g;
      Eigen::MatrixXd Gr = Eigen::MatrixXd::Zero(nrows + 2 * ns, na + ns);
      Eigen::VectorXd hr(nrows + 2 * ns);
      Gr.topLeftCorner(nrows, na) = G;
      hr.head(nrows) = h;
      for (int i = 0; i < ns; ++i) {
        Hr(na + i, na + i) = w;
        Gr(soft[i], na + i) = -1.0;       // g qdot - s <= rhs
        Gr(nrows + i, na + i) = -1.0;     // s >= 0
        hr[nrows + i] = 0.0;
        Gr(nrows + ns + i, na + i) = 1.0;  // s <= -rhs, i.e. g qdot <= 0
        hr[nrows + ns + i] = -h[soft[i]];
      }
      Eigen::VectorXd xr;
      const QpStatus sr = solver1r_.solve(Hr, gr, Gr, hr, xr);
      if (sr == QpStatus::kOptimal) {
        s1 = sr;
        qp1_.x = xr.head(na);
        std::string names;
        for (int i = 0; i < ns; ++i) {
          h[soft[i]] += std::max(0.0, xr[na + i]);  // later levels keep this relaxation
          names += (i ? ", " : "") + res.active_pairs[soft[i] - 2 * na];
        }
        res.relaxed_rows = ns;
        res.qp_status = "relaxed";
        res.message = "level 1 QP infeasible with " + std::to_string(ns) +
                      " pair(s) inside d_s; their rows relaxed (no approach): " + names;
      } else {
        res.qp_status += "; relaxed: " + std::string(qpStatusName(sr));
      }
    }
  }
  res.qp1_us = microsSince(t0);
  if (s1 != QpStatus::kOptimal) {
    res.status = s1 == QpStatus::kInfeasible ? "qp_infeasible" : "qp_failed";
    res.message = std::string("level 1 QP: ") + res.qp_status +
                  (dropped.empty() ? "" : "; immovable pair below d_s: " + dropped) +
                  (deep.empty() ? "" : "; " + deep);
    qp2_ = QpProblem();
    res.step_time_us = microsSince(t_start);
    res.step_cpu_us = threadCpuMicros() - cpu_start;
    return res;
  }
  Eigen::VectorXd x = qp1_.x;

  // --- level 2: postural task in the null space of level 1 ---------------------------------
  t0 = Clock::now();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A.transpose());
  qr.setThreshold(1e-9);
  const int rank = static_cast<int>(qr.rank());
  const int k = na - rank;
  qp2_ = QpProblem();
  if (k > 0) {
    const Eigen::MatrixXd Q = qr.householderQ();
    const Eigen::MatrixXd N = Q.rightCols(k);
    Eigen::VectorXd w(na), v_post(na);
    for (int j = 0; j < na; ++j) {
      const int d = active_[j];
      w[j] = d < KinematicModel::kBaseDofs ? params_.posture_weight_base : params_.posture_weight;
      v_post[j] = params_.posture_gain * (q_nominal_[d] - q[d]);
    }
    Eigen::VectorXd wl = w.array() + params_.damping_level2;
    qp2_.H = N.transpose() * wl.asDiagonal() * N;
    qp2_.g = N.transpose() * (wl.cwiseProduct(x) - w.cwiseProduct(v_post));
    qp2_.G = G * N;
    qp2_.h = h - G * x;
    const QpStatus s2 = solver2_.solve(qp2_.H, qp2_.g, qp2_.G, qp2_.h, qp2_.x);
    qp2_.status = qpStatusName(s2);
    if (s2 == QpStatus::kOptimal) {
      x += N * qp2_.x;
    } else {
      res.qp_status += "; level 2: " + qp2_.status + " (level 1 solution kept)";
    }
  } else {
    qp2_.status = "no_null_space";
  }
  res.qp2_us = microsSince(t0);

  // --- checks ---------------------------------------------------------------------------
  const Eigen::VectorXd slack = h - G * x;
  if (!x.allFinite() || (slack.size() > 0 && slack.minCoeff() < -1e-6)) {
    res.status = x.allFinite() ? "qp_failed" : "nan";
    res.message = x.allFinite() ? "solution violates a constraint by " +
                                      std::to_string(-slack.minCoeff())
                                : "solution is not finite";
    res.step_time_us = microsSince(t_start);
    res.step_cpu_us = threadCpuMicros() - cpu_start;
    return res;
  }
  for (int r = 0; r < nc; ++r) {
    if (row_of_kept[r] >= 0 && slack[row_of_kept[r]] < 1e-6) {
      res.pairs[kept[r].pair_index].active = true;
    }
  }
  for (int j = 0; j < na; ++j) res.qdot[active_[j]] = x[j];
  if (!deep.empty()) res.message = res.message.empty() ? deep : res.message + "; " + deep;
  // --- certify the commanded point q + qdot H with exact distances --------------------------
  res.min_command_margin_m = std::numeric_limits<double>::infinity();
  if (params_.avoidance && (!self_pairs_.empty() || !obstacles_.empty())) {
    t0 = Clock::now();
    double margin = commandMargin(q + res.qdot * H, self_now, obstacle_now);
    if (margin < 0) {
      double lo = 0.0, hi = 1.0;  // q itself passes: required <= d_now
      for (int it = 0; it < 10; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (commandMargin(q + res.qdot * (mid * H), self_now, obstacle_now) >= 0) {
          lo = mid;
        } else {
          hi = mid;
        }
      }
      res.command_scale = lo;
      res.qdot *= lo;
      margin = commandMargin(q + res.qdot * H, self_now, obstacle_now);
    }
    res.min_command_margin_m = margin;
    model_.update(q);  // leave the model at the measured q
    updateCapsules();
    res.certify_us = microsSince(t0);
  }
  res.status = "ok";
  res.step_time_us = microsSince(t_start);
  res.step_cpu_us = threadCpuMicros() - cpu_start;
  return res;
}

}  // namespace safe_teleop
