// gtest: the ROS-free shape conversion of the live node (primitives -> circumscribed polytopes),
// checked against the true shapes: every sampled surface point of the primitive lies inside the
// polytope, the polytope is no larger than the stated bound, and bad dimensions are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "safe_teleop_core/collision.hpp"
#include "safe_teleop_core/shapes.hpp"

using namespace safe_teleop;

namespace {

Primitive prim(PrimitiveType t, std::vector<double> d) {
  Primitive p;
  p.type = static_cast<uint8_t>(t);
  p.dimensions = std::move(d);
  return p;
}

// Largest signed distance (m) of p outside any face plane (<= 0: inside the convex polytope).
// Each face's normal is oriented away from the vertex centroid, so the result does not depend on
// the triangles' winding.
double outside(const LocalShape& s, const Eigen::Vector3d& p) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& v : s.vertices) c += v;
  c /= static_cast<double>(s.vertices.size());
  double worst = -std::numeric_limits<double>::infinity();
  for (const auto& t : s.triangles) {
    const Eigen::Vector3d& a = s.vertices[t[0]];
    Eigen::Vector3d n = (s.vertices[t[1]] - a).cross(s.vertices[t[2]] - a);
    if (n.norm() < 1e-15) continue;
    n.normalize();
    if (n.dot(a - c) < 0) n = -n;
    worst = std::max(worst, n.dot(p - a));
  }
  return worst;
}

// Smallest distance (m) from the centroid to a face plane.
double inradius(const LocalShape& s) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& v : s.vertices) c += v;
  c /= static_cast<double>(s.vertices.size());
  double r = std::numeric_limits<double>::infinity();
  for (const auto& t : s.triangles) {
    const Eigen::Vector3d& a = s.vertices[t[0]];
    const Eigen::Vector3d n = (s.vertices[t[1]] - a).cross(s.vertices[t[2]] - a).normalized();
    r = std::min(r, std::abs(n.dot(a - c)));
  }
  return r;
}

void expectValidIndices(const LocalShape& s) {
  for (const auto& t : s.triangles) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_GE(t[k], 0);
      ASSERT_LT(t[k], static_cast<int>(s.vertices.size()));
    }
  }
}

}  // namespace

TEST(Shapes, BoxIsItsEightCorners) {
  const LocalShape s = primitiveShape(prim(PrimitiveType::kBox, {0.2, 0.4, 0.6}));
  ASSERT_EQ(s.vertices.size(), 8u);
  ASSERT_EQ(s.triangles.size(), 12u);
  expectValidIndices(s);
  for (const auto& v : s.vertices) {
    EXPECT_DOUBLE_EQ(std::abs(v.x()), 0.1);
    EXPECT_DOUBLE_EQ(std::abs(v.y()), 0.2);
    EXPECT_DOUBLE_EQ(std::abs(v.z()), 0.3);
  }
  EXPECT_NEAR(outside(s, Eigen::Vector3d(0.1, 0.2, 0.3)), 0.0, 1e-12);   // a corner
  EXPECT_NEAR(outside(s, Eigen::Vector3d(0.15, 0.0, 0.0)), 0.05, 1e-12);  // 5 cm beyond +x
  EXPECT_NO_THROW(ConvexObstacle(s.vertices, s.triangles));
}

TEST(Shapes, CylinderContainsTheCylinder) {
  const double h = 0.3, r = 0.05;
  const LocalShape s = primitiveShape(prim(PrimitiveType::kCylinder, {h, r}));
  ASSERT_EQ(s.vertices.size(), static_cast<size_t>(2 * kCircleSides + 2));
  ASSERT_EQ(s.triangles.size(), static_cast<size_t>(4 * kCircleSides));
  expectValidIndices(s);
  for (int i = 0; i < 720; ++i) {
    const double a = 2 * M_PI * i / 720.0;
    for (double z : {-h / 2, 0.0, h / 2}) {
      EXPECT_LE(outside(s, Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z)), 1e-12);
    }
  }
  // circumscribed: the faces touch the circle (inradius r), the vertices are r / cos(pi/16) out
  double rmax = 0;
  for (const auto& v : s.vertices) rmax = std::max(rmax, std::hypot(v.x(), v.y()));
  EXPECT_NEAR(rmax, r / std::cos(M_PI / kCircleSides), 1e-12);
  const double mid = M_PI / kCircleSides;  // a side's midpoint direction: the face touches there
  EXPECT_NEAR(outside(s, Eigen::Vector3d(r * std::cos(mid), r * std::sin(mid), 0)), 0.0, 1e-12);
  EXPECT_NO_THROW(ConvexObstacle(s.vertices, s.triangles));
}

TEST(Shapes, ConeContainsTheConeApexUp) {
  const double h = 0.2, r = 0.08;
  const LocalShape s = primitiveShape(prim(PrimitiveType::kCone, {h, r}));
  ASSERT_EQ(s.vertices.size(), static_cast<size_t>(kCircleSides + 2));
  ASSERT_EQ(s.triangles.size(), static_cast<size_t>(2 * kCircleSides));
  expectValidIndices(s);
  EXPECT_LE(outside(s, Eigen::Vector3d(0, 0, h / 2)), 1e-12);        // the apex
  EXPECT_GT(outside(s, Eigen::Vector3d(0, 0, h / 2 + 0.01)), 0.003);  // 1 cm above it: outside
  for (int i = 0; i < 360; ++i) {
    const double a = 2 * M_PI * i / 360.0;
    for (double f : {0.0, 0.5, 0.9}) {  // circles of the true cone at heights along the axis
      const double z = -h / 2 + f * h, rr = r * (1 - f);
      EXPECT_LE(outside(s, Eigen::Vector3d(rr * std::cos(a), rr * std::sin(a), z)), 1e-12);
    }
  }
  EXPECT_NO_THROW(ConvexObstacle(s.vertices, s.triangles));
}

TEST(Shapes, SphereFacesTouchTheSphereFromOutside) {
  const double r = 0.07;
  const LocalShape s = primitiveShape(prim(PrimitiveType::kSphere, {r}));
  ASSERT_EQ(s.vertices.size(), 66u);
  ASSERT_EQ(s.triangles.size(), 128u);
  expectValidIndices(s);
  EXPECT_NEAR(inradius(s), r, 1e-12);
  double rmax = 0;
  for (const auto& v : s.vertices) rmax = std::max(rmax, v.norm());
  EXPECT_LT(rmax, 1.2 * r);  // at most 20 % bigger than the sphere
  for (int i = 0; i < 2000; ++i) {  // a Fibonacci sphere of surface points
    const double z = 1 - 2 * (i + 0.5) / 2000.0, t = M_PI * (1 + std::sqrt(5.0)) * i;
    const Eigen::Vector3d p(std::sqrt(1 - z * z) * std::cos(t), std::sqrt(1 - z * z) * std::sin(t), z);
    EXPECT_LE(outside(s, r * p), 1e-12);
  }
  // a capsule 10 cm from the sphere: the polytope's distance is at most 10 cm, and no more than
  // the polytope's excess (rmax - r) below it
  const ConvexObstacle ob(s.vertices, s.triangles);
  const DistanceResult d = ob.distanceToCapsule(Eigen::Vector3d(r + 0.12, -0.1, 0),
                                                Eigen::Vector3d(r + 0.12, 0.1, 0), 0.02);
  EXPECT_LE(d.distance, 0.10 + 1e-9);
  EXPECT_GE(d.distance, 0.10 - (rmax - r) - 1e-9);
}

TEST(Shapes, BadPrimitivesAreRefused) {
  EXPECT_THROW(primitiveShape(prim(PrimitiveType::kBox, {0.1, 0.1})), std::invalid_argument);
  EXPECT_THROW(primitiveShape(prim(PrimitiveType::kBox, {0.1, -0.1, 0.1})), std::invalid_argument);
  EXPECT_THROW(primitiveShape(prim(PrimitiveType::kSphere, {std::nan("")})), std::invalid_argument);
  EXPECT_THROW(primitiveShape(prim(PrimitiveType::kCylinder, {0.1, 0.0})), std::invalid_argument);
  EXPECT_THROW(primitiveShape(prim(PrimitiveType::kCone,
                                   {std::numeric_limits<double>::infinity(), 0.1})),
               std::invalid_argument);
  Primitive unknown;
  unknown.type = 9;
  unknown.dimensions = {0.1, 0.1, 0.1};
  EXPECT_THROW(primitiveShape(unknown), std::invalid_argument);
}
