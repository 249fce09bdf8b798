// The live node's parameters: one struct, read from the parameter server and validated once at
// start (loadNodeParams), never re-read. Units and defaults: config/bridge.yaml (~controller,
// ~node), config/robot.yaml (the robot profile: /safe_teleop/robot, or ~robot to override).
#pragma once

#include <ros/node_handle.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "safe_teleop_core/controller.hpp"

namespace safe_teleop_bridge {

// One JointTrajectory controller the node commands: its name, topic and joints (in order).
struct TrajectoryGroup {
  std::string name;
  std::string topic;
  std::vector<std::string> joints;
};

struct NodeParams {
  // ~controller/*: the controller core's own parameters, the same struct the pybind module
  // (safe_teleop_core.ControllerParams) and safe_teleop.controller.load_params fill from the
  // same file. command_horizon_s is set from trajectory_lead_s (what is commanded is certified).
  safe_teleop::ControllerParams controller;
  std::string urdf;                                        // from ~robot_description_param
  std::vector<safe_teleop::CapsuleSpec> capsules;          // ~capsules (config/capsules.yaml)
  std::vector<std::pair<std::string, std::string>> pairs;  // ~collision_pairs, expanded

  // ~node/*
  double rate_hz = 500.0;               // control rate (Hz), (0, 5000]
  double status_rate_hz = 50.0;         // ControllerStatus rate (Hz)
  double marker_rate_hz = 10.0;         // MarkerArray rate (Hz)
  int realtime_priority = 0;            // > 0: SCHED_FIFO priority of the control thread
  double command_timeout_s = 0.25;      // an engaged reference older than this holds the arm (s)
  double joint_state_timeout_s = 1.0;   // before start: HALT_STALE_JOINT_STATE after this (s)
  double joint_state_stale_s = 0.5;     // after start: no /joint_states this long -> hold (s)
  double integration_tolerance = 0.2;   // step from the command within this, else measured (rad|m)
  double max_tracking_error = 0.5;      // beyond: HALT_TRACKING_DIVERGED (rad|m)
  double divergence_resume_s = 0.25;    // back in tolerance this long -> resume (s)
  double tracking_latency_s = 0.2;      // window of commands before a measurement's stamp (s)
  double divergence_window_s = 2.0;     // leak time of the open-loop integral (s)
  double max_reference_jump_m = 0.25;   // a reference this far from the last one is dropped (m)
  double trajectory_lead_s = 0.1;       // time_from_start of the commanded point (s), (0, 1]
  std::string world_frame = "world";    // ~node/world_frame, else /safe_teleop/world_frame
  std::map<std::string, double> obstacle_d_safety{{"support_surface", 0.01}};  // id -> d_s (m)

  // robot profile (~robot/*, else /safe_teleop/robot/*; defaults: TIAGo++)
  std::string base_frame = "base_footprint";           // tf frame of the mobile base
  std::map<std::string, std::vector<std::string>> controllers;           // always commanded
  std::map<std::string, std::vector<std::string>> optional_controllers;  // when their joints move
  std::string command_topic = "/{controller}/command";  // JointTrajectory topic pattern
  std::string base_command_topic = "/mobile_base_controller/cmd_vel";  // Twist (use_base)
};

// Reads and validates everything; throws std::invalid_argument with the parameter's name and
// what is wrong (missing URDF, malformed capsules, an unknown or mistyped key, a bad range).
NodeParams loadNodeParams(ros::NodeHandle& nh, ros::NodeHandle& pnh);

// The trajectory groups the node publishes, checked against the controller's dofs: every joint
// of a group is a dof of the controller, no joint is in two groups, every dof that moves in the
// QP (except the 3 base dofs) is in a group; an optional controller is commanded when all its
// joints move (e.g. the head with use_head). Throws std::invalid_argument naming the culprit.
std::vector<TrajectoryGroup> resolveTrajectoryGroups(const NodeParams& params,
                                                     const std::vector<std::string>& dof_names,
                                                     const std::vector<bool>& active);

}  // namespace safe_teleop_bridge
