#include "safe_teleop_core/collision.hpp"

#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>
#include <fcl/narrowphase/distance.h>

#include "safe_teleop_core/fcl_compat.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace safe_teleop {

namespace {

double clamp01(double v) { return std::min(1.0, std::max(0.0, v)); }

// Up to this many vertices the GJK support scans them all; above, it walks the edges.
constexpr int kScanVertices = 32;

}  // namespace

void closestPointsSegments(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                           const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, double& s,
                           double& t) {
  const Eigen::Vector3d d1 = a1 - a0;
  const Eigen::Vector3d d2 = b1 - b0;
  const Eigen::Vector3d r = a0 - b0;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  const double eps = 1e-18;
  if (a <= eps && e <= eps) {
    s = t = 0.0;
    return;
  }
  if (a <= eps) {
    s = 0.0;
    t = clamp01(f / e);
    return;
  }
  const double c = d1.dot(r);
  if (e <= eps) {
    t = 0.0;
    s = clamp01(-c / a);
    return;
  }
  const double b = d1.dot(d2);
  const double denom = a * e - b * b;
  s = denom > eps * a * e ? clamp01((b * f - c * e) / denom) : 0.0;
  t = (b * s + f) / e;
  if (t < 0.0) {
    t = 0.0;
    s = clamp01(-c / a);
  } else if (t > 1.0) {
    t = 1.0;
    s = clamp01((b - c) / a);
  }
}

DistanceResult capsuleCapsuleDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                      double ra, const Eigen::Vector3d& b0,
                                      const Eigen::Vector3d& b1, double rb) {
  double s = 0, t = 0;
  closestPointsSegments(a0, a1, b0, b1, s, t);
  const Eigen::Vector3d ca = a0 + s * (a1 - a0);
  const Eigen::Vector3d cb = b0 + t * (b1 - b0);
  Eigen::Vector3d axis = cb - ca;
  const double centre_distance = axis.norm();
  DistanceResult out;
  if (centre_distance > 1e-12) {
    axis /= centre_distance;
  } else {
    // Axes intersect: any direction orthogonal to A's axis separates them locally.
    const Eigen::Vector3d da = a1 - a0;
    Eigen::Vector3d any = da.unitOrthogonal();
    axis = da.norm() > 1e-12 ? any : Eigen::Vector3d::UnitX();
  }
  out.distance = centre_distance - ra - rb;
  out.normal = axis;
  out.point_a = ca + ra * axis;
  out.point_b = cb - rb * axis;
  return out;
}

struct ConvexObstacle::Impl {
  using ConvexGjk = fcl::detail::GJKInitializer<double, fcl::Convexd>;
  std::shared_ptr<fcl::Convexd> convex;
  // libccd's object for the polytope at the identity (world) placement, made once: it is what
  // GJKSolver_libccd::shapeDistance builds (and frees) on every query, so queries reuse it.
  void* gjk = nullptr;
  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    if (gjk != nullptr) ConvexGjk::deleteGJKObject(gjk);
  }
  std::vector<Eigen::Vector3d> normals;  // outward unit face normals
  std::vector<double> offsets;           // n . x <= offset inside
  // Vertex neighbours along the triangles' edges (CSR), for the GJK support of a polytope of
  // more than kScanVertices vertices (empty below: the support scans every vertex).
  std::vector<int> adjacency_offsets, adjacency;
};

namespace {

// Closest point of triangle (a, b, c) to p, when p projects inside it; false otherwise.
bool projectInsideTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b, const Eigen::Vector3d& c, Eigen::Vector3d& out) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double n2 = n.squaredNorm();
  if (n2 < 1e-24) return false;
  const Eigen::Vector3d q = p - n * (n.dot(p - a) / n2);
  if (n.dot((b - a).cross(q - a)) < 0 || n.dot((c - b).cross(q - b)) < 0 ||
      n.dot((a - c).cross(q - c)) < 0) {
    return false;
  }
  out = q;
  return true;
}


// --- the project's GJK for a segment against a convex polytope ------------------------------
//
// Gilbert-Johnson-Keerthi on the Minkowski difference D = S - P of the segment S = [a0, a1]
// and the polytope P = conv(vertices) (world, m): the distance is min |x| over x in D, reached
// at x = s - p with s in S and p in P (the witness points). A point of D is kept with the
// indices of its two sources (segment end i, polytope vertex j), so the witness points are the
// same barycentric combination of those sources. The support of D in direction u is the segment
// end maximising u.s minus the vertex minimising u.p: a scan of every vertex up to
// kScanVertices, a descent along the triangles' edges above (lowestVertex; FCL's Convex walks its
// edges above 32 vertices too).
// The closest point of each simplex (point, segment, triangle, tetrahedron) to the origin comes
// from its Voronoi regions (Ericson, Real-Time Collision Detection, 5.1). The loop stops when
// the support point is already in the simplex or the duality gap |v|^2 - v.w is at most 1e-13
// |v|^2 (the distance is then within 5e-14 |v| of the optimum), or when an iteration does not
// bring the simplex closer (rounding); it reports no convergence after 64 iterations or on a
// non-finite value, and the caller then asks libccd.
struct GjkPoint {
  Eigen::Vector3d w;  // s_i - p_j
  int i;              // segment end (0: a0, 1: a1)
  int j;              // polytope vertex
};

struct GjkSimplex {
  GjkPoint p[4];
  double l[4];  // barycentric weights of the closest point
  int n = 0;
};

// Keep the points idx[0..k) (in order) with their weights w (normalised to sum 1).
void reduce(GjkSimplex& s, const int* idx, const double* w, int k) {
  GjkPoint pts[4];
  double sum = 0;
  for (int m = 0; m < k; ++m) {
    pts[m] = s.p[idx[m]];
    sum += w[m];
  }
  for (int m = 0; m < k; ++m) {
    s.p[m] = pts[m];
    s.l[m] = w[m] / sum;  // a weight rounded to <= 0 was dropped: the rest sum to 1
  }
  s.n = k;
}

// Closest point to the origin of the segment s.p[a], s.p[b]: weights into (la, lb).
double closestOnEdge(const Eigen::Vector3d& A, const Eigen::Vector3d& B, double& la, double& lb) {
  const Eigen::Vector3d ab = B - A;
  const double den = ab.squaredNorm();
  const double t = den > 0 ? -A.dot(ab) / den : 0.0;
  if (t <= 0) {
    la = 1;
    lb = 0;
    return A.squaredNorm();
  }
  if (t >= 1) {
    la = 0;
    lb = 1;
    return B.squaredNorm();
  }
  la = 1 - t;
  lb = t;
  return (A + t * ab).squaredNorm();
}

// Closest point to the origin of triangle (A, B, C) as weights (u, v, w) (Ericson 5.1.5).
double closestOnTriangle(const Eigen::Vector3d& A, const Eigen::Vector3d& B,
                         const Eigen::Vector3d& C, double* lw) {
  const Eigen::Vector3d ab = B - A, ac = C - A;
  const double d1 = -ab.dot(A), d2 = -ac.dot(A);
  if (d1 <= 0 && d2 <= 0) {
    lw[0] = 1, lw[1] = 0, lw[2] = 0;
    return A.squaredNorm();
  }
  const double d3 = -ab.dot(B), d4 = -ac.dot(B);
  if (d3 >= 0 && d4 <= d3) {
    lw[0] = 0, lw[1] = 1, lw[2] = 0;
    return B.squaredNorm();
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    lw[0] = 1 - v, lw[1] = v, lw[2] = 0;
    return (A + v * ab).squaredNorm();
  }
  const double d5 = -ab.dot(C), d6 = -ac.dot(C);
  if (d6 >= 0 && d5 <= d6) {
    lw[0] = 0, lw[1] = 0, lw[2] = 1;
    return C.squaredNorm();
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    lw[0] = 1 - w, lw[1] = 0, lw[2] = w;
    return (A + w * ac).squaredNorm();
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    lw[0] = 0, lw[1] = 1 - w, lw[2] = w;
    return (B + w * (C - B)).squaredNorm();
  }
  const double sum = va + vb + vc;
  if (!(sum > 1e-300)) {  // degenerate (collinear): the best of the three edges
    double best = std::numeric_limits<double>::infinity();
    const Eigen::Vector3d* P[3] = {&A, &B, &C};
    for (int e = 0; e < 3; ++e) {
      double x = 0, y = 0;
      const double d = closestOnEdge(*P[e], *P[(e + 1) % 3], x, y);
      if (d < best) {
        best = d;
        lw[0] = lw[1] = lw[2] = 0;
        lw[e] = x;
        lw[(e + 1) % 3] = y;
      }
    }
    return best;
  }
  const double v = vb / sum, w = vc / sum;
  lw[0] = 1 - v - w, lw[1] = v, lw[2] = w;
  return (A + v * ab + w * ac).squaredNorm();
}

// The simplex reduced to the smallest sub-simplex holding its closest point to the origin;
// returns |v|^2, or -1 when the origin is inside the tetrahedron (the sets intersect).
double closestOnSimplex(GjkSimplex& s) {
  if (s.n == 1) {
    s.l[0] = 1;
    return s.p[0].w.squaredNorm();
  }
  if (s.n == 2) {
    double la = 0, lb = 0;
    const double d = closestOnEdge(s.p[0].w, s.p[1].w, la, lb);
    int idx[2];
    double w[2];
    int k = 0;
    if (la > 0) idx[k] = 0, w[k++] = la;
    if (lb > 0) idx[k] = 1, w[k++] = lb;
    reduce(s, idx, w, k);
    return d;
  }
  if (s.n == 3) {
    double lw[3];
    const double d = closestOnTriangle(s.p[0].w, s.p[1].w, s.p[2].w, lw);
    int idx[3];
    double w[3];
    int k = 0;
    for (int m = 0; m < 3; ++m) {
      if (lw[m] > 0) idx[k] = m, w[k++] = lw[m];
    }
    reduce(s, idx, w, k);
    return d;
  }
  // Tetrahedron: the closest point lies on a face whose plane separates the origin from the
  // opposite vertex (every face of a flat tetrahedron is tried); none: the origin is inside.
  static const int faces[4][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 3, 2, 0}};
  double best = std::numeric_limits<double>::infinity();
  int best_idx[3] = {0, 0, 0};
  double best_w[3] = {0, 0, 0};
  bool any = false;
  for (const auto& f : faces) {
    const Eigen::Vector3d& A = s.p[f[0]].w;
    const Eigen::Vector3d& B = s.p[f[1]].w;
    const Eigen::Vector3d& C = s.p[f[2]].w;
    const Eigen::Vector3d& D = s.p[f[3]].w;
    const Eigen::Vector3d nrm = (B - A).cross(C - A);
    const double sp = -A.dot(nrm);
    const double sd = (D - A).dot(nrm);
    const double scale = nrm.norm() * ((D - A).norm() + A.norm());
    const bool flat = std::abs(sd) <= 1e-12 * scale;
    if (!flat && sp * sd >= 0) continue;  // the origin is on the tetrahedron's side
    any = true;
    double lw[3];
    const double d = closestOnTriangle(A, B, C, lw);
    if (d < best) {
      best = d;
      for (int m = 0; m < 3; ++m) {
        best_idx[m] = f[m];
        best_w[m] = lw[m];
      }
    }
  }
  if (!any) return -1.0;
  int idx[3];
  double w[3];
  int k = 0;
  for (int m = 0; m < 3; ++m) {
    if (best_w[m] > 0) idx[k] = best_idx[m], w[k++] = best_w[m];
  }
  reduce(s, idx, w, k);
  return best;
}

// 1: separated (dist, witness points pa on the segment, pb on the polytope); 0: touching or
// intersecting; -1: no convergence (the caller falls back to libccd).
// A polytope's vertices and, for a long vertex list, their neighbours along the triangles' edges
// (CSR: the neighbours of j are adj[off[j] .. off[j + 1])); empty: scan every vertex.
struct GjkPolytope {
  const std::vector<Eigen::Vector3d>& V;
  const std::vector<int>& off;
  const std::vector<int>& adj;
  int start;  // a vertex of a triangle (where the descent starts)
};

// The vertex minimising u.p. With neighbours: descend from `start` to a vertex none of whose
// neighbours is lower (on a convex polytope's edge graph that vertex is a global minimum of the
// linear function); otherwise a scan of every vertex.
int lowestVertex(const GjkPolytope& P, const Eigen::Vector3d& u, int start) {
  const std::vector<Eigen::Vector3d>& V = P.V;
  if (P.adj.empty()) {
    const int nv = static_cast<int>(V.size());
    int best = 0;
    double lo = u.dot(V[0]);
    for (int j = 1; j < nv; ++j) {
      const double x = u.dot(V[j]);
      if (x < lo) {
        lo = x;
        best = j;
      }
    }
    return best;
  }
  int j = start;
  double lo = u.dot(V[j]);
  for (;;) {
    int next = -1;
    for (int e = P.off[j]; e < P.off[j + 1]; ++e) {
      const double x = u.dot(V[P.adj[e]]);
      if (x < lo) {
        lo = x;
        next = P.adj[e];
      }
    }
    if (next < 0) return j;
    j = next;
  }
}

int segmentGjk(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const GjkPolytope& P,
               const Eigen::Vector3d& centre, double& dist, Eigen::Vector3d& pa,
               Eigen::Vector3d& pb) {
  const Eigen::Vector3d* S[2] = {&a0, &a1};
  const std::vector<Eigen::Vector3d>& V = P.V;
  int last_j = P.start;
  auto support = [&](const Eigen::Vector3d& u, GjkPoint& out) {  // maximises u.(s - p)
    out.i = u.dot(a1) > u.dot(a0) ? 1 : 0;
    out.j = last_j = lowestVertex(P, u, last_j);
    out.w = *S[out.i] - V[out.j];
  };
  GjkSimplex s;
  Eigen::Vector3d u = centre - 0.5 * (a0 + a1);  // toward -(s - p)
  if (!(u.squaredNorm() > 0)) u = Eigen::Vector3d::UnitX();
  support(u, s.p[0]);
  s.n = 1;
  s.l[0] = 1;
  double vv = s.p[0].w.squaredNorm();
  Eigen::Vector3d v = s.p[0].w;
  for (int it = 0; it < 64; ++it) {
    if (!std::isfinite(vv)) return -1;
    if (vv <= 1e-28) return 0;
    GjkPoint w;
    support(-v, w);
    bool seen = false;
    for (int m = 0; m < s.n; ++m) seen = seen || (s.p[m].i == w.i && s.p[m].j == w.j);
    if (seen || vv - v.dot(w.w) <= 1e-13 * vv) break;
    GjkSimplex next = s;
    next.p[next.n++] = w;
    const double nvv = closestOnSimplex(next);
    if (nvv < 0) return 0;
    if (!(nvv < vv)) break;  // no progress (rounding): keep the last simplex
    s = next;
    vv = nvv;
    v.setZero();
    for (int m = 0; m < s.n; ++m) v += s.l[m] * s.p[m].w;
    if (it == 63) return -1;
  }
  pa.setZero();
  pb.setZero();
  for (int m = 0; m < s.n; ++m) {
    pa += s.l[m] * *S[s.p[m].i];
    pb += s.l[m] * V[s.p[m].j];
  }
  dist = (pa - pb).norm();
  return std::isfinite(dist) ? 1 : -1;
}

}  // namespace

ConvexObstacle::ConvexObstacle(const std::vector<Eigen::Vector3d>& vertices_world,
                               const std::vector<Eigen::Vector3i>& triangles)
    : impl_(new Impl), vertices_(vertices_world), triangles_(triangles) {
  if (vertices_.size() < 4) throw std::invalid_argument("obstacle needs at least 4 vertices");
  if (triangles_.size() < 4) throw std::invalid_argument("obstacle needs at least 4 triangles");
  for (const auto& v : vertices_) {
    if (!v.allFinite()) throw std::invalid_argument("obstacle vertex is not finite");
  }
  const int n = static_cast<int>(vertices_.size());
  auto verts = std::make_shared<std::vector<fcl::Vector3d>>(vertices_.begin(), vertices_.end());
  auto faces = std::make_shared<std::vector<int>>();
  faces->reserve(triangles_.size() * 4);
  Eigen::Vector3d lo = vertices_[0], hi = vertices_[0], mean = Eigen::Vector3d::Zero();
  for (const auto& v : vertices_) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
    mean += v;
  }
  mean /= n;
  center_ = 0.5 * (lo + hi);
  box_min_ = lo;
  box_max_ = hi;
  for (const auto& v : vertices_) bounding_radius_ = std::max(bounding_radius_, (v - center_).norm());
  for (const auto& tri : triangles_) {
    for (int k = 0; k < 3; ++k) {
      if (tri[k] < 0 || tri[k] >= n) {
        throw std::invalid_argument("obstacle triangle index out of range");
      }
    }
    faces->push_back(3);
    faces->push_back(tri[0]);
    faces->push_back(tri[1]);
    faces->push_back(tri[2]);
    const Eigen::Vector3d& a = vertices_[tri[0]];
    Eigen::Vector3d nrm = (vertices_[tri[1]] - a).cross(vertices_[tri[2]] - a);
    if (nrm.norm() < 1e-15) continue;  // degenerate triangle: no plane
    nrm.normalize();
    if (nrm.dot(a - mean) < 0) nrm = -nrm;  // outward (the input is convex)
    impl_->normals.push_back(nrm);
    impl_->offsets.push_back(nrm.dot(a));
  }
  if (impl_->normals.size() < 4) throw std::invalid_argument("obstacle has no volume");
  // Convexity: every vertex on the inner side of every face plane (the clip test, the
  // penetration depth and the exact fallback rely on it; GJK alone would use the hull).
  const double tol = 1e-6 * (1.0 + bounding_radius_);
  for (size_t f = 0; f < impl_->normals.size(); ++f) {
    for (const auto& v : vertices_) {
      if (impl_->normals[f].dot(v) - impl_->offsets[f] > tol) {
        throw std::invalid_argument("obstacle mesh is not convex (send its convex hull)");
      }
    }
  }
  if (n > kScanVertices) {
    std::vector<std::vector<int>> nb(n);
    for (const auto& tri : triangles_) {
      for (int k = 0; k < 3; ++k) {
        nb[tri[k]].push_back(tri[(k + 1) % 3]);
        nb[tri[(k + 1) % 3]].push_back(tri[k]);
      }
    }
    impl_->adjacency_offsets.assign(1, 0);
    for (auto& list : nb) {
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
      impl_->adjacency.insert(impl_->adjacency.end(), list.begin(), list.end());
      impl_->adjacency_offsets.push_back(static_cast<int>(impl_->adjacency.size()));
    }
  }
  impl_->convex = fcl_compat::makeConvex<double>(verts, static_cast<int>(triangles_.size()),
                                                 faces);  // FCL 0.6.1 and 0.7 (fcl_compat.hpp)
  impl_->gjk = Impl::ConvexGjk::createGJKObject(*impl_->convex, fcl::Transform3d::Identity());
}

ConvexObstacle::~ConvexObstacle() = default;

double ConvexObstacle::separationLowerBound(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                            double radius) const {
  Eigen::Vector3d u = 0.5 * (a0 + a1) - center_;
  const double n = u.norm();
  if (n < 1e-12) return -std::numeric_limits<double>::infinity();
  u /= n;
  double support = -std::numeric_limits<double>::infinity();
  for (const auto& v : vertices_) support = std::max(support, u.dot(v));
  return std::min(u.dot(a0), u.dot(a1)) - radius - support;
}

bool ConvexObstacle::libccdSegmentDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                           double& dist, Eigen::Vector3d& pa,
                                           Eigen::Vector3d& pb) const {
  const Eigen::Vector3d axis = a1 - a0;
  const double length = axis.norm();
  fcl::Capsuled segment(0.0, length);
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / length)
                    .toRotationMatrix();
  tf.translation() = 0.5 * (a0 + a1);
  // libccd's GJK as GJKSolver_libccd::shapeDistance runs it (what fcl::distance dispatches
  // to), with the polytope's object made once (Impl::gjk) instead of on every query.
  using SegmentGjk = fcl::detail::GJKInitializer<double, fcl::Capsuled>;
  const fcl::detail::GJKSolver_libccd<double> solver;  // its default iteration limit
  fcl::Vector3d fa, fb;
  dist = -1.0;
  void* segment_gjk = SegmentGjk::createGJKObject(segment, tf);
  const bool separated = fcl::detail::GJKDistance<double>(
      segment_gjk, SegmentGjk::getSupportFunction(), impl_->gjk,
      Impl::ConvexGjk::getSupportFunction(), solver.max_distance_iterations,
      /*tolerance=*/1e-12, &dist, &fa, &fb);
  SegmentGjk::deleteGJKObject(segment_gjk);
  pa = fa;
  pb = fb;
  return separated;
}

DistanceResult ConvexObstacle::distanceToCapsuleLibccd(const Eigen::Vector3d& a0,
                                                       const Eigen::Vector3d& a1,
                                                       double radius) const {
  DistanceResult out;
  double dist = -1.0;
  Eigen::Vector3d pa, pb;
  if ((a1 - a0).norm() > 1e-9 && libccdSegmentDistance(a0, a1, dist, pa, pb) && dist > 1e-7) {
    const Eigen::Vector3d n = (pb - pa) / (pb - pa).norm();
    out.distance = dist - radius;
    out.normal = n;
    out.point_a = pa + radius * n;
    out.point_b = pb;
    return out;
  }
  return distanceToCapsule(a0, a1, radius);
}

DistanceResult ConvexObstacle::distanceToCapsule(const Eigen::Vector3d& a0,
                                                 const Eigen::Vector3d& a1,
                                                 double radius) const {
  DistanceResult out;
  const Eigen::Vector3d axis = a1 - a0;
  const double length = axis.norm();
  // 1. Does the capsule's segment enter the polytope? Clip it against every face plane.
  double t_in = 0.0, t_out = 1.0;
  for (size_t f = 0; f < impl_->normals.size() && t_in <= t_out; ++f) {
    const double s0 = impl_->normals[f].dot(a0) - impl_->offsets[f];
    const double ds = impl_->normals[f].dot(axis);
    if (std::abs(ds) < 1e-15) {
      if (s0 > 0) t_in = 2.0;  // parallel and outside
      continue;
    }
    const double t = -s0 / ds;
    if (ds > 0) t_out = std::min(t_out, t); else t_in = std::max(t_in, t);
  }
  if (t_in <= t_out) {
    // Penetration: separate along the face normal that needs the least motion (an upper bound
    // on the depth, exact when a face is the separating direction). Normal A->B = -face normal.
    double best = std::numeric_limits<double>::infinity();
    size_t best_f = 0;
    for (size_t f = 0; f < impl_->normals.size(); ++f) {
      const double depth =
          impl_->offsets[f] - std::min(impl_->normals[f].dot(a0), impl_->normals[f].dot(a1));
      if (depth < best) {
        best = depth;
        best_f = f;
      }
    }
    const Eigen::Vector3d& nf = impl_->normals[best_f];
    const Eigen::Vector3d deepest = nf.dot(a0) <= nf.dot(a1) ? a0 : a1;
    out.distance = -best - radius;
    out.normal = -nf;
    out.point_a = deepest - radius * nf;
    out.point_b = deepest + nf * (impl_->offsets[best_f] - nf.dot(deepest));
    return out;
  }
  // 2. The axis is outside: GJK between the axis segment and the polytope gives the exact axis
  //    distance; the capsule's is that minus the radius, separated or overlapping alike. The
  //    project's own GJK (segmentGjk) first; libccd's (FCL) where it does not converge.
  if (length > 1e-9) {
    double dist = -1.0;
    Eigen::Vector3d pa, pb;
    bool separated = false;
    const GjkPolytope P{vertices_, impl_->adjacency_offsets, impl_->adjacency, triangles_[0][0]};
    const int own = segmentGjk(a0, a1, P, center_, dist, pa, pb);
    if (own >= 0) {
      separated = own == 1;
    } else {
      separated = libccdSegmentDistance(a0, a1, dist, pa, pb);
    }
    if (separated && dist > 1e-7) {
      const Eigen::Vector3d n = (pb - pa) / (pb - pa).norm();
      out.distance = dist - radius;
      out.normal = n;
      out.point_a = pa + radius * n;
      out.point_b = pb;
      return out;
    }
  }
  // 3. A sphere, or the axis touching the surface: exact segment-polytope distance over the
  //    boundary triangles, minus the radius.
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_seg = a0, best_poly = vertices_[0];
  auto consider = [&](const Eigen::Vector3d& ps, const Eigen::Vector3d& pp) {
    const double d = (ps - pp).norm();
    if (d < best) {
      best = d;
      best_seg = ps;
      best_poly = pp;
    }
  };
  for (const auto& tri : triangles_) {
    const Eigen::Vector3d& A = vertices_[tri[0]];
    const Eigen::Vector3d& B = vertices_[tri[1]];
    const Eigen::Vector3d& C = vertices_[tri[2]];
    const Eigen::Vector3d* edges[3][2] = {{&A, &B}, {&B, &C}, {&C, &A}};
    for (auto& e : edges) {
      double s = 0, t = 0;
      closestPointsSegments(a0, a1, *e[0], *e[1], s, t);
      consider(a0 + s * axis, *e[0] + t * (*e[1] - *e[0]));
    }
    Eigen::Vector3d proj;
    if (projectInsideTriangle(a0, A, B, C, proj)) consider(a0, proj);
    if (projectInsideTriangle(a1, A, B, C, proj)) consider(a1, proj);
  }
  Eigen::Vector3d n = best_poly - best_seg;
  n = n.norm() > 1e-12 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitX();
  out.distance = best - radius;
  out.normal = n;
  out.point_a = best_seg + radius * n;
  out.point_b = best_poly;
  return out;
}

}  // namespace safe_teleop
