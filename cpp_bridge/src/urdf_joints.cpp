#include "safe_teleop_core/urdf_joints.hpp"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace safe_teleop {

std::vector<JointInfo> actuatedJointsFromUrdf(const std::string& urdf_xml) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
  if (!model) {
    throw std::invalid_argument("urdfdom could not parse the URDF (see its log for the reason)");
  }
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<JointInfo> joints;
  for (const auto& entry : model->joints_) {
    const urdf::JointConstSharedPtr& joint = entry.second;
    JointInfo info;
    info.name = joint->name;
    switch (joint->type) {
      case urdf::Joint::REVOLUTE: info.type = "revolute"; break;
      case urdf::Joint::CONTINUOUS: info.type = "continuous"; break;
      case urdf::Joint::PRISMATIC: info.type = "prismatic"; break;
      default: continue;  // fixed, floating, planar: no coordinate the controller drives
    }
    if (joint->limits) {
      info.lower = joint->limits->lower;
      info.upper = joint->limits->upper;
      info.velocity = joint->limits->velocity;
      info.effort = joint->limits->effort;
    }
    if (joint->type == urdf::Joint::CONTINUOUS) {
      info.lower = -inf;
      info.upper = inf;
    }
    joints.push_back(info);
  }
  std::sort(joints.begin(), joints.end(),
            [](const JointInfo& a, const JointInfo& b) { return a.name < b.name; });
  return joints;
}

}  // namespace safe_teleop
