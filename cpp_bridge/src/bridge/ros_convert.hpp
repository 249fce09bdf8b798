// Message <-> Eigen conversions of the live node (header-only, no state).
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <shape_msgs/Mesh.h>
#include <shape_msgs/SolidPrimitive.h>

#include <Eigen/Geometry>
#include <cmath>

#include "safe_teleop_core/shapes.hpp"

namespace safe_teleop_bridge {

inline Eigen::Isometry3d toIsometry(const geometry_msgs::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << p.position.x, p.position.y, p.position.z;
  Eigen::Quaterniond q(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
  T.linear() = q.normalized().toRotationMatrix();
  return T;
}

inline Eigen::Isometry3d toIsometry(const geometry_msgs::Transform& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << t.translation.x, t.translation.y, t.translation.z;
  T.linear() = Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return T;
}

// Finite, with a unit quaternion (|q| within 1e-3 of 1); an all-zero quaternion (an unset
// pose: identity by MoveIt's convention) only when allow_zero_quaternion.
inline bool poseValid(const geometry_msgs::Pose& p, bool allow_zero_quaternion) {
  const double v[7] = {p.position.x, p.position.y, p.position.z, p.orientation.x,
                       p.orientation.y, p.orientation.z, p.orientation.w};
  for (double x : v) {
    if (!std::isfinite(x)) return false;
  }
  const double n = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
  if (n < 1e-9) return allow_zero_quaternion;
  return std::abs(n - 1.0) < 1e-3;
}

inline safe_teleop::Primitive toPrimitive(const shape_msgs::SolidPrimitive& msg) {
  safe_teleop::Primitive p;
  p.type = msg.type;
  p.dimensions.assign(msg.dimensions.begin(), msg.dimensions.end());
  return p;
}

inline safe_teleop::LocalShape meshShape(const shape_msgs::Mesh& mesh) {
  safe_teleop::LocalShape s;
  for (const auto& p : mesh.vertices) s.vertices.emplace_back(p.x, p.y, p.z);
  for (const auto& t : mesh.triangles) {
    s.triangles.emplace_back(static_cast<int>(t.vertex_indices[0]),
                             static_cast<int>(t.vertex_indices[1]),
                             static_cast<int>(t.vertex_indices[2]));
  }
  return s;
}

}  // namespace safe_teleop_bridge
