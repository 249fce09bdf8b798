// ControllerStatus of the live node (/safe_teleop/controller_status): what the control loop
// last handed over (its Snapshot), its wake-up lateness, who made it late, and the rejected
// obstacles. Pure.
#pragma once

#include <safe_teleop_msgs/ControllerStatus.h>

#include <map>
#include <string>
#include <utility>

#include "control_loop.hpp"

namespace safe_teleop_bridge {

// id -> (when, why) of obstacles rejected in the last 10 s (older entries are erased here).
using RejectedMap = std::map<std::string, std::pair<ros::Time, std::string>>;

// Fills the message from a snapshot (the caller holds snapshot.mutex), the loop's lateness and
// overrun counts, and the host's steal time over the lateness window (ms; NaN: not known).
safe_teleop_msgs::ControllerStatus buildStatus(const Snapshot& snapshot, const ControlLoop& loop,
                                               RejectedMap& rejected, const ros::Time& now,
                                               double host_steal_ms);

}  // namespace safe_teleop_bridge
