// Which safety distance d_s (m) an obstacle gets in the live node: its own from
// ~node/obstacle_d_safety_m (object id -> m), else the controller's default. ROS-free (unit
// tested in cpp_bridge/test/test_bridge_safety_distance.cpp).
#pragma once

#include <cmath>
#include <limits>
#include <map>
#include <string>

namespace safe_teleop_bridge {

// The own d_s (m) of the CollisionObject `id`, NaN when it has none (the controller's default
// d_safety_m applies).
inline double ownSafetyDistance(const std::map<std::string, double>& own, const std::string& id) {
  auto it = own.find(id);
  if (it != own.end()) return it->second;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace safe_teleop_bridge
