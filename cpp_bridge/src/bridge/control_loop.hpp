// The control loop of the live node: its own thread at ~node/rate_hz, the only thread that
// touches the controller. Inputs arrive through an Inbox, results leave through a Snapshot and
// the commands through an Outbox to its publisher thread; the loop only ever try-locks them (a
// busy mutex means: this cycle uses what it already has, the input waits one cycle), so no
// spinner thread (tf lookups, obstacle conversion, services, status, markers) nor roscpp's
// node-wide publish lock can delay or block it. Safety policy: docs/controller.md.
#pragma once

#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <safe_teleop_msgs/ControllerStatus.h>
#include <sensor_msgs/JointState.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <semaphore.h>

#include <array>
#include <atomic>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "obstacle_store.hpp"
#include "params.hpp"
#include "safe_teleop_core/controller.hpp"

namespace safe_teleop_bridge {

// A reference (or an order to hold) for one arm, already in the world frame.
struct ReferenceEvent {
  int arm = 0;                 // 0 left, 1 right
  bool hold = false;           // true: hold the arm (bad, unresolvable reference); ref unused
  safe_teleop::ArmReference ref;
  ros::Time received;          // receipt time (the stale-stream timeout counts from it)
};

// Spinner threads -> loop. Writers lock (for a copy or a move), the loop only try-locks.
struct Inbox {
  std::mutex mutex;
  bool has_measurement = false;
  Eigen::VectorXd q_measured;  // all dofs (base from tf), rad or m
  ros::Time measured_time;     // receipt time
  ros::Time measured_stamp;    // header stamp (receipt time when 0)
  std::string waiting_message;
  std::vector<ReferenceEvent> references;
  std::vector<ObstacleOp> obstacles;
  int avoidance = -1;          // -1 unchanged, 0 off, 1 on
  uint64_t requests = 0;       // service requests queued (acknowledged through applied_)
  std::string bad_input;       // the last bad input of a spinner thread (for the status)
  ros::Time bad_input_time;
  bool recovered = false;      // the obstacle recovery at start is done (its ops queued before)
};

// Loop -> status and markers: the loop try-locks once per cycle and swaps in what is new.
struct Snapshot {
  std::mutex mutex;
  bool started = false;
  uint8_t state = safe_teleop_msgs::ControllerStatus::WAITING_FOR_STATE;
  std::string message = "waiting for /joint_states";
  safe_teleop::StepResult last;
  double tracking_error = 0.0;
  ros::Time measured_time;
  bool avoidance = true;
  uint32_t obstacle_count = 0;  // objects the controller holds (not yet handed over: not counted)
  std::vector<safe_teleop::Controller::CapsuleWorld> capsules;  // when markers asked for them
  uint64_t inbox_busy = 0;      // cycles whose inbox try-lock failed
};

// Loop -> the command publisher thread: one cycle's messages (the newest wins). roscpp's
// Publisher::publish takes a node-wide lock (TopicManager) and serializes under it, so a status
// or marker publish on a spinner thread that gets preempted holding it would block the loop:
// with a real-time loop (~node/realtime_priority > 0: a normal thread holding the lock is
// priority inversion) the loop only try-locks this and posts a semaphore, and the publisher
// thread publishes. At normal priority the loop publishes itself (as all its threads share
// the CPU alike, a hand-over only adds a scheduling hop: docs/controller.md, "Real time").
struct Outbox {
  std::mutex mutex;
  bool pending = false;
  std::vector<trajectory_msgs::JointTrajectory> trajectories;
  bool has_twist = false;
  geometry_msgs::Twist twist;
  sensor_msgs::JointState joint_command;
};

class ControlLoop {
 public:
  ControlLoop(const NodeParams& params, std::unique_ptr<safe_teleop::Controller> controller,
              std::vector<TrajectoryGroup> groups, ros::NodeHandle& nh);
  ~ControlLoop();
  void start();
  void stop();

  Inbox& inbox() { return inbox_; }
  Snapshot& snapshot() { return snapshot_; }
  // Asks the loop to put the capsules at the current state into the snapshot (markers).
  void requestCapsules() { want_capsules_ = true; }
  // Blocks the caller (a service thread) until the loop has applied every request queued so
  // far, or timeout_s; false on timeout.
  bool waitApplied(uint64_t request, double timeout_s) const;
  // The control thread's wake-up lateness over the last kWindow cycles (us).
  void lateness(double& p50, double& p99, double& max) const;
  // Who made the loop late (docs/controller.md, "Real time"): counts since the start, the
  // control thread's CPU time per cycle over the last kWindow cycles (us).
  struct Timing {
    uint64_t cycles = 0;
    uint64_t overruns = 0;         // the node's own: CPU time + time blocked over the period
    uint64_t preempted = 0;        // over the period (wall), own time within: preempted/paused
    uint64_t late_wakeups = 0;     // > 1 period late, the cycle before had ended in time
    uint64_t catchups = 0;         // > 1 period late, the cycle before ended after the slot
    double cycle_cpu_p99_us = 0.0, cycle_cpu_max_us = 0.0;
    double cycle_wall_max_us = 0.0;  // since start, the shutdown cycle excluded
  };
  Timing timing() const;
  double rateHz() const { return params_.rate_hz; }
  const std::vector<std::string>& jointNames() const { return joint_names_; }
  static constexpr size_t kWindow = 2500;  // 5 s at 500 Hz

 private:
  void run();
  void drainInbox();
  void applyObstacles();
  void applyMeasurement();
  void applyReferences(const ros::Time& now);
  void onControl(const ros::Time& now);
  bool closedLoop(const ros::Time& now);
  void holdArm(int arm);
  void badInput(const std::string& what, const ros::Time& now);
  void publishCommands(const ros::Time& now);
  void publishSnapshot();
  void runPublisher();

  const NodeParams params_;
  std::unique_ptr<safe_teleop::Controller> controller_;
  const std::vector<TrajectoryGroup> groups_;
  std::vector<std::string> joint_names_;
  std::vector<std::vector<int>> group_index_;  // dof index of each group's joints
  std::vector<ros::Publisher> trajectory_pubs_;
  ros::Publisher cmd_vel_pub_, joint_command_pub_;

  Inbox inbox_;
  Snapshot snapshot_;
  std::atomic<bool> want_capsules_{false};
  std::atomic<uint64_t> applied_{0};
  std::unique_ptr<std::atomic<double>[]> period_error_us_;
  std::atomic<size_t> period_error_count_{0};
  std::unique_ptr<std::atomic<double>[]> cycle_cpu_us_;  // CPU time per cycle (us), same ring
  // written by the loop thread only, read by the status thread (relaxed: counters)
  std::atomic<uint64_t> overruns_{0};   // the node's own: CPU time + time blocked > period
  std::atomic<uint64_t> preempted_{0};  // over the period (wall), own time not: preempted/paused
  std::atomic<uint64_t> late_wakeups_{0}, late_catchups_{0};
  std::atomic<double> max_cycle_us_{0.0};  // longest cycle (wake-up to snapshot) so far (us)
  std::thread thread_;
  std::atomic<bool> running_{false};
  Outbox outbox_;
  sem_t outbox_ready_;           // posted by the loop after each handover
  std::thread publisher_;        // publishes what the loop handed over (bridge_pub)
  std::atomic<bool> publishing_{false};
  std::atomic<uint64_t> outbox_busy_{0};  // handovers skipped: the publisher held the outbox
  // the loop's messages of this cycle (swapped into the outbox: the buffers keep capacity)
  std::vector<trajectory_msgs::JointTrajectory> out_trajectories_;
  geometry_msgs::Twist out_twist_;
  sensor_msgs::JointState out_joint_command_;

  // --- loop-thread state (nothing else reads or writes it) ---
  // taken from the inbox each cycle (swapped, so the buffers keep their capacity)
  std::vector<ReferenceEvent> references_;
  std::deque<ObstacleOp> obstacles_;  // applied in order, at most kOpsPerCycle per cycle
  static constexpr size_t kOpsPerCycle = 8;
  int avoidance_request_ = -1;
  uint64_t requests_seen_ = 0;
  bool measurement_pending_ = false;
  Eigen::VectorXd q_meas_in_;
  ros::Time meas_time_in_, meas_stamp_in_;
  std::string waiting_message_ = "waiting for /joint_states with every controlled joint";
  uint64_t inbox_busy_ = 0;
  double shutdown_cycle_us_ = 0.0;  // the cycle that saw the shutdown (not counted)
  // samples later than one period: wake-ups given late by the scheduler (the previous cycle
  // had ended before the deadline), or catch-up cycles (after a long cycle or a late wake-up)
  double max_wakeup_delay_us_ = 0.0;  // the latest of the scheduler's late wake-ups (us)
  double max_overrun_cpu_us_ = 0.0;   // CPU time of the node's longest own overrun (us)
  uint64_t blocked_overruns_ = 0;     // of overruns_: the cycle blocked (lock, I/O)
  uint64_t blocked_short_ = 0;        // of preempted_: blocked, but own time within the period
  bool recovered_ = false;  // nothing moves before the obstacle set is recovered (restart)
  bool recovery_seen_ = false;  // the recovery is done; recovered_ once its ops are applied

  std::map<std::string, size_t> objects_;  // object id -> parts "<id>#k" the controller holds
  Eigen::VectorXd q_, qdot_;
  Eigen::VectorXd q_cmd_;   // the published trajectory point (certified), size dof
  Eigen::VectorXd q_meas_;  // measured state (/joint_states, base from tf), size dof
  Eigen::VectorXd q_hold_;  // the point held while halted (divergence, stale joint states)
  Eigen::VectorXd q_open_;  // the commands integrated without resets (divergence check)
  ros::Time q_meas_time_, resync_meas_time_;
  ros::Time q_meas_stamp_;  // header stamp of the last measurement (receipt time when 0)
  std::deque<std::pair<ros::Time, Eigen::VectorXd>> open_history_;  // (time, q_open_), 1 s
  double tracking_error_ = 0.0;
  bool diverged_ = false, joint_state_stale_ = false;
  ros::Time in_tolerance_since_;
  uint64_t resyncs_ = 0;
  bool started_ = false;
  ros::Time start_time_;
  Eigen::Isometry3d last_ref_[2] = {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  bool last_engaged_[2] = {false, false};
  bool stale_[2] = {false, false};
  ros::Time last_ref_time_[2];
  safe_teleop::StepResult last_;
  bool result_pending_ = false;  // last_ is newer than the snapshot's
  uint8_t state_ = safe_teleop_msgs::ControllerStatus::WAITING_FOR_STATE;
  std::string state_message_ = "waiting for /joint_states";
  std::string last_bad_input_;
  ros::Time last_bad_input_time_;
};

}  // namespace safe_teleop_bridge
