// Circumscribed polytopes of the CollisionObject primitives (see shapes.hpp for the maths).
#include "safe_teleop_core/shapes.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace safe_teleop {

LocalShape primitiveShape(const Primitive& prim) {
  LocalShape s;
  auto dim = [&](size_t i) {
    if (prim.dimensions.size() <= i || !std::isfinite(prim.dimensions[i]) ||
        prim.dimensions[i] <= 0) {
      throw std::invalid_argument("primitive dimensions missing, non-finite or not positive");
    }
    return prim.dimensions[i];
  };
  const int k = kCircleSides;
  const double grow = 1.0 / std::cos(M_PI / k);  // polygon around the circle
  const auto type = static_cast<PrimitiveType>(prim.type);
  if (type == PrimitiveType::kBox) {
    const Eigen::Vector3d h(dim(0) / 2, dim(1) / 2, dim(2) / 2);
    for (int x : {-1, 1})
      for (int y : {-1, 1})
        for (int z : {-1, 1}) s.vertices.emplace_back(x * h.x(), y * h.y(), z * h.z());
    s.triangles = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                   {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  } else if (type == PrimitiveType::kCylinder || type == PrimitiveType::kCone) {
    const double height = dim(0), radius = dim(1) * grow;
    const bool cone = type == PrimitiveType::kCone;
    for (int i = 0; i < k; ++i) {
      const double a = 2 * M_PI * i / k;
      s.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -height / 2);
    }
    const int bottom = k;
    s.vertices.emplace_back(0, 0, -height / 2);
    if (cone) {
      s.vertices.emplace_back(0, 0, height / 2);
      for (int i = 0; i < k; ++i) {
        s.triangles.emplace_back(i, (i + 1) % k, bottom + 1);
        s.triangles.emplace_back((i + 1) % k, i, bottom);
      }
    } else {
      for (int i = 0; i < k; ++i) {
        s.vertices.emplace_back(radius * std::cos(2 * M_PI * i / k),
                                radius * std::sin(2 * M_PI * i / k), height / 2);
      }
      const int top = static_cast<int>(s.vertices.size());
      s.vertices.emplace_back(0, 0, height / 2);
      for (int i = 0; i < k; ++i) {
        const int j = (i + 1) % k;
        s.triangles.emplace_back(i, j, bottom + 1 + j);
        s.triangles.emplace_back(i, bottom + 1 + j, bottom + 1 + i);
        s.triangles.emplace_back(j, i, bottom);
        s.triangles.emplace_back(bottom + 1 + i, bottom + 1 + j, top);
      }
    }
  } else if (type == PrimitiveType::kSphere) {
    // Octahedron-based polytope, subdivided twice, scaled so its faces lie outside the sphere.
    const double r = dim(0);
    std::vector<Eigen::Vector3d> v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                      {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    std::vector<Eigen::Vector3i> f = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                      {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    for (int level = 0; level < 2; ++level) {
      std::vector<Eigen::Vector3i> nf;
      std::map<std::pair<int, int>, int> mid;
      auto midpoint = [&](int a, int b) {
        const auto key = std::make_pair(std::min(a, b), std::max(a, b));
        auto it = mid.find(key);
        if (it != mid.end()) return it->second;
        v.push_back((v[a] + v[b]).normalized());
        mid[key] = static_cast<int>(v.size()) - 1;
        return mid[key];
      };
      for (const auto& t : f) {
        const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
        nf.emplace_back(t[0], ab, ca);
        nf.emplace_back(t[1], bc, ab);
        nf.emplace_back(t[2], ca, bc);
        nf.emplace_back(ab, bc, ca);
      }
      f = nf;
    }
    double inradius = 1.0;
    for (const auto& t : f) {
      const Eigen::Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized();
      inradius = std::min(inradius, std::abs(n.dot(v[t[0]])));
    }
    for (auto& p : v) p *= r / inradius;
    s.vertices = v;
    s.triangles = f;
  } else {
    throw std::invalid_argument("unsupported primitive type " + std::to_string(prim.type));
  }
  return s;
}

}  // namespace safe_teleop
