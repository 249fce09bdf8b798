#include "safe_teleop_core/stack/collision_model.hpp"

#include <algorithm>
#include <cmath>
#include <fnmatch.h>
#include <mutex>
#include <set>
#include <stdexcept>
#include <unordered_set>

namespace safe_teleop {

namespace {

// Round-off allowance on the temporal bounds of a deferred pair (m): the exact distances come
// from GJK at a 1e-12 tolerance.
constexpr double kBoundSlack = 1e-9;

// How far any point of the capsule's segment moved since the last exact query (m).
double coherent_motion(const CollisionModel::Capsule& c, const CollisionModel::Exact& last) {
  return std::max((c.a - last.a).norm(), (c.b - last.b).norm());
}

}  // namespace

const std::string* internName(const std::string& name) {
  // Never destroyed (no destruction-order hazard for a PairInfo held in a static); node-based,
  // so the pointers stay valid as the set grows.
  static std::mutex* mutex = new std::mutex;
  static std::unordered_set<std::string>* names = new std::unordered_set<std::string>;
  std::lock_guard<std::mutex> lock(*mutex);
  return &*names->insert(name).first;
}

PairName::PairName() {
  static const std::string* const empty = internName(std::string());  // interned once
  s_ = empty;
}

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
    cap_name_.emplace_back(internName(spec.name));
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
  obstacle_skip_.erase(id);  // a (re)set obstacle applies to every capsule until filtered again
  obstacle_label_[id] = PairName(internName("obstacle:" + id));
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

void CollisionModel::setObstacleExcludedCapsules(const std::string& id,
                                                 const std::vector<std::string>& patterns) {
  if (!obstacles_.count(id)) throw std::invalid_argument("no obstacle " + id);
  std::vector<char> skip(caps_.size(), 0);
  for (const auto& pattern : patterns) {
    bool any = false;
    for (size_t ci = 0; ci < caps_.size(); ++ci) {
      if (fnmatch(pattern.c_str(), caps_[ci].spec.name.c_str(), 0) == 0) {
        skip[ci] = 1;
        any = true;
      }
    }
    if (!any) {
      throw std::invalid_argument("obstacle " + id + ": capsule pattern '" + pattern +
                                  "' matches no capsule");
    }
  }
  if (patterns.empty()) {
    obstacle_skip_.erase(id);
  } else {
    obstacle_skip_[id] = skip;
  }
}

std::vector<std::string> CollisionModel::obstacleExcludedCapsules(const std::string& id) const {
  if (!obstacles_.count(id)) throw std::invalid_argument("no obstacle " + id);
  std::vector<std::string> names;
  auto it = obstacle_skip_.find(id);
  if (it == obstacle_skip_.end()) return names;
  for (size_t ci = 0; ci < caps_.size(); ++ci) {
    if (it->second[ci]) names.push_back(caps_[ci].spec.name);
  }
  return names;
}

bool CollisionModel::removeObstacle(const std::string& id) {
  obstacle_skip_.erase(id);
  obstacle_d_safety_.erase(id);
  obstacle_label_.erase(id);
  last_exact_.erase(id);
  obstacle_pair_label_.erase(id);
  return obstacles_.erase(id) > 0;
}

void CollisionModel::clearObstacles() {
  obstacles_.clear();
  obstacle_skip_.clear();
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

void CollisionModel::restoreCapsules() {
  for (size_t i = 0; i < caps_.size() && i < a_now_.size(); ++i) {
    caps_[i].a = a_now_[i];
    caps_[i].b = b_now_[i];
  }
}

void CollisionModel::computeDistances(const ControllerParams& params, bool self_rows,
                                      bool obstacle_rows, bool budget) {
  const double d_i = params.d_influence_m;
  const double inf_d = std::numeric_limits<double>::infinity();
  pairs_.clear();
  // pairs_ was handed to the last StepResult: size it once for what the last step listed.
  pairs_.reserve(std::max(self_pairs_.size() + 16, last_pair_count_ + 16));
  candidates_.clear();
  deferred_.clear();
  far_.clear();
  const bool defer = budget && obstacle_rows;
  kept_.clear();
  dropped_ = 0;
  queries_ = 0;
  min_self_ = inf_d;
  min_obstacle_ = inf_d;
  self_now_.assign(self_pairs_.size(), inf_d);
  obstacle_now_.resize(obstacles_.size());
  for (auto& v : obstacle_now_) v.assign(caps_.size(), inf_d);
  obstacle_lower_.resize(obstacles_.size());
  for (auto& v : obstacle_lower_) v.assign(caps_.size(), -inf_d);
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
    info.a = cap_name_[pr.first];
    info.b = cap_name_[pr.second];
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
    const PairName label = obstacle_label_.at(kv.first);
    std::vector<Exact>& exact = last_exact_[kv.first];
    const std::vector<std::string>& labels = obstacle_pair_label_[kv.first];
    const auto skip_it = obstacle_skip_.find(kv.first);
    const std::vector<char>* skip = skip_it == obstacle_skip_.end() ? nullptr : &skip_it->second;
    for (int ci = 0; ci < static_cast<int>(caps_.size()); ++ci) {
      if (skip && (*skip)[ci]) continue;  // the obstacle does not apply to this capsule
      const Capsule& c = caps_[ci];
      Exact& last = exact[ci];
      // Far: the bounding spheres or temporal coherence (the last exact distance minus the
      // motion since) put the pair beyond d_i. The broad phase (farBound) would cull it too
      // (each of its bounds is at least the spheres' one, coherence is its last stage), so it
      // is no candidate, no query, no PairInfo; its bound only matters for
      // min_obstacle_distance_m when no pair is within d_i, and is computed then (settleFar).
      const double sphere =
          (mid_[ci] - ob.center()).norm() - reach_[ci] - ob.boundingRadius();
      if (sphere > d_i + kBoundSlack) {
        far_.push_back({&ob, ci, &last});
        continue;
      }
      const double motion = coherent_motion(c, last);
      if (last.distance - motion > d_i) {
        far_.push_back({&ob, ci, &last});
        continue;
      }
      // Certainly within d_i (|distance - last| <= motion): no broad phase bound exceeds d_i.
      const double lower = last.distance - motion - kBoundSlack;
      const double upper = last.distance + motion + kBoundSlack;
      const bool near = last.distance > 0 && upper < d_i;
      if (!near) {
        const double bound = farBound(c, ob, last, d_i);
        if (bound > d_i) {
          min_obstacle_ = std::min(min_obstacle_, bound);
          continue;
        }
      }
      pair_label_.push_back(&labels[ci]);
      pairs_.emplace_back();
      // Budget deferral: a pair that is certainly a candidate (its distance is within
      // [last - motion, last + motion], all of it below d_i and at or beyond its d_s) is
      // queried only if the budget needs it (selectDeferred).
      if (defer && near && lower > 0 && lower >= d_s_ob) {
        deferred_.push_back({lower, ci, obstacle_k, &ob, &last, label, pairs_.size() - 1,
                             d_s_ob});
        continue;
      }
      exactObstacle(ob, ci, obstacle_k, last, label, pairs_.size() - 1, d_s_ob, params,
                    obstacle_rows);
    }
    ++obstacle_k;
  }
  last_pair_count_ = pairs_.size();
  if (budget) {
    size_t skipped = 0;
    if (!deferred_.empty()) skipped = selectDeferred(params);
    std::sort(candidates_.begin(), candidates_.end(),
              [](const Candidate& x, const Candidate& y) { return x.distance < y.distance; });
    for (const Candidate& r : candidates_) {
      if (static_cast<int>(kept_.size()) >= params.max_pairs) break;
      kept_.push_back(r);
    }
    // the farthest ones (a skipped deferred pair is a candidate beyond every kept one)
    dropped_ = static_cast<int>(candidates_.size() + skipped - kept_.size());
  }
  settleFar(d_i);
}

double CollisionModel::farBound(const Capsule& c, const ConvexObstacle& ob, const Exact& last,
                                double d_i) const {
  // 1. The obstacle's bounding sphere against the capsule.
  double s = 0, t = 0;
  closestPointsSegments(c.a, c.b, ob.center(), ob.center(), s, t);
  const double lower_bound =
      (c.a + s * (c.b - c.a) - ob.center()).norm() - c.spec.radius - ob.boundingRadius();
  if (lower_bound > d_i) return lower_bound;
  // 2. The capsule's box grown by d_i against the obstacle's box.
  const double grow = c.spec.radius + d_i;
  const Eigen::Vector3d c_lo = c.a.cwiseMin(c.b).array() - grow;
  const Eigen::Vector3d c_hi = c.a.cwiseMax(c.b).array() + grow;
  const Eigen::Vector3d gap = (ob.boxMin() - c_hi).cwiseMax(c_lo - ob.boxMax()).cwiseMax(0.0);
  // The boxes are apart along an axis: distance > d_i (+ the gap along that axis).
  if (gap.maxCoeff() > 0.0) return std::max(lower_bound, d_i + gap.maxCoeff());
  // 3. The separating plane normal to the centre-to-capsule axis.
  const double plane_bound = ob.separationLowerBound(c.a, c.b, c.spec.radius);
  if (plane_bound > d_i) return plane_bound;
  // 4. Temporal coherence.
  return last.distance - coherent_motion(c, last);
}

void CollisionModel::settleFar(double d_i) {
  // With a pair within d_i the minimum is below every far pair's bound (> d_i): done.
  if (min_obstacle_ < d_i || far_.empty()) {
    far_.clear();
    return;
  }
  for (const Far& f : far_) {
    const double bound = farBound(caps_[f.capsule], *f.ob, *f.last, d_i);
    min_obstacle_ = std::min(min_obstacle_, bound);
  }
  far_.clear();
}

void CollisionModel::exactObstacle(const ConvexObstacle& ob, int ci, size_t obstacle_k,
                                   Exact& last, PairName label, size_t slot,
                                   double d_s_ob, const ControllerParams& params,
                                   bool obstacle_rows) {
  const Capsule& c = caps_[ci];
  ++queries_;
  const DistanceResult d = ob.distanceToCapsule(c.a, c.b, c.spec.radius);
  last.distance = d.distance;
  last.a = c.a;
  last.b = c.b;
  obstacle_now_[obstacle_k][ci] = d.distance;
  min_obstacle_ = std::min(min_obstacle_, d.distance);
  PairInfo& info = pairs_[slot];
  info.a = cap_name_[ci];
  info.b = label;
  info.obstacle = true;
  info.distance = d.distance;
  info.point_a = d.point_a;
  info.point_b = d.point_b;
  if (d.distance < params.d_influence_m && obstacle_rows) {
    candidates_.push_back({d.distance, ci, -1, d.point_a, d.point_b, d.normal, slot, d_s_ob});
  }
}

size_t CollisionModel::selectDeferred(const ControllerParams& params) {
  // Deferred pairs by their lower bound: query them in that order while one could still be
  // kept (its bound is not beyond the max_pairs-th closest candidate so far) or be the closest
  // obstacle pair (its bound is not beyond min_obstacle_); the rest are candidates beyond every
  // kept row (dropped), so the kept rows, their order, the dropped count and the minimum are
  // those of querying every pair.
  std::sort(deferred_.begin(), deferred_.end(),
            [](const Deferred& x, const Deferred& y) { return x.lower < y.lower; });
  const int budget = std::max(0, params.max_pairs);
  // The max_pairs smallest candidate distances so far as a max-heap: its top is the
  // max_pairs-th closest candidate (the value nth_element would give), kept up to date as the
  // queried pairs add candidates (one push and pop each instead of a selection per pair).
  std::vector<double>& heap = tau_scratch_;
  heap.clear();
  const size_t cap = static_cast<size_t>(budget);
  auto offer = [&](double d) {
    if (heap.size() < cap) {
      heap.push_back(d);
      std::push_heap(heap.begin(), heap.end());
    } else if (cap > 0 && d < heap.front()) {
      std::pop_heap(heap.begin(), heap.end());
      heap.back() = d;
      std::push_heap(heap.begin(), heap.end());
    }
  };
  for (const Candidate& cd : candidates_) offer(cd.distance);
  size_t next = 0;
  for (; next < deferred_.size(); ++next) {
    const Deferred& df = deferred_[next];
    double tau = std::numeric_limits<double>::infinity();
    if (budget == 0) {
      tau = -tau;
    } else if (heap.size() >= cap) {
      tau = heap.front();
    }
    if (df.lower > tau && df.lower > min_obstacle_) break;
    const size_t before = candidates_.size();
    exactObstacle(*df.ob, df.capsule, df.obstacle_k, *df.last, df.label, df.slot, df.d_safety,
                  params, true);
    if (candidates_.size() > before) offer(candidates_.back().distance);
  }
  const size_t skipped = deferred_.size() - next;
  for (size_t i = next; i < deferred_.size(); ++i) {
    obstacle_lower_[deferred_[i].obstacle_k][deferred_[i].capsule] = deferred_[i].lower;
  }
  // Drop the skipped pairs' empty PairInfo slots (keeping the order of the rest) and put the
  // candidates back in pair order, the order in which querying every pair would list them.
  if (skipped > 0) {
    std::vector<char>& gone = gone_scratch_;
    gone.assign(pairs_.size(), 0);
    for (size_t i = next; i < deferred_.size(); ++i) gone[deferred_[i].slot] = 1;
    std::vector<size_t>& remap = remap_scratch_;
    remap.resize(pairs_.size());
    size_t w = 0;
    for (size_t i = 0; i < pairs_.size(); ++i) {
      remap[i] = w;
      if (gone[i]) continue;
      if (w != i) {
        pairs_[w] = std::move(pairs_[i]);
        pair_label_[w] = pair_label_[i];
      }
      ++w;
    }
    pairs_.resize(w);
    pair_label_.resize(w);
    for (Candidate& cd : candidates_) cd.pair_index = remap[cd.pair_index];
  }
  if (next > 0) {
    std::sort(candidates_.begin(), candidates_.end(),
              [](const Candidate& x, const Candidate& y) { return x.pair_index < y.pair_index; });
  }
  return skipped;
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
    const auto skip_it = obstacle_skip_.find(kv.first);
    const std::vector<char>* skip = skip_it == obstacle_skip_.end() ? nullptr : &skip_it->second;
    for (size_t ci = 0; ci < caps_.size(); ++ci) {
      if (skip && (*skip)[ci]) continue;  // not a pair of this obstacle
      const Capsule& c = caps_[ci];
      const double now = obstacle_now_[k][ci];
      const double required = std::min(d_s, now) - tol;
      if (std::isfinite(now) && now - moved_[ci] - required > margin) continue;  // cannot lower it
      // A deferred pair not queried: its lower bound then (>= d_s, so required is d_s - tol).
      if (obstacle_lower_[k][ci] - moved_[ci] - required > margin) continue;
      // The spheres at the step's q less the motion since: at most the bound below, so a pair
      // it lets pass would pass that test too.
      const double sphere = (mid_[ci] - ob.center()).norm() - reach_[ci] - ob.boundingRadius() -
                            moved_[ci] - kBoundSlack;
      if (sphere - required > margin || sphere > required + d_s) continue;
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
