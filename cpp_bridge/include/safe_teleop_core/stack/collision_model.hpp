// The robot's collision geometry and its distances in one step (ROS-free core).
//
// Capsules on links (CapsuleSpec), a list of self-collision pairs and the convex obstacles
// (world frame, each with an optional own safety distance d_s). update() places the capsules
// at the kinematic model's q; computeDistances() evaluates every self pair (exact capsule-
// capsule distance) and every capsule-obstacle pair that survives three broad phases (bounding
// sphere, boxes grown by d_i, separating plane; then FCL), records each evaluated pair
// (PairInfo), and selects the pairs closer than d_i that become damping rows: closest first,
// at most max_pairs over self and obstacle pairs together (the rest counted as dropped).
// A capsule-obstacle pair whose last exact distance minus how far the capsule's ends have
// moved since is still beyond d_i is not queried again (temporal coherence: it is beyond d_i
// now; its lower bound enters min_obstacle_distance_m, it is no PairInfo that step). Before the
// broad phases, a capsule's bounding sphere against the obstacle's skips a pair that is beyond
// d_i and cannot lower min_obstacle_distance_m (the same minimum as without it).
// A pair the spheres or coherence put beyond d_i skips the other broad phases (they would cull
// it too); its bound enters min_obstacle_distance_m only when no pair is within d_i (the same
// minimum). A pair certainly within d_i by coherence (|distance - last| <= motion, last > 0)
// skips the broad phases (none can cull it); if it is also at or beyond its d_s it is deferred:
// queried only while it could still be kept by the budget or be the closest obstacle pair, the
// rest counted as dropped without a query (no PairInfo that step): the kept rows, their order,
// dropped_pairs and the minimum are those of querying every pair.
// commandMargin(q) is the exact check of a commanded point (docs/controller.md, "Certified
// command"). Units: m; frame: world.
#pragma once

#include "safe_teleop_core/collision.hpp"
#include "safe_teleop_core/controller_params.hpp"
#include "safe_teleop_core/kinematics.hpp"

#include <Eigen/Dense>

#include <limits>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace safe_teleop {

// A name held by a PairInfo without a copy: a pointer to an interned string (internName) that
// lives as long as the process, so a PairInfo stays valid after its obstacle is removed or its
// Controller is destroyed. Reads as a const std::string& (conversion, str(), +, ==, <<), so
// code written for a std::string member compiles unchanged. One interned string per distinct
// name ever used (capsule names, "obstacle:<id>"): a few bytes per obstacle id, never freed.
class PairName {
 public:
  PairName();  // the empty string
  explicit PairName(const std::string* interned) : s_(interned) {}
  const std::string& str() const { return *s_; }
  operator const std::string&() const { return *s_; }  // NOLINT: implicit on purpose
  const char* c_str() const { return s_->c_str(); }
  size_t size() const { return s_->size(); }
  bool empty() const { return s_->empty(); }

 private:
  const std::string* s_;
};

// The interned copy of `name` (thread-safe; the pointer is valid until the process exits).
const std::string* internName(const std::string& name);

inline std::string operator+(const PairName& x, const char* y) { return x.str() + y; }
inline std::string operator+(const PairName& x, const std::string& y) { return x.str() + y; }
inline std::string operator+(const PairName& x, const PairName& y) { return x.str() + y.str(); }
inline std::string operator+(const char* x, const PairName& y) { return x + y.str(); }
inline std::string operator+(const std::string& x, const PairName& y) { return x + y.str(); }
inline std::string operator+(std::string&& x, const PairName& y) {
  return std::move(x) + y.str();
}
inline bool operator==(const PairName& x, const PairName& y) { return x.str() == y.str(); }
inline bool operator==(const PairName& x, const std::string& y) { return x.str() == y; }
inline bool operator==(const std::string& x, const PairName& y) { return x == y.str(); }
inline bool operator==(const PairName& x, const char* y) { return x.str() == y; }
inline bool operator==(const char* x, const PairName& y) { return x == y.str(); }
inline bool operator!=(const PairName& x, const PairName& y) { return !(x == y); }
inline bool operator!=(const PairName& x, const std::string& y) { return !(x == y); }
inline bool operator!=(const std::string& x, const PairName& y) { return !(x == y); }
inline bool operator!=(const PairName& x, const char* y) { return !(x == y); }
inline bool operator!=(const char* x, const PairName& y) { return !(x == y); }
inline bool operator<(const PairName& x, const PairName& y) { return x.str() < y.str(); }
inline std::ostream& operator<<(std::ostream& os, const PairName& x) { return os << x.str(); }

struct PairInfo {
  PairName a;  // capsule name
  PairName b;  // capsule name, or "obstacle:<id>"
  bool obstacle = false;
  double distance = 0.0;  // m, signed
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero();  // world (m)
  Eigen::Vector3d point_b = Eigen::Vector3d::Zero();
  bool in_qp = false;     // d < d_i and kept: a constraint row
  bool active = false;    // the row is tight at the solution (within 1e-6)
};

class CollisionModel {
 public:
  struct Capsule {
    CapsuleSpec spec;
    int link;
    Eigen::Vector3d a, b;  // world, updated by update()
  };
  // A pair closer than d_i: a candidate damping row.
  struct Candidate {
    double distance;  // m, signed
    int capsule_a;
    int capsule_b;    // -1 for an obstacle
    Eigen::Vector3d point_a, point_b, normal;  // world; normal from A toward B
    size_t pair_index;  // in pairs()
    double d_safety;    // m: the pair's safety distance
  };

  // Temporal coherence: per obstacle, per capsule, the last exact distance (m) and the
  // capsule's ends then; the distance now is within that plus or minus how far an end has
  // moved (every point of the segment moves at most that far; the distance between separated
  // convex sets is 1-Lipschitz in that motion).
  struct Exact {
    double distance = -std::numeric_limits<double>::infinity();
    Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  };

  // Throws std::invalid_argument on an unknown link or capsule, bad geometry, a name twice.
  CollisionModel(const KinematicModel& model, const std::vector<CapsuleSpec>& capsules,
                 const std::vector<std::pair<std::string, std::string>>& self_pairs);

  const std::vector<Capsule>& capsules() const { return caps_; }
  const std::vector<CapsuleSpec>& capsuleSpecs() const { return specs_; }
  const std::vector<std::pair<int, int>>& selfPairs() const { return self_pairs_; }

  // Obstacles (see Controller::setObstacle).
  void setObstacle(const std::string& id, std::unique_ptr<ConvexObstacle> obstacle,
                   double d_safety_m, double d_influence_m);
  double obstacleSafetyDistance(const std::string& id, double d_safety_default) const;
  // The capsules an obstacle does not apply to (see Controller::setObstacleExcludedCapsules).
  void setObstacleExcludedCapsules(const std::string& id,
                                   const std::vector<std::string>& patterns);
  std::vector<std::string> obstacleExcludedCapsules(const std::string& id) const;
  bool removeObstacle(const std::string& id);
  void clearObstacles();
  std::vector<std::string> obstacleIds() const;
  const ConvexObstacle* obstacle(const std::string& id) const;
  bool hasObstacles() const { return !obstacles_.empty(); }

  // Capsules at the model's current q.
  void update(const KinematicModel& model);
  // Capsules back where the last computeDistances() saw them (the same values as update()
  // at that step's q, without recomputing them).
  void restoreCapsules();
  // Distances at the current capsules. Pairs of a kind whose rows are off (self / obstacle)
  // are evaluated but are no candidates; with budget false no candidate is kept.
  void computeDistances(const ControllerParams& params, bool self_rows, bool obstacle_rows,
                        bool budget);

  // Results of the last computeDistances().
  const std::vector<PairInfo>& pairs() const { return pairs_; }
  std::vector<PairInfo>& pairs() { return pairs_; }
  const std::vector<Candidate>& kept() const { return kept_; }  // closest first
  const std::string& pairLabel(size_t pair_index) const { return *pair_label_[pair_index]; }
  int droppedPairs() const { return dropped_; }
  double minSelfDistance() const { return min_self_; }
  double minObstacleDistance() const { return min_obstacle_; }
  int distanceQueries() const { return queries_; }

  // Smallest (distance - required) over every pair at the model's current q (capsules updated
  // here): required = min(pair d_s, its distance at the last computeDistances()) - tolerance.
  double commandMargin(const KinematicModel& model, const ControllerParams& params);

 private:
  std::vector<Capsule> caps_;
  std::vector<CapsuleSpec> specs_;
  std::vector<std::pair<int, int>> self_pairs_;
  std::map<std::string, std::unique_ptr<ConvexObstacle>> obstacles_;
  std::map<std::string, double> obstacle_d_safety_;  // own d_s of an obstacle (m), if any
  // per obstacle with a capsule filter, per capsule: 1 = the obstacle does not apply to it
  std::map<std::string, std::vector<char>> obstacle_skip_;
  std::map<std::string, PairName> obstacle_label_;  // "obstacle:<id>" (interned)
  std::vector<PairInfo> pairs_;
  std::vector<Candidate> candidates_, kept_;
  std::vector<double> self_now_;                  // per self pair (m)
  std::vector<std::vector<double>> obstacle_now_;  // per obstacle, per capsule (m; inf if not evaluated)
  // per obstacle, per capsule: lower bound of a deferred pair left unqueried (m; -inf otherwise)
  std::vector<std::vector<double>> obstacle_lower_;
  // Capsule ends at the last computeDistances() (world), for the certification bounds.
  std::vector<Eigen::Vector3d> a_now_, b_now_;
  std::vector<double> moved_;                      // per capsule: max end displacement (m)
  std::vector<Eigen::Vector3d> mid_;               // per capsule: segment midpoint (world)
  std::vector<double> reach_;                      // per capsule: half length + radius (m)
  std::vector<std::string> self_label_;            // per self pair: "a|b"
  std::vector<PairName> cap_name_;                 // per capsule: its interned name
  std::map<std::string, std::vector<std::string>> obstacle_pair_label_;  // per capsule: "a|obstacle:id"
  std::vector<const std::string*> pair_label_;     // per entry of pairs_: its "a|b"
  std::map<std::string, std::vector<Exact>> last_exact_;
  // A capsule-obstacle pair that is certainly a candidate row, queried only if needed.
  struct Deferred {
    double lower;  // m: lower bound on its distance now
    int capsule;
    size_t obstacle_k;
    const ConvexObstacle* ob;
    Exact* last;
    PairName label;            // "obstacle:<id>"
    size_t slot;               // its (empty) entry in pairs_
    double d_safety;           // m
  };
  std::vector<Deferred> deferred_;
  size_t last_pair_count_ = 0;  // pairs_.size() at the last computeDistances()
  std::vector<double> tau_scratch_;
  std::vector<char> gone_scratch_;
  std::vector<size_t> remap_scratch_;
  // A capsule-obstacle pair beyond d_i by the spheres or temporal coherence.
  struct Far {
    const ConvexObstacle* ob;
    int capsule;
    const Exact* last;
  };
  std::vector<Far> far_;
  // The broad phase's bound of a pair: the first of its bounds above d_i (bounding sphere,
  // boxes grown by d_i, separating plane, temporal coherence), else the coherence bound.
  double farBound(const Capsule& c, const ConvexObstacle& ob, const Exact& last,
                  double d_i) const;
  void settleFar(double d_i);
  void exactObstacle(const ConvexObstacle& ob, int ci, size_t obstacle_k, Exact& last,
                     PairName label, size_t slot, double d_s_ob,
                     const ControllerParams& params, bool obstacle_rows);
  size_t selectDeferred(const ControllerParams& params);
  int dropped_ = 0;
  int queries_ = 0;
  double min_self_ = std::numeric_limits<double>::infinity();
  double min_obstacle_ = std::numeric_limits<double>::infinity();
};

}  // namespace safe_teleop
