#include "safe_teleop_core/stack/collision_model.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace safe_teleop {

CollisionModel::CollisionModel(const KinematicModel& model,
                               const std::vector<CapsuleSpec>& capsules,
                               const std::vector<std::pair<std::string, std::string>>& self_pairs)
    : specs_(capsules) {
  std::map<std::string, int> by_name;
  for (const auto& spec : capsules) {
    const int link = model.linkIndex(spec.link);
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
    if (seen.insert(key).second) {
      self_pairs_.push_back(std::make_pair(ia->second, ib->second));
      self_label_.push_back(caps_[ia->second].spec.name + "|" + caps_[ib->second].spec.name);
    }
  }
}

void CollisionModel::setObstacle(const std::string& id, std::unique_ptr<ConvexObstacle> ob,
                                 double d_safety_m, double d_influence_m) {
  if (id.empty()) throw std::invalid_argument("obstacle id must not be empty");
  if (!ob) throw std::invalid_argument("obstacle " + id + " is null");
  if (!std::isnan(d_safety_m) &&
      !(std::isfinite(d_safety_m) && d_safety_m >= 0 && d_safety_m < d_influence_m)) {
    throw std::invalid_argument("obstacle " + id + ": d_safety_m must be in [0, d_influence_m)");
  }
  obstacles_[id] = std::move(ob);
  obstacle_label_[id] = "obstacle:" + id;
  last_exact_[id].assign(caps_.size(), Exact());
  std::vector<std::string>& labels = obstacle_pair_label_[id];
  labels.clear();
  for (const auto& c : caps_) labels.push_back(c.spec.name + "|obstacle:" + id);
  if (std::isnan(d_safety_m)) {
    obstacle_d_safety_.erase(id);
  } else {
    obstacle_d_safety_[id] = d_safety_m;
  }
}

double CollisionModel::obstacleSafetyDistance(const std::string& id, double d_safety_default) const {
  if (!obstacles_.count(id)) throw std::invalid_argument("no obstacle " + id);
  auto it = obstacle_d_safety_.find(id);
  return it == obstacle_d_safety_.end() ? d_safety_default : it->second;
}

bool CollisionModel::removeObstacle(const std::string& id) {
  obstacle_d_safety_.erase(id);
  obstacle_label_.erase(id);
  last_exact_.erase(id);
  obstacle_pair_label_.erase(id);
  return obstacles_.erase(id) > 0;
}

void CollisionModel::clearObstacles() {
  obstacles_.clear();
  obstacle_d_safety_.clear();
  obstacle_label_.clear();
  last_exact_.clear();
  obstacle_pair_label_.clear();
}

std::vector<std::string> CollisionModel::obstacleIds() const {
  std::vector<std::string> ids;
  for (const auto& kv : obstacles_) ids.push_back(kv.first);
  return ids;
}

const ConvexObstacle* CollisionModel::obstacle(const std::string& id) const {
  auto it = obstacles_.find(id);
  return it == obstacles_.end() ? nullptr : it->second.get();
}

void CollisionModel::update(const KinematicModel& model) {
  for (auto& c : caps_) {
    const Eigen::Isometry3d& T = model.linkPose(c.link);
    c.a = T * c.spec.p0;
    c.b = T * c.spec.p1;
  }
}

void CollisionModel::computeDistances(const ControllerParams& params, bool self_rows,
                                      bool obstacle_rows, bool budget) {
  const double d_i = params.d_influence_m;
  const double inf_d = std::numeric_limits<double>::infinity();
  pairs_.clear();
  pairs_.reserve(self_pairs_.size() + 16);
  candidates_.clear();
  kept_.clear();
  dropped_ = 0;
  queries_ = 0;
  min_self_ = inf_d;
  min_obstacle_ = inf_d;
  self_now_.assign(self_pairs_.size(), inf_d);
  obstacle_now_.resize(obstacles_.size());
  for (auto& v : obstacle_now_) v.assign(caps_.size(), inf_d);
  pair_label_.clear();
  mid_.resize(caps_.size());
  reach_.resize(caps_.size());
  for (size_t i = 0; i < caps_.size(); ++i) {
    mid_[i] = 0.5 * (caps_[i].a + caps_[i].b);
    reach_[i] = 0.5 * (caps_[i].b - caps_[i].a).norm() + caps_[i].spec.radius;
  }
  a_now_.resize(caps_.size());
  b_now_.resize(caps_.size());
  for (size_t i = 0; i < caps_.size(); ++i) {
    a_now_[i] = caps_[i].a;
    b_now_[i] = caps_[i].b;
  }
  for (const auto& pr : self_pairs_) {
    const Capsule& ca = caps_[pr.first];
    const Capsule& cb = caps_[pr.second];
    const DistanceResult d =
        capsuleCapsuleDistance(ca.a, ca.b, ca.spec.radius, cb.a, cb.b, cb.spec.radius);
    min_self_ = std::min(min_self_, d.distance);
    self_now_[pairs_.size()] = d.distance;
    pair_label_.push_back(&self_label_[pairs_.size()]);
    pairs_.emplace_back();
    PairInfo& info = pairs_.back();
    info.a = ca.spec.name;
    info.b = cb.spec.name;
    info.distance = d.distance;
    info.point_a = d.point_a;
    info.point_b = d.point_b;
    if (d.distance < d_i && self_rows) {
      candidates_.push_back({d.distance, pr.first, pr.second, d.point_a, d.point_b, d.normal,
                             pairs_.size() - 1, params.selfSafetyDistance()});
    }
  }
  size_t obstacle_k = 0;
  for (const auto& kv : obstacles_) {
    const ConvexObstacle& ob = *kv.second;
    const auto own = obstacle_d_safety_.find(kv.first);
    const double d_s_ob = own == obstacle_d_safety_.end() ? params.d_safety_m : own->second;
    const std::string& label = obstacle_label_.at(kv.first);
    std::vector<Exact>& exact = last_exact_[kv.first];
    const std::vector<std::string>& labels = obstacle_pair_label_[kv.first];
    for (int ci = 0; ci < static_cast<int>(caps_.size()); ++ci) {
      const Capsule& c = caps_[ci];
      // Bounding spheres: beyond d_i and not below the running minimum -> nothing to learn
      // (every bound below is at least this one, so the minimum does not change).
      const double sphere =
          (mid_[ci] - ob.center()).norm() - reach_[ci] - ob.boundingRadius();
      if (sphere > d_i && sphere >= min_obstacle_) continue;
      // Broad phase: obstacle bounding sphere against the capsule.
      double s = 0, t = 0;
      closestPointsSegments(c.a, c.b, ob.center(), ob.center(), s, t);
      const double lower_bound =
          (c.a + s * (c.b - c.a) - ob.center()).norm() - c.spec.radius - ob.boundingRadius();
      if (lower_bound > d_i) {
        min_obstacle_ = std::min(min_obstacle_, lower_bound);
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
        min_obstacle_ = std::min(min_obstacle_, std::max(lower_bound, d_i + gap.maxCoeff()));
        continue;
      }
      // Third: the separating plane normal to the centre-to-capsule axis.
      const double plane_bound = ob.separationLowerBound(c.a, c.b, c.spec.radius);
      if (plane_bound > d_i) {
        min_obstacle_ = std::min(min_obstacle_, plane_bound);
        continue;
      }
      // Fourth: temporal coherence (the last exact distance minus the motion since).
      Exact& last = exact[ci];
      const double coherent = last.distance - std::max((c.a - last.a).norm(), (c.b - last.b).norm());
      if (coherent > d_i) {
        min_obstacle_ = std::min(min_obstacle_, coherent);
        continue;
      }
      ++queries_;
      const DistanceResult d = ob.distanceToCapsule(c.a, c.b, c.spec.radius);
      last.distance = d.distance;
      last.a = c.a;
      last.b = c.b;
      obstacle_now_[obstacle_k][ci] = d.distance;
      min_obstacle_ = std::min(min_obstacle_, d.distance);
      pair_label_.push_back(&labels[ci]);
      pairs_.emplace_back();
      PairInfo& info = pairs_.back();
      info.a = c.spec.name;
      info.b = label;
      info.obstacle = true;
      info.distance = d.distance;
      info.point_a = d.point_a;
      info.point_b = d.point_b;
      if (d.distance < d_i && obstacle_rows) {
        candidates_.push_back({d.distance, ci, -1, d.point_a, d.point_b, d.normal,
                               pairs_.size() - 1, d_s_ob});
      }
    }
    ++obstacle_k;
  }
  if (budget) {
    std::sort(candidates_.begin(), candidates_.end(),
              [](const Candidate& x, const Candidate& y) { return x.distance < y.distance; });
    for (const Candidate& r : candidates_) {
      if (static_cast<int>(kept_.size()) >= params.max_pairs) break;
      kept_.push_back(r);
    }
    dropped_ = static_cast<int>(candidates_.size() - kept_.size());  // the farthest ones
  }
}

double CollisionModel::commandMargin(const KinematicModel& model, const ControllerParams& params) {
  update(model);
  const double tol = params.command_check_tolerance_m;
  const double inf = std::numeric_limits<double>::infinity();
  // How far each capsule moved from the step's q: a pair's distance here is at least its
  // distance then minus the motion of its capsules, so a pair whose bound cannot lower the
  // running minimum is not computed (the minimum is the same as computing every pair).
  moved_.resize(caps_.size());
  for (size_t i = 0; i < caps_.size(); ++i) {
    moved_[i] = std::max((caps_[i].a - a_now_[i]).norm(), (caps_[i].b - b_now_[i]).norm());
  }
  double margin = inf;
  // Self pairs: the one with the smallest bound first, so the running minimum is tight early.
  size_t first = 0;
  double first_bound = inf;
  for (size_t i = 0; i < self_pairs_.size(); ++i) {
    const double required = std::min(params.selfSafetyDistance(), self_now_[i]) - tol;
    const double bound = self_now_[i] - moved_[self_pairs_[i].first] -
                         moved_[self_pairs_[i].second] - required;
    if (bound < first_bound) {
      first_bound = bound;
      first = i;
    }
  }
  auto self_margin = [&](size_t i) {
    const Capsule& ca = caps_[self_pairs_[i].first];
    const Capsule& cb = caps_[self_pairs_[i].second];
    const double required = std::min(params.selfSafetyDistance(), self_now_[i]) - tol;
    const DistanceResult d =
        capsuleCapsuleDistance(ca.a, ca.b, ca.spec.radius, cb.a, cb.b, cb.spec.radius);
    return d.distance - required;
  };
  if (!self_pairs_.empty()) margin = self_margin(first);
  for (size_t i = 0; i < self_pairs_.size(); ++i) {
    if (i == first) continue;
    const double required = std::min(params.selfSafetyDistance(), self_now_[i]) - tol;
    const double bound = self_now_[i] - moved_[self_pairs_[i].first] -
                         moved_[self_pairs_[i].second] - required;
    if (bound > margin) continue;
    margin = std::min(margin, self_margin(i));
  }
  size_t k = 0;
  for (const auto& kv : obstacles_) {
    const ConvexObstacle& ob = *kv.second;
    const auto own = obstacle_d_safety_.find(kv.first);
    const double d_s = own == obstacle_d_safety_.end() ? params.d_safety_m : own->second;
    for (size_t ci = 0; ci < caps_.size(); ++ci) {
      const Capsule& c = caps_[ci];
      const double now = obstacle_now_[k][ci];
      const double required = std::min(d_s, now) - tol;
      if (std::isfinite(now) && now - moved_[ci] - required > margin) continue;  // cannot lower it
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

}  // namespace safe_teleop
