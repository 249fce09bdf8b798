// ControllerStatus of the live node (status.hpp).
#include "status.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace safe_teleop_bridge {

safe_teleop_msgs::ControllerStatus buildStatus(const Snapshot& snap, const ControlLoop& loop,
                                               RejectedMap& rejected, const ros::Time& now,
                                               double host_steal_ms) {
  safe_teleop_msgs::ControllerStatus s;
  const auto& last = snap.last;
  s.header.stamp = now;
  s.state = snap.state;
  s.message = snap.message;
  s.solve_time_us = last.step_time_us;
  s.qp_status = last.qp_status;
  s.avoidance_enabled = snap.avoidance;
  s.obstacle_count = snap.obstacle_count;
  s.min_self_distance_m = snap.started ? last.min_self_distance_m : std::nan("");
  s.min_obstacle_distance_m = snap.started ? last.min_obstacle_distance_m
                                           : std::numeric_limits<double>::infinity();
  s.active_constraint_count = static_cast<uint32_t>(last.active_pairs.size());
  s.active_pairs = last.active_pairs;
  for (const auto& pair : last.pairs) {
    if (pair.active) s.limiting_pairs.push_back(pair.a + "|" + pair.b);
  }
  s.limiting_joints = last.limiting_joints;
  s.tracking_error = snap.tracking_error;
  s.joint_state_age_s = snap.started ? (now - snap.measured_time).toSec()
                                     : std::numeric_limits<double>::infinity();
  s.command_scale = last.command_scale;
  s.min_command_margin_m = last.min_command_margin_m;
  s.dropped_pairs = static_cast<uint32_t>(std::max(0, last.dropped_pairs));
  loop.lateness(s.loop_period_error_p50_us, s.loop_period_error_p99_us,
                s.loop_period_error_max_us);
  const ControlLoop::Timing t = loop.timing();
  s.loop_cycles = t.cycles;
  s.loop_overruns = t.overruns;
  s.loop_preempted_cycles = t.preempted;
  s.loop_late_wakeups = t.late_wakeups;
  s.loop_catchup_cycles = t.catchups;
  s.loop_cycle_cpu_p99_us = t.cycle_cpu_p99_us;
  s.loop_cycle_cpu_max_us = t.cycle_cpu_max_us;
  s.loop_cycle_wall_max_us = t.cycle_wall_max_us;
  s.host_steal_ms = host_steal_ms;
  for (auto it = rejected.begin(); it != rejected.end();) {
    if ((now - it->second.first).toSec() > 10.0) {
      it = rejected.erase(it);
    } else {
      s.rejected_obstacles.push_back(it->first + ": " + it->second.second);
      ++it;
    }
  }
  return s;
}

}  // namespace safe_teleop_bridge
