// Actuated joints and limits of a URDF, read with urdfdom. No ROS headers.
#pragma once

#include <string>
#include <vector>

namespace safe_teleop {

// One actuated joint as the URDF states it. SI units: rad or m, rad/s or m/s, N·m or N.
struct JointInfo {
  std::string name;
  std::string type;  // "revolute", "continuous" or "prismatic"
  double lower = 0.0;     // -inf for continuous joints
  double upper = 0.0;     // +inf for continuous joints
  double velocity = 0.0;  // 0 when the URDF gives none
  double effort = 0.0;    // 0 when the URDF gives none
};

// Actuated joints of `urdf_xml`, sorted by name.
// Throws std::invalid_argument when the XML is not a valid URDF.
std::vector<JointInfo> actuatedJointsFromUrdf(const std::string& urdf_xml);

}  // namespace safe_teleop
