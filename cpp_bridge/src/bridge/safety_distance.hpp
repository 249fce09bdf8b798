// Object ids in the live node: which safety distance d_s (m) an obstacle gets (its own from
// ~node/obstacle_d_safety_m, object id -> m, else the controller's default), and which of the
// controller's parts "<id>#<k>" belong to an object. ROS-free (unit tested in
// cpp_bridge/test/test_bridge_safety_distance.cpp).
#pragma once

#include <cmath>
#include <limits>
#include <map>
#include <string>

namespace safe_teleop_bridge {

// True when `text` is one or more decimal digits.
inline bool allDigits(const std::string& text, size_t from = 0) {
  return from < text.size() && text.find_first_not_of("0123456789", from) == std::string::npos;
}

// True when `key` is a part "<id>#<k>" of object `id` (the node holds object id's k-th shape
// as "<id>#<k>"); the parts of a candidate "<id>#2" ("<id>#2#0", ...) are not parts of `id`.
inline bool isPartOf(const std::string& key, const std::string& id) {
  return key.size() > id.size() + 1 && key.compare(0, id.size(), id) == 0 &&
         key[id.size()] == '#' && allDigits(key, id.size() + 1);
}

// The own d_s (m) of the CollisionObject `id`, NaN when it has none (the controller's default
// d_safety_m applies). The grounding names the k-th candidate of an ambiguous phrase
// "<name>#<k>" (grounding/types.py obstacle_key): a candidate is that object, so an id
// "<name>#<digits>" without an entry of its own gets the entry of "<name>".
inline double ownSafetyDistance(const std::map<std::string, double>& own, const std::string& id) {
  auto it = own.find(id);
  if (it != own.end()) return it->second;
  const size_t sep = id.rfind('#');
  if (sep != std::string::npos && sep > 0 && allDigits(id, sep + 1)) {
    it = own.find(id.substr(0, sep));
    if (it != own.end()) return it->second;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace safe_teleop_bridge
