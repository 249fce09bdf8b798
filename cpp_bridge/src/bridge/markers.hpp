// rviz markers of the live node (/safe_teleop/bridge_markers): the capsules (red when in an
// active constraint), the obstacles' world meshes and the closest-point segments of the pairs
// in the QP. Pure: builds a MarkerArray from copies; publishing is the caller's.
#pragma once

#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "obstacle_store.hpp"
#include "safe_teleop_core/controller.hpp"

namespace safe_teleop_bridge {

visualization_msgs::MarkerArray buildMarkers(
    const std::vector<safe_teleop::Controller::CapsuleWorld>& capsules,
    const std::vector<safe_teleop::PairInfo>& pairs, const MeshMap& meshes,
    const std::string& frame, const ros::Time& stamp, const ros::Duration& lifetime);

}  // namespace safe_teleop_bridge
