#include "safe_teleop_core/collision.hpp"

#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace safe_teleop {

namespace {

double clamp01(double v) { return std::min(1.0, std::max(0.0, v)); }

// Outward unit normal of a capsule (segment [a0, a1], radius r) at the surface point p; the
// fallback is used when p lies on the axis.
Eigen::Vector3d capsuleNormalAt(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                const Eigen::Vector3d& p, const Eigen::Vector3d& fallback) {
  const Eigen::Vector3d d = a1 - a0;
  const double len2 = d.squaredNorm();
  const double s = len2 > 0 ? clamp01((p - a0).dot(d) / len2) : 0.0;
  const Eigen::Vector3d n = p - (a0 + s * d);
  const double norm = n.norm();
  if (norm > 1e-9) return n / norm;
  const double fn = fallback.norm();
  return fn > 1e-12 ? Eigen::Vector3d(fallback / fn) : Eigen::Vector3d::UnitX();
}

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
  std::shared_ptr<fcl::Convexd> convex;
};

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
  }
  impl_->convex = std::make_shared<fcl::Convexd>(verts, static_cast<int>(triangles_.size()),
                                                 faces, false);
  Eigen::Vector3d lo = vertices_[0], hi = vertices_[0];
  for (const auto& v : vertices_) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  center_ = 0.5 * (lo + hi);
  for (const auto& v : vertices_) bounding_radius_ = std::max(bounding_radius_, (v - center_).norm());
}

ConvexObstacle::~ConvexObstacle() = default;

DistanceResult ConvexObstacle::distanceToCapsule(const Eigen::Vector3d& a0,
                                                 const Eigen::Vector3d& a1,
                                                 double radius) const {
  DistanceResult out;
  const Eigen::Vector3d axis = a1 - a0;
  const double length = axis.norm();
  if (length < 1e-9) {
    // A sphere: the degenerate capsule.
    fcl::Sphered sphere(radius);
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() = a0;
    fcl::DistanceRequestd request(true, true);
    request.gjk_solver_type = fcl::GST_LIBCCD;
    fcl::DistanceResultd result;
    fcl::distance(&sphere, tf, impl_->convex.get(), fcl::Transform3d::Identity(), request,
                  result);
    out.distance = result.min_distance;
    out.point_a = result.nearest_points[0];
    out.point_b = result.nearest_points[1];
    out.normal = capsuleNormalAt(a0, a0, out.point_a, out.point_b - out.point_a);
    return out;
  }
  fcl::Capsuled capsule(radius, length);
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / length).toRotationMatrix();
  tf.translation() = 0.5 * (a0 + a1);
  fcl::DistanceRequestd request(true, true);
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd result;
  fcl::distance(&capsule, tf, impl_->convex.get(), fcl::Transform3d::Identity(), request, result);
  out.distance = result.min_distance;
  out.point_a = result.nearest_points[0];
  out.point_b = result.nearest_points[1];
  // Outward normal of the capsule at its witness point: well defined also when penetrating.
  const Eigen::Vector3d fallback =
      out.distance >= 0 ? Eigen::Vector3d(out.point_b - out.point_a)
                        : Eigen::Vector3d(out.point_a - out.point_b);
  out.normal = capsuleNormalAt(a0, a1, out.point_a, fallback);
  return out;
}

}  // namespace safe_teleop
