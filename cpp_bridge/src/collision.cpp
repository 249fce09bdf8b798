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
  // 2. The axis is outside: GJK (FCL, libccd, no EPA) between the axis segment (a capsule of
  //    radius 0) and the polytope gives the exact axis distance; the capsule's is that minus the
  //    radius, separated or overlapping alike.
  if (length > 1e-9) {
    fcl::Capsuled segment(0.0, length);
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / length)
                      .toRotationMatrix();
    tf.translation() = 0.5 * (a0 + a1);
    // libccd's GJK as GJKSolver_libccd::shapeDistance runs it (what fcl::distance dispatches
    // to), with the polytope's object made once (Impl::gjk) instead of on every query.
    using SegmentGjk = fcl::detail::GJKInitializer<double, fcl::Capsuled>;
    const fcl::detail::GJKSolver_libccd<double> solver;  // its default iteration limit
    double dist = -1.0;
    fcl::Vector3d pa, pb;
    void* segment_gjk = SegmentGjk::createGJKObject(segment, tf);
    const bool separated = fcl::detail::GJKDistance<double>(
        segment_gjk, SegmentGjk::getSupportFunction(), impl_->gjk,
        Impl::ConvexGjk::getSupportFunction(), solver.max_distance_iterations,
        /*tolerance=*/1e-12, &dist, &pa, &pb);
    SegmentGjk::deleteGJKObject(segment_gjk);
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
