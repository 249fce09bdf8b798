// The control loop of the live node (control_loop.hpp).
#include "control_loop.hpp"

#include <geometry_msgs/Twist.h>
#include <sensor_msgs/JointState.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <pthread.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

namespace st = safe_teleop;
using safe_teleop_msgs::ControllerStatus;

namespace safe_teleop_bridge {

ControlLoop::ControlLoop(const NodeParams& params, std::unique_ptr<st::Controller> controller,
                         std::vector<TrajectoryGroup> groups, ros::NodeHandle& nh)
    : params_(params),
      controller_(std::move(controller)),
      groups_(std::move(groups)),
      joint_names_(controller_->jointNames()),
      period_error_us_(new std::atomic<double>[kWindow]),
      cycle_cpu_us_(new std::atomic<double>[kWindow]) {
  for (size_t i = 0; i < kWindow; ++i) period_error_us_[i] = cycle_cpu_us_[i] = 0.0;
  const int n = controller_->dof();
  q_ = qdot_ = q_cmd_ = q_meas_ = q_hold_ = q_open_ = q_meas_in_ = Eigen::VectorXd::Zero(n);
  inbox_.q_measured = Eigen::VectorXd::Zero(n);
  std::map<std::string, int> index;
  for (int i = 0; i < n; ++i) index[joint_names_[i]] = i;
  for (const auto& g : groups_) {
    std::vector<int> idx;
    for (const auto& j : g.joints) idx.push_back(index.at(j));
    group_index_.push_back(idx);
    trajectory_pubs_.push_back(nh.advertise<trajectory_msgs::JointTrajectory>(g.topic, 1));
  }
  cmd_vel_pub_ = nh.advertise<geometry_msgs::Twist>(params_.base_command_topic, 1);
  joint_command_pub_ = nh.advertise<sensor_msgs::JointState>("/safe_teleop/joint_command", 1);
  snapshot_.avoidance = controller_->avoidance();
  sem_init(&outbox_ready_, 0, 0);
}

ControlLoop::~ControlLoop() {
  stop();
  sem_destroy(&outbox_ready_);
}

void ControlLoop::start() {
  start_time_ = ros::Time::now();
  running_ = true;
  if (params_.realtime_priority > 0) {  // see Outbox (control_loop.hpp)
    publishing_ = true;
    publisher_ = std::thread(&ControlLoop::runPublisher, this);
  }
  thread_ = std::thread(&ControlLoop::run, this);
}

// The command publisher thread, only with a real-time loop (~node/realtime_priority > 0): one
// priority below the loop (SCHED_FIFO realtime_priority - 1, or normal where that is 0), so it
// runs as soon as the loop sleeps; it may block in roscpp, the loop does not. Publishes the
// newest handover; one it did not get to is replaced.
void ControlLoop::runPublisher() {
  pthread_setname_np(pthread_self(), "bridge_pub");
  if (params_.realtime_priority > 1) {
    sched_param sp;
    sp.sched_priority = params_.realtime_priority - 1;
    pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);  // else normal priority
  }
  std::vector<trajectory_msgs::JointTrajectory> trajectories;
  geometry_msgs::Twist twist;
  sensor_msgs::JointState joint_command;
  while (publishing_) {
    timespec until;
    clock_gettime(CLOCK_REALTIME, &until);
    until.tv_nsec += 100000000L;  // 0.1 s: check publishing_
    if (until.tv_nsec >= 1000000000L) {
      until.tv_nsec -= 1000000000L;
      ++until.tv_sec;
    }
    if (sem_timedwait(&outbox_ready_, &until) != 0) continue;
    bool has_twist = false;
    {
      std::lock_guard<std::mutex> lock(outbox_.mutex);
      if (!outbox_.pending) continue;
      trajectories.swap(outbox_.trajectories);
      has_twist = outbox_.has_twist;
      twist = outbox_.twist;
      joint_command.name.swap(outbox_.joint_command.name);
      joint_command.position.swap(outbox_.joint_command.position);
      joint_command.velocity.swap(outbox_.joint_command.velocity);
      joint_command.header = outbox_.joint_command.header;
      outbox_.pending = false;
    }
    if (!publishing_ || ros::isShuttingDown()) break;
    for (size_t g = 0; g < trajectories.size() && g < trajectory_pubs_.size(); ++g) {
      trajectory_pubs_[g].publish(trajectories[g]);
    }
    if (has_twist) cmd_vel_pub_.publish(twist);
    joint_command_pub_.publish(joint_command);
  }
}

void ControlLoop::stop() {
  running_ = false;
  const bool was_running = thread_.joinable();
  if (was_running) thread_.join();
  publishing_ = false;
  sem_post(&outbox_ready_);
  if (publisher_.joinable()) publisher_.join();
  if (was_running) {
    // stderr, not rosconsole: this runs after ros::shutdown (SIGINT)
    const Timing t = timing();
    std::fprintf(stderr, "safe_teleop_bridge: control loop stopped after %llu cycles; the inbox "
                 "was busy (input taken a cycle later) in %llu; longest cycle %.0f us; cycles "
                 "longer than the period: %llu the node's own (CPU time + time blocked over the "
                 "period; %llu of them blocked; CPU time of the longest %.0f us), %llu preempted "
                 "or paused (%llu of them blocked briefly, then waited for a CPU); CPU time per cycle p99/max %.0f/%.0f us (last %zu cycles); the "
                 "cycle during shutdown %.0f us; wake-ups later than one period: %llu given late "
                 "by the scheduler or the host (longest %.0f us), %llu catching up (the cycle "
                 "before ended after their slot); command handovers skipped (publisher busy): "
                 "%llu\n",
                 static_cast<unsigned long long>(t.cycles),
                 static_cast<unsigned long long>(inbox_busy_), t.cycle_wall_max_us,
                 static_cast<unsigned long long>(t.overruns),
                 static_cast<unsigned long long>(blocked_overruns_), max_overrun_cpu_us_,
                 static_cast<unsigned long long>(t.preempted),
                 static_cast<unsigned long long>(blocked_short_), t.cycle_cpu_p99_us,
                 t.cycle_cpu_max_us, kWindow, shutdown_cycle_us_,
                 static_cast<unsigned long long>(t.late_wakeups), max_wakeup_delay_us_,
                 static_cast<unsigned long long>(t.catchups),
                 static_cast<unsigned long long>(outbox_busy_.load()));
  }
}

bool ControlLoop::waitApplied(uint64_t request, double timeout_s) const {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (applied_.load() < request) {
    if (std::chrono::steady_clock::now() > deadline || !running_) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return true;
}

void ControlLoop::lateness(double& p50, double& p99, double& max) const {
  const size_t n = std::min(period_error_count_.load(), kWindow);
  std::vector<double> e(n);
  for (size_t i = 0; i < n; ++i) e[i] = period_error_us_[i].load(std::memory_order_relaxed);
  p50 = p99 = max = 0.0;
  if (e.empty()) return;
  std::sort(e.begin(), e.end());
  p50 = e[e.size() / 2];
  p99 = e[std::min(e.size() - 1, (e.size() * 99) / 100)];
  max = e.back();
}

ControlLoop::Timing ControlLoop::timing() const {
  Timing t;
  t.cycles = period_error_count_.load();
  t.overruns = overruns_.load(std::memory_order_relaxed);
  t.preempted = preempted_.load(std::memory_order_relaxed);
  t.late_wakeups = late_wakeups_.load(std::memory_order_relaxed);
  t.catchups = late_catchups_.load(std::memory_order_relaxed);
  t.cycle_wall_max_us = max_cycle_us_.load(std::memory_order_relaxed);
  // the ring's slot k is written at the end of cycle k: the newest one may still be 0
  const size_t n = std::min(static_cast<size_t>(t.cycles), kWindow);
  std::vector<double> c(n);
  for (size_t i = 0; i < n; ++i) c[i] = cycle_cpu_us_[i].load(std::memory_order_relaxed);
  if (!c.empty()) {
    std::sort(c.begin(), c.end());
    t.cycle_cpu_p99_us = c[std::min(c.size() - 1, (c.size() * 99) / 100)];
    t.cycle_cpu_max_us = c.back();
  }
  return t;
}

namespace {

double cpuNowUs() {  // CPU time of the calling thread (us); steal is not counted in it
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

long voluntarySwitches() {  // times the calling thread blocked (waited) so far
  rusage ru;
  return getrusage(RUSAGE_THREAD, &ru) == 0 ? ru.ru_nvcsw : 0;
}

// Time the calling thread has waited on the guest's run queue so far (us): the second field of
// /proc/thread-self/schedstat (ns); fd opened by the thread itself, -1: unknown (0 returned).
double runQueueWaitUs(int fd) {
  if (fd < 0) return 0.0;
  char buf[96];
  const ssize_t n = pread(fd, buf, sizeof(buf) - 1, 0);
  if (n <= 0) return 0.0;
  buf[n] = '\0';
  unsigned long long run_ns = 0, wait_ns = 0;
  if (std::sscanf(buf, "%llu %llu", &run_ns, &wait_ns) != 2) return 0.0;
  return wait_ns * 1e-3;
}

}  // namespace

// Absolute-time sleeps on CLOCK_MONOTONIC (the period does not drift); optional SCHED_FIFO.
void ControlLoop::run() {
  pthread_setname_np(pthread_self(), "bridge_loop");  // named in top -H, perf, /proc/*/task
  if (params_.realtime_priority > 0) {
    sched_param sp;
    sp.sched_priority = params_.realtime_priority;
    if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) != 0) {
      ROS_WARN("safe_teleop_bridge: SCHED_FIFO %d not permitted: normal priority",
               params_.realtime_priority);
    }
  }
  const int schedstat_fd = open("/proc/thread-self/schedstat", O_RDONLY | O_CLOEXEC);
  const long period_ns = static_cast<long>(std::llround(1e9 / params_.rate_hz));
  timespec next, prev_done;
  clock_gettime(CLOCK_MONOTONIC, &next);
  prev_done = next;
  while (running_ && ros::ok()) {
    next.tv_nsec += period_ns;
    while (next.tv_nsec >= 1000000000L) {
      next.tv_nsec -= 1000000000L;
      ++next.tv_sec;
    }
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
    timespec woke;
    clock_gettime(CLOCK_MONOTONIC, &woke);
    const double late_us =
        (woke.tv_sec - next.tv_sec) * 1e6 + (woke.tv_nsec - next.tv_nsec) * 1e-3;
    // A late sample is either a wake-up the scheduler gave late (the previous cycle had ended
    // before this deadline) or a catch-up cycle (it had not: clock_nanosleep returned at once,
    // after a long cycle or after a late wake-up: one 30 ms late wake-up makes ~15 late
    // samples, as the loop keeps its absolute slots).
    const double done_late_us =
        (prev_done.tv_sec - next.tv_sec) * 1e6 + (prev_done.tv_nsec - next.tv_nsec) * 1e-3;
    if (late_us > 1e6 / params_.rate_hz) {
      if (done_late_us > 0.0) {
        late_catchups_.fetch_add(1, std::memory_order_relaxed);
      } else {
        late_wakeups_.fetch_add(1, std::memory_order_relaxed);
        max_wakeup_delay_us_ = std::max(max_wakeup_delay_us_, late_us);
      }
    }
    // what this cycle's own work costs: the thread's CPU time (without the time it was
    // preempted, or the host's: paravirtual steal accounting), whether it blocked, and how
    // long it waited for a CPU
    const double cpu_start_us = cpuNowUs();
    const long blocked_before = voluntarySwitches();
    const double queued_before_us = runQueueWaitUs(schedstat_fd);
    const size_t k = period_error_count_.load(std::memory_order_relaxed);
    period_error_us_[k % kWindow].store(late_us, std::memory_order_relaxed);
    period_error_count_.store(k + 1, std::memory_order_release);
    const ros::Time now = ros::Time::now();
    drainInbox();
    applyObstacles();
    applyMeasurement();
    applyReferences(now);
    onControl(now);
    publishSnapshot();
    timespec done;
    clock_gettime(CLOCK_MONOTONIC, &done);
    const double cycle_cpu_us = cpuNowUs() - cpu_start_us;
    cycle_cpu_us_[k % kWindow].store(cycle_cpu_us, std::memory_order_relaxed);
    prev_done = done;
    const double cycle_us =
        (done.tv_sec - woke.tv_sec) * 1e6 + (done.tv_nsec - woke.tv_nsec) * 1e-3;
    // The node is shutting down: a publish blocks while ros::shutdown holds roscpp's locks
    // (48 and 146 ms seen at bridge_faults' kill, the loop's only long cycles in those runs);
    // isShuttingDown is set when ros::shutdown starts, ros::ok only turns false at its end.
    if (!running_ || !ros::ok() || ros::isShuttingDown()) {
      shutdown_cycle_us_ = cycle_us;
      break;
    }
    if (cycle_us > max_cycle_us_.load(std::memory_order_relaxed)) {
      max_cycle_us_.store(cycle_us, std::memory_order_relaxed);
    }
    const double period_us = 1e6 / params_.rate_hz;
    if (cycle_us > period_us) {
      // Over the period (wall) = CPU time + waiting for a CPU (the guest's run queue) + time
      // blocked (a lock, I/O) + time the host did not run the vCPU. The node's own time is its
      // CPU time plus, when it blocked, what is left after the run-queue wait (that rest
      // includes any host pause during the cycle too: attributed to the node, the strict
      // side); without a block the rest is the host's. Own time over the period: the node's
      // overrun; else it was runnable and not run: preempted, or the VM paused.
      const bool blocked = voluntarySwitches() > blocked_before;
      const double queued_us = runQueueWaitUs(schedstat_fd) - queued_before_us;
      const double own_us =
          cycle_cpu_us + (blocked ? std::max(0.0, cycle_us - cycle_cpu_us - queued_us) : 0.0);
      if (own_us > period_us) {
        const uint64_t n = overruns_.fetch_add(1, std::memory_order_relaxed) + 1;
        if (blocked) ++blocked_overruns_;
        max_overrun_cpu_us_ = std::max(max_overrun_cpu_us_, cycle_cpu_us);
        ROS_WARN_THROTTLE(5.0, "safe_teleop_bridge: a control cycle took %.0f us: %.0f us of "
                          "CPU time, %.0f us blocked, %.0f us waiting for a CPU (period %.0f us; "
                          "%llu so far)", cycle_us, cycle_cpu_us, own_us - cycle_cpu_us,
                          queued_us, period_us, static_cast<unsigned long long>(n));
      } else {
        preempted_.fetch_add(1, std::memory_order_relaxed);
        if (blocked) ++blocked_short_;
      }
    }
    if (late_us > 50 * 1e6 / params_.rate_hz) {  // fell far behind (suspended): do not catch up
      clock_gettime(CLOCK_MONOTONIC, &next);
    }
  }
  if (schedstat_fd >= 0) close(schedstat_fd);
}

void ControlLoop::drainInbox() {
  std::unique_lock<std::mutex> lock(inbox_.mutex, std::try_to_lock);
  if (!lock.owns_lock()) {
    ++inbox_busy_;  // a writer holds it for a copy: its input is taken next cycle
    return;
  }
  if (inbox_.has_measurement) {
    q_meas_in_ = inbox_.q_measured;  // same size: no allocation
    meas_time_in_ = inbox_.measured_time;
    meas_stamp_in_ = inbox_.measured_stamp;
    inbox_.has_measurement = false;
    measurement_pending_ = true;
  }
  if (!inbox_.waiting_message.empty()) waiting_message_.swap(inbox_.waiting_message);
  inbox_.waiting_message.clear();
  references_.swap(inbox_.references);  // references_ was empty: the inbox gets its capacity
  for (auto& op : inbox_.obstacles) obstacles_.push_back(std::move(op));
  inbox_.obstacles.clear();
  if (inbox_.avoidance >= 0) avoidance_request_ = inbox_.avoidance;
  inbox_.avoidance = -1;
  requests_seen_ = inbox_.requests;
  recovery_seen_ = recovery_seen_ || inbox_.recovered;  // after the ops queued before it
  if (!inbox_.bad_input.empty()) {
    last_bad_input_.swap(inbox_.bad_input);
    last_bad_input_time_ = inbox_.bad_input_time;
    inbox_.bad_input.clear();
  }
}

// At most kOpsPerCycle operations per cycle (a burst of 50 objects is spread over a few
// cycles, each a pointer move or the removal of one object's parts); requests are acknowledged,
// and the start-up recovery counts as done, only once every operation queued before them is in.
void ControlLoop::applyObstacles() {
  for (size_t n = 0; n < kOpsPerCycle && !obstacles_.empty(); ++n) {
    ObstacleOp& op = obstacles_.front();
    if (op.kind == ObstacleOp::kClear) {
      controller_->clearObstacles();
      objects_.clear();
    } else {
      const std::string prefix = op.id + "#";
      auto held = objects_.find(op.id);
      if (held != objects_.end()) {
        for (size_t k = 0; k < held->second; ++k) controller_->removeObstacle(prefix + std::to_string(k));
        objects_.erase(held);
      }
      if (op.kind == ObstacleOp::kSet) {
        for (size_t k = 0; k < op.parts.size(); ++k) {
          controller_->setObstacle(prefix + std::to_string(k), std::move(op.parts[k]),
                                   op.d_safety_m);
        }
        objects_[op.id] = op.parts.size();
      }
    }
    obstacles_.pop_front();
  }
  if (avoidance_request_ >= 0) {
    controller_->setAvoidance(avoidance_request_ == 1);
    avoidance_request_ = -1;
  }
  if (obstacles_.empty()) {
    recovered_ = recovered_ || recovery_seen_;
    applied_.store(requests_seen_);
  }
}

// The node starts once every controlled joint has been seen (the spinner thread only hands
// over complete measurements, base from tf).
void ControlLoop::applyMeasurement() {
  if (!measurement_pending_ || !recovered_) return;  // a restarted node first gets its obstacles
  measurement_pending_ = false;
  q_meas_ = q_meas_in_;
  q_meas_time_ = meas_time_in_;
  q_meas_stamp_ = meas_stamp_in_;
  if (!started_) {
    q_ = q_open_ = q_meas_;
    started_ = true;
    ROS_INFO("safe_teleop_bridge: started from /joint_states (closed loop)");
  }
}

void ControlLoop::badInput(const std::string& what, const ros::Time& now) {
  ROS_WARN_THROTTLE(1.0, "safe_teleop_bridge: %s", what.c_str());
  last_bad_input_ = what;
  last_bad_input_time_ = now;
}

void ControlLoop::holdArm(int arm) {
  // An engaged arm holds its measured pose from the next step; a held arm keeps its hold.
  controller_->holdArm(arm == 0 ? "left" : "right");
  last_engaged_[arm] = false;
}

void ControlLoop::applyReferences(const ros::Time& now) {
  for (const ReferenceEvent& ev : references_) {
    const int arm = ev.arm;
    const char* name = arm == 0 ? "left" : "right";
    if (ev.hold) {
      holdArm(arm);
      continue;
    }
    if (ev.ref.engaged) {
      // An absurd jump from the last accepted reference (or, on engaging, from the hand).
      Eigen::Vector3d last;
      if (last_engaged_[arm]) {
        last = last_ref_[arm].translation();
      } else {
        last = controller_
                   ->linkPose(q_, arm == 0 ? params_.controller.left_ee_link
                                           : params_.controller.right_ee_link)
                   .translation();
      }
      const double jump = (ev.ref.T_world_ee.translation() - last).norm();
      if (started_ && jump > params_.max_reference_jump_m) {
        holdArm(arm);
        badInput(std::string(name) + " reference jumped by " + std::to_string(jump) +
                     " m: dropped",
                 now);
        continue;
      }
    }
    try {
      controller_->setReference(name, ev.ref);
    } catch (const std::exception& ex) {
      holdArm(arm);
      badInput(ex.what(), now);
      continue;
    }
    last_ref_[arm] = ev.ref.T_world_ee;
    last_engaged_[arm] = ev.ref.engaged;
    last_ref_time_[arm] = ev.received;
    stale_[arm] = false;
  }
  references_.clear();
}

void ControlLoop::onControl(const ros::Time& now) {
  if (!recovered_) {
    state_ = ControllerStatus::WAITING_FOR_STATE;
    state_message_ = "recovering the obstacle set (/safe_teleop/get_collision_objects)";
    return;
  }
  if (!started_) {
    state_ = (now - start_time_).toSec() > params_.joint_state_timeout_s
                 ? ControllerStatus::HALT_STALE_JOINT_STATE
                 : ControllerStatus::WAITING_FOR_STATE;
    state_message_ = waiting_message_;
    return;
  }
  if (!closedLoop(now)) {
    publishCommands(now);  // the hold point, zero velocity
    return;
  }
  bool stale_any = false;
  for (int arm = 0; arm < 2; ++arm) {
    if (last_engaged_[arm] && (now - last_ref_time_[arm]).toSec() > params_.command_timeout_s) {
      holdArm(arm);
      stale_[arm] = true;
      ROS_WARN("safe_teleop_bridge: %s reference stream stale: holding",
               arm == 0 ? "left" : "right");
    }
    stale_any = stale_any || stale_[arm];
  }
  const double dt = 1.0 / params_.rate_hz;
  last_ = controller_->step(q_, dt);
  result_pending_ = true;
  if (last_.status == "ok") {
    qdot_ = last_.qdot;
    q_cmd_ = last_.q_command;  // q + qdot * lead: the point the controller certified
    q_ += qdot_ * dt;
    q_open_ += qdot_ * dt;
    state_ = ControllerStatus::RUNNING;
    state_message_ = last_.message;  // empty, or which violated rows were relaxed
    if (last_.relaxed_rows > 0) {
      ROS_WARN_THROTTLE(1.0, "safe_teleop_bridge: %s", last_.message.c_str());
    }
    if (last_.dropped_pairs > 0) {
      ROS_WARN_THROTTLE(5.0, "safe_teleop_bridge: %d pairs closer than d_i left out of the QP "
                        "(max_pairs = %d keeps the closest)", last_.dropped_pairs,
                        params_.controller.max_pairs);
    }
  } else {
    qdot_.setZero();
    q_cmd_ = q_;  // hold where it is
    if (last_.status == "idle") {
      state_ = stale_any ? ControllerStatus::HALT_STALE_REFERENCE : ControllerStatus::IDLE;
      state_message_ = stale_any ? "reference stream stale: holding" : last_.message;
    } else if (last_.status == "bad_input") {
      state_ = ControllerStatus::HALT_BAD_INPUT;
      state_message_ = last_.message;
    } else {
      state_ = ControllerStatus::HALT_QP_FAILURE;
      state_message_ = last_.message;
      ROS_ERROR_THROTTLE(1.0, "safe_teleop_bridge: %s: zero velocity", last_.message.c_str());
    }
  }
  if (!last_bad_input_.empty() && (now - last_bad_input_time_).toSec() < 1.0 &&
      state_ != ControllerStatus::HALT_QP_FAILURE) {
    if (state_ != ControllerStatus::RUNNING) state_ = ControllerStatus::HALT_BAD_INPUT;
    state_message_ = "dropped: " + last_bad_input_;
  }
  // q_open_ forgets a mismatch over ~node/divergence_window_s (a leak toward the measurement):
  // a robot that follows late or slowly stays below max_tracking_error, one that does not
  // follow at all (blocked, pushed, stopped) reaches it.
  q_open_ += (q_meas_ - q_open_) * std::min(1.0, dt / params_.divergence_window_s);
  open_history_.emplace_back(now, q_open_);
  while (!open_history_.empty() && (now - open_history_.front().first).toSec() > 1.0) {
    open_history_.pop_front();
  }
  publishCommands(now);
}

// Integration-point policy (docs/controller.md, "Closed loop"). Two integrals of the
// commanded qdot: q_ (the QP's integration point) and q_open_ (never reset while running:
// where the commands say the robot should be). Each cycle, over the active dofs:
//  * |q_ - q_meas_| <= ~node/integration_tolerance: the step starts from q_ (the measurement
//    lags the command by the controllers' latency); beyond: it starts from q_meas_;
//  * |q_open_ - q_meas_| > ~node/max_tracking_error (an arm blocked, pushed, e-stopped, a
//    robot that does not follow): HALT_TRACKING_DIVERGED: it commands the measured pose at
//    the halt with zero velocity, and resumes (from the measured state) only once the robot
//    has been within integration_tolerance of that hold point for ~node/divergence_resume_s;
//  * no /joint_states for ~node/joint_state_stale_s: HALT_STALE_JOINT_STATE (holds the last
//    commanded point), resumes from the measured state when they come back.
// Returns true when the controller may step from q_.
bool ControlLoop::closedLoop(const ros::Time& now) {
  const double age = (now - q_meas_time_).toSec();
  tracking_error_ = 0.0;
  double start_error = 0.0;
  const std::vector<bool> active = controller_->activeMask();
  for (int i = 0; i < static_cast<int>(active.size()); ++i) {
    if (active[i]) start_error = std::max(start_error, std::abs(q_[i] - q_meas_[i]));
  }
  // Tracking error: the measurement against where the commands put the robot at the
  // measurement's stamp, allowing ~node/tracking_latency_s before it (transport, the
  // controllers): the smallest error over that window of q_open_'s history.
  tracking_error_ = std::numeric_limits<double>::infinity();
  for (const auto& h : open_history_) {
    if (h.first < q_meas_stamp_ - ros::Duration(params_.tracking_latency_s)) continue;
    if (h.first > q_meas_stamp_ && tracking_error_ < std::numeric_limits<double>::infinity()) {
      break;
    }
    double e = 0.0;
    for (int i = 0; i < static_cast<int>(active.size()); ++i) {
      if (active[i]) e = std::max(e, std::abs(h.second[i] - q_meas_[i]));
    }
    tracking_error_ = std::min(tracking_error_, e);
  }
  if (!std::isfinite(tracking_error_)) {  // no history yet (just started or resumed)
    tracking_error_ = 0.0;
    for (int i = 0; i < static_cast<int>(active.size()); ++i) {
      if (active[i]) tracking_error_ = std::max(tracking_error_, std::abs(q_open_[i] - q_meas_[i]));
    }
  }
  auto halt = [&](uint8_t state, const std::string& why) {
    if (state_ != state) ROS_ERROR("safe_teleop_bridge: %s", why.c_str());
    state_ = state;
    state_message_ = why;
    qdot_.setZero();
    q_ = q_open_ = q_cmd_ = q_hold_;  // joint_command and the trajectories carry the hold point
    open_history_.clear();
    controller_->resetMotion();
    return false;
  };
  if (age > params_.joint_state_stale_s) {
    if (!joint_state_stale_) q_hold_ = q_;  // hold the last commanded point
    joint_state_stale_ = true;
    return halt(ControllerStatus::HALT_STALE_JOINT_STATE,
                "no /joint_states for " + std::to_string(age) + " s: holding");
  }
  if (joint_state_stale_) {
    joint_state_stale_ = false;
    q_ = q_open_ = q_meas_;
    ROS_WARN("safe_teleop_bridge: /joint_states back: resuming from the measured state");
  }
  if (diverged_) {
    double off = 0.0;
    for (int i = 0; i < static_cast<int>(active.size()); ++i) {
      if (active[i]) off = std::max(off, std::abs(q_hold_[i] - q_meas_[i]));
    }
    if (off > params_.integration_tolerance) {
      in_tolerance_since_ = ros::Time();
    } else if (in_tolerance_since_.isZero()) {
      in_tolerance_since_ = now;
    }
    if (in_tolerance_since_.isZero() ||
        (now - in_tolerance_since_).toSec() < params_.divergence_resume_s) {
      return halt(ControllerStatus::HALT_TRACKING_DIVERGED,
                  "tracking diverged (" + std::to_string(off) +
                      " from the hold point): holding until back in tolerance");
    }
    diverged_ = false;
    q_ = q_open_ = q_meas_;
    ROS_WARN("safe_teleop_bridge: back in tolerance: resuming from the measured state");
    return true;
  }
  if (tracking_error_ > params_.max_tracking_error) {
    diverged_ = true;
    in_tolerance_since_ = ros::Time();
    q_hold_ = q_meas_;
    int worst = 0;
    for (int i = 0; i < static_cast<int>(active.size()); ++i) {
      if (active[i] &&
          std::abs(q_open_[i] - q_meas_[i]) > std::abs(q_open_[worst] - q_meas_[worst])) {
        worst = i;
      }
    }
    return halt(ControllerStatus::HALT_TRACKING_DIVERGED,
                "tracking diverged: |q_command - q_measured| = " +
                    std::to_string(tracking_error_) + " > max_tracking_error " +
                    std::to_string(params_.max_tracking_error) + " (worst: " +
                    joint_names_[worst] + ", commanded " + std::to_string(q_open_[worst]) +
                    ", measured " + std::to_string(q_meas_[worst]) + ")");
  }
  // Restart from a measurement once per new measurement (joint states come slower than the
  // loop: snapping to the same old one every cycle would stall the command).
  if (start_error > params_.integration_tolerance && q_meas_time_ != resync_meas_time_) {
    q_ = q_meas_;  // this step starts from the measurement
    resync_meas_time_ = q_meas_time_;
    ++resyncs_;
  }
  return true;
}

// Builds this cycle's messages and hands them to the publisher thread (Outbox): a try-lock and
// a semaphore post, so the loop never waits for roscpp's node-wide publish lock.
void ControlLoop::publishCommands(const ros::Time& now) {
  out_trajectories_.resize(groups_.size());
  for (size_t g = 0; g < groups_.size(); ++g) {
    trajectory_msgs::JointTrajectory& traj = out_trajectories_[g];
    traj.header.stamp = now;
    traj.joint_names = groups_[g].joints;
    traj.points.resize(1);
    trajectory_msgs::JointTrajectoryPoint& pt = traj.points[0];
    pt.positions.clear();
    pt.velocities.clear();
    for (int i : group_index_[g]) {
      pt.positions.push_back(q_cmd_[i]);
      pt.velocities.push_back(qdot_[i]);
    }
    pt.time_from_start = ros::Duration(params_.trajectory_lead_s);
  }
  if (params_.controller.use_base) {
    const double c = std::cos(q_[2]), s = std::sin(q_[2]);
    out_twist_ = geometry_msgs::Twist();
    out_twist_.linear.x = c * qdot_[0] + s * qdot_[1];
    out_twist_.linear.y = -s * qdot_[0] + c * qdot_[1];
    out_twist_.angular.z = qdot_[2];
  }
  out_joint_command_.header.stamp = now;
  out_joint_command_.name = joint_names_;
  out_joint_command_.position.assign(q_.data(), q_.data() + q_.size());
  out_joint_command_.velocity.assign(qdot_.data(), qdot_.data() + qdot_.size());
  if (!publishing_) {  // normal priority: the loop publishes itself
    for (size_t g = 0; g < groups_.size(); ++g) trajectory_pubs_[g].publish(out_trajectories_[g]);
    if (params_.controller.use_base) cmd_vel_pub_.publish(out_twist_);
    joint_command_pub_.publish(out_joint_command_);
    return;
  }
  std::unique_lock<std::mutex> lock(outbox_.mutex, std::try_to_lock);
  if (!lock.owns_lock()) {  // the publisher is taking the last one: this cycle's is skipped
    outbox_busy_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  outbox_.trajectories.swap(out_trajectories_);
  outbox_.has_twist = params_.controller.use_base;
  outbox_.twist = out_twist_;
  outbox_.joint_command.header = out_joint_command_.header;
  outbox_.joint_command.name.swap(out_joint_command_.name);
  outbox_.joint_command.position.swap(out_joint_command_.position);
  outbox_.joint_command.velocity.swap(out_joint_command_.velocity);
  outbox_.pending = true;
  lock.unlock();
  sem_post(&outbox_ready_);
}

void ControlLoop::publishSnapshot() {
  std::vector<st::Controller::CapsuleWorld> capsules;
  const bool capsules_now = started_ && want_capsules_.exchange(false);
  if (capsules_now) capsules = controller_->capsulesAt(q_);
  std::unique_lock<std::mutex> lock(snapshot_.mutex, std::try_to_lock);
  if (!lock.owns_lock()) {
    if (capsules_now) want_capsules_ = true;  // again next cycle
    return;
  }
  snapshot_.started = started_;
  snapshot_.state = state_;
  snapshot_.message = state_message_;
  if (result_pending_) {
    std::swap(snapshot_.last, last_);  // O(1); last_ is overwritten by the next step
    result_pending_ = false;
  }
  snapshot_.tracking_error = tracking_error_;
  snapshot_.measured_time = q_meas_time_;
  snapshot_.avoidance = controller_->avoidance();
  snapshot_.obstacle_count = static_cast<uint32_t>(objects_.size());
  snapshot_.inbox_busy = inbox_busy_;
  if (capsules_now) snapshot_.capsules.swap(capsules);
}

}  // namespace safe_teleop_bridge
