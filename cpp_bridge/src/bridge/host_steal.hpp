// Steal time: the CPU time the hypervisor gave to others while this VM's vCPUs wanted to run
// (the "steal" column of /proc/stat, all CPUs), over a sliding window. A paused VM wakes the
// control loop late however the node behaves; ControllerStatus.host_steal_ms reports it beside
// the loop's own overruns. ROS-free (unit tested in cpp_bridge/test/test_bridge_parts).
#pragma once

#include <cmath>
#include <deque>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include <unistd.h>

namespace safe_teleop_bridge {

// Total steal (ms, all CPUs) of the text of /proc/stat: the 8th value of its aggregate "cpu "
// line, in USER_HZ ticks (ms_per_tick each). NaN when the line or the column is missing (an old
// kernel, no /proc).
inline double parseStealMs(const std::string& proc_stat, double ms_per_tick) {
  std::istringstream in(proc_stat);
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, 4, "cpu ") != 0) continue;
    std::istringstream fields(line.substr(4));
    double v = 0.0;
    for (int k = 0; k < 8; ++k) {
      if (!(fields >> v)) return std::numeric_limits<double>::quiet_NaN();
    }
    return v * ms_per_tick;  // user nice system idle iowait irq softirq steal
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// Steal over the last window_s seconds from samples (t_s, total steal ms) added in time order.
class StealWindow {
 public:
  explicit StealWindow(double window_s) : window_s_(window_s) {}
  void setWindow(double window_s) { window_s_ = window_s; }
  // A sample at t_s (monotonic s); NaN totals are ignored.
  void add(double t_s, double total_ms) {
    if (!std::isfinite(total_ms)) return;
    samples_.emplace_back(t_s, total_ms);
    // keep one sample at or before the window's start (the base of the difference)
    while (samples_.size() > 2 && samples_[1].first <= t_s - window_s_) samples_.pop_front();
  }
  // Steal (ms) between the sample at or before now - window (else the oldest) and the newest;
  // NaN without two samples.
  double stealMs() const {
    if (samples_.size() < 2) return std::numeric_limits<double>::quiet_NaN();
    return samples_.back().second - samples_.front().second;
  }

 private:
  double window_s_;
  std::deque<std::pair<double, double>> samples_;
};

// The total steal (ms) of this machine now; NaN where /proc/stat cannot be read.
inline double readStealMs() {
  std::ifstream f("/proc/stat");
  if (!f) return std::numeric_limits<double>::quiet_NaN();
  std::string head;
  std::getline(f, head);  // the aggregate line comes first
  const long hz = sysconf(_SC_CLK_TCK);
  return parseStealMs(head + "\n", hz > 0 ? 1000.0 / static_cast<double>(hz) : 10.0);
}

}  // namespace safe_teleop_bridge
