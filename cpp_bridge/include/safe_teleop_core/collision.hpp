// Distances between capsules (robot links) and convex obstacles. No ROS headers.
//
// Capsule-capsule: exact segment-segment closest points (closed form), signed.
// Capsule-convex: the axis clipped against the faces (penetration), else GJK between the axis
// segment and the polytope (the project's own, libccd's where it does not converge), both
// nearest points in world.
#pragma once

#include <Eigen/Dense>

#include <memory>
#include <string>
#include <vector>

namespace safe_teleop {

// A capsule attached to a URDF link: the set of points within `radius` (m) of the segment
// [p0, p1] (m, link frame).
struct CapsuleSpec {
  std::string name;
  std::string link;
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

// Result of a distance query. distance < 0 means penetration (depth = -distance).
// point_a / point_b: nearest points on A and B (world, m). normal: unit vector from A toward B
// (the direction along which increasing the separation increases the distance).
struct DistanceResult {
  double distance = 0.0;
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d point_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();
};

// Closest points between segments [a0, a1] and [b0, b1]; s, t in [0, 1].
void closestPointsSegments(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                           const Eigen::Vector3d& b0, const Eigen::Vector3d& b1,
                           double& s, double& t);

// Signed capsule-capsule distance, world-frame segment ends.
DistanceResult capsuleCapsuleDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                      double ra, const Eigen::Vector3d& b0,
                                      const Eigen::Vector3d& b1, double rb);

// A convex obstacle in the world frame (vertices in m; triangles index vertices). The shape
// used is the convex polytope of the given faces; it must be convex and closed.
class ConvexObstacle {
 public:
  // Throws std::invalid_argument on empty, non-finite or out-of-range input.
  ConvexObstacle(const std::vector<Eigen::Vector3d>& vertices_world,
                 const std::vector<Eigen::Vector3i>& triangles);
  ~ConvexObstacle();
  ConvexObstacle(const ConvexObstacle&) = delete;
  ConvexObstacle& operator=(const ConvexObstacle&) = delete;

  // Signed distance from the capsule (world segment [a0, a1], radius) to this obstacle.
  // A = capsule, B = obstacle.
  DistanceResult distanceToCapsule(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                   double radius) const;

  // The same distance with libccd's GJK (FCL) for the separated case instead of the project's
  // own: the reference the tests compare distanceToCapsule with.
  DistanceResult distanceToCapsuleLibccd(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                         double radius) const;

  // A lower bound on the capsule's distance (m): the gap along the axis from this obstacle's
  // centre to the capsule's midpoint (a separating-plane bound; negative: no information).
  double separationLowerBound(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                              double radius) const;

  const Eigen::Vector3d& center() const { return center_; }
  double boundingRadius() const { return bounding_radius_; }  // m, about center()
  const Eigen::Vector3d& boxMin() const { return box_min_; }  // axis-aligned bounds (m, world)
  const Eigen::Vector3d& boxMax() const { return box_max_; }
  const std::vector<Eigen::Vector3d>& vertices() const { return vertices_; }
  const std::vector<Eigen::Vector3i>& triangles() const { return triangles_; }

 private:
  // libccd's GJK between the segment [a0, a1] (length > 0) and the polytope: true when
  // separated, with the distance (m) and the nearest points (world).
  bool libccdSegmentDistance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, double& dist,
                             Eigen::Vector3d& pa, Eigen::Vector3d& pb) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<Eigen::Vector3i> triangles_;
  Eigen::Vector3d center_ = Eigen::Vector3d::Zero();
  double bounding_radius_ = 0.0;
  Eigen::Vector3d box_min_ = Eigen::Vector3d::Zero(), box_max_ = Eigen::Vector3d::Zero();
};

}  // namespace safe_teleop
