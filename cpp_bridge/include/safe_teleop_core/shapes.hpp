// ROS-free shape conversion for the live node's obstacles (no ROS headers).
//
// A CollisionObject primitive (shape_msgs/SolidPrimitive's type and dimensions, copied into a
// `Primitive`) becomes a convex polytope that CONTAINS the true shape (circumscribed), so a
// distance to the polytope is never larger than the distance to the shape:
//   box      dimensions [x, y, z] (m): its 8 corners, 12 triangles (exact);
//   cylinder dimensions [height, radius] (m), axis z, centred: two 16-gons whose edges are
//            tangent to the circle (vertex radius r / cos(pi/16)), 64 triangles;
//   cone     dimensions [height, radius] (m), axis z, centred, apex at +height/2: a 16-gon base
//            (same rule) and the apex, 32 triangles;
//   sphere   dimensions [radius] (m): an octahedron subdivided twice (66 vertices, 128
//            triangles) scaled so that the smallest face distance from the centre is r.
// Frames: the polytope is in the primitive's own frame (the pose comes separately).
// Triangles are counter-clockwise seen from outside (outward normals).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace safe_teleop {

// The same codes as shape_msgs/SolidPrimitive.
enum class PrimitiveType : uint8_t { kBox = 1, kSphere = 2, kCylinder = 3, kCone = 4 };

struct Primitive {
  uint8_t type = 0;                // a PrimitiveType code (shape_msgs numbering)
  std::vector<double> dimensions;  // m, as in shape_msgs/SolidPrimitive
};

// A convex shape in its own frame: vertices (m) and triangles (vertex indices).
struct LocalShape {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

// Throws std::invalid_argument for an unknown type or missing / non-finite / non-positive
// dimensions.
LocalShape primitiveShape(const Primitive& primitive);

// Sides of the polygons that stand in for circles (cylinder, cone).
constexpr int kCircleSides = 16;

}  // namespace safe_teleop
