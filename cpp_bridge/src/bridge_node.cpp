// safe_teleop_bridge: the roscpp shell around the whole-body controller core.
//
// Subscribes  /joint_states (sensor_msgs/JointState: the measured state, every message),
//             /safe_teleop/{left,right}/reference (safe_teleop_msgs/CartesianReference),
//             /collision_object (moveit_msgs/CollisionObject: ADD, REMOVE, APPEND, MOVE; meshes
//             and box/sphere/cylinder/cone primitives; any frame, transformed with tf2).
// Publishes   /arm_{left,right}_controller/command, /torso_controller/command,
//             /head_controller/command (use_head) (trajectory_msgs/JointTrajectory),
//             /mobile_base_controller/cmd_vel (geometry_msgs/Twist, base frame; use_base),
//             /safe_teleop/joint_command (sensor_msgs/JointState: q and qdot, all dofs),
//             /safe_teleop/controller_status (safe_teleop_msgs/ControllerStatus, ~status_rate_hz),
//             /safe_teleop/bridge_markers (visualization_msgs/MarkerArray, ~marker_rate_hz).
// Services    /safe_teleop/set_avoidance (std_srvs/SetBool),
//             /safe_teleop/clear_obstacles (std_srvs/Trigger).
// Parameters  ~controller/* and ~node/* (config/bridge.yaml), ~capsules (config/capsules.yaml),
//             ~collision_pairs/{pairs,exclude} (config/collision_pairs.yaml), URDF from
//             ~robot_description_param (default /robot_description). bridge.launch loads them all.
//
// After the first complete /joint_states the node runs closed loop at ~node/rate_hz: each cycle
// it starts from its integration point or the measured state (closedLoop(): watchdog,
// divergence halt). Stale references, a released clutch, NaN or absurd jumps hold the arm (zero
// task velocity); a QP failure commands zero velocity. Bad input is logged and dropped; the
// obstacle set is kept.
#include <ros/ros.h>

#include <geometry_msgs/Twist.h>
#include <moveit_msgs/CollisionObject.h>
#include <safe_teleop_msgs/CartesianReference.h>
#include <safe_teleop_msgs/ControllerStatus.h>
#include <safe_teleop_msgs/GetCollisionObjects.h>
#include <sensor_msgs/JointState.h>
#include <shape_msgs/Mesh.h>
#include <shape_msgs/SolidPrimitive.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_listener.h>
#include <trajectory_msgs/JointTrajectory.h>
#include <visualization_msgs/MarkerArray.h>
#include <xmlrpcpp/XmlRpcException.h>

#include <pthread.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <set>
#include <string>
#include <vector>

#include "safe_teleop_core/controller.hpp"

namespace st = safe_teleop;
using safe_teleop_msgs::ControllerStatus;

namespace {

// --- parameter helpers -------------------------------------------------------------------

double xmlDouble(XmlRpc::XmlRpcValue& v) {
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) return static_cast<double>(v);
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) return static_cast<int>(v);
  throw std::invalid_argument("expected a number");
}

Eigen::Vector3d xmlVector3(XmlRpc::XmlRpcValue& v) {
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray || v.size() != 3) {
    throw std::invalid_argument("expected a list of 3 numbers");
  }
  return Eigen::Vector3d(xmlDouble(v[0]), xmlDouble(v[1]), xmlDouble(v[2]));
}

st::ControllerParams loadParams(ros::NodeHandle& pnh) {
  st::ControllerParams p = st::ControllerParams::tiagoDefaults();
  ros::NodeHandle c(pnh, "controller");
  c.param("use_base", p.use_base, p.use_base);
  c.param("use_head", p.use_head, p.use_head);
  c.param("left_ee_link", p.left_ee_link, p.left_ee_link);
  c.param("right_ee_link", p.right_ee_link, p.right_ee_link);
  c.param("weight_left", p.weight_left, p.weight_left);
  c.param("weight_right", p.weight_right, p.weight_right);
  c.param("orientation_weight", p.orientation_weight, p.orientation_weight);
  c.param("gain_position", p.gain_position, p.gain_position);
  c.param("gain_orientation", p.gain_orientation, p.gain_orientation);
  c.param("max_position_error_m", p.max_position_error_m, p.max_position_error_m);
  c.param("max_orientation_error_rad", p.max_orientation_error_rad, p.max_orientation_error_rad);
  c.param("damping_level1", p.damping_level1, p.damping_level1);
  c.param("hold_weight_scale", p.hold_weight_scale, p.hold_weight_scale);
  c.param("posture_gain", p.posture_gain, p.posture_gain);
  c.param("posture_weight", p.posture_weight, p.posture_weight);
  c.param("posture_weight_base", p.posture_weight_base, p.posture_weight_base);
  c.param("damping_level2", p.damping_level2, p.damping_level2);
  c.param("velocity_scale", p.velocity_scale, p.velocity_scale);
  c.param("position_margin", p.position_margin, p.position_margin);
  c.param("base_linear_velocity_max", p.base_linear_velocity_max, p.base_linear_velocity_max);
  c.param("base_angular_velocity_max", p.base_angular_velocity_max, p.base_angular_velocity_max);
  c.param("avoidance", p.avoidance, p.avoidance);
  c.param("d_influence_m", p.d_influence_m, p.d_influence_m);
  c.param("d_safety_m", p.d_safety_m, p.d_safety_m);
  c.param("epsilon", p.epsilon, p.epsilon);
  c.param("max_pairs", p.max_pairs, p.max_pairs);
  c.param("max_separation_velocity_mps", p.max_separation_velocity_mps,
          p.max_separation_velocity_mps);
  c.param("violation_weight", p.violation_weight, p.violation_weight);
  c.param("max_recovery_depth_m", p.max_recovery_depth_m, p.max_recovery_depth_m);
  c.param("command_check_tolerance_m", p.command_check_tolerance_m, p.command_check_tolerance_m);
  c.param("max_joint_acceleration", p.max_joint_acceleration, p.max_joint_acceleration);
  c.param("max_feedforward_linear_mps", p.max_feedforward_linear_mps, p.max_feedforward_linear_mps);
  c.param("max_feedforward_angular_radps", p.max_feedforward_angular_radps,
          p.max_feedforward_angular_radps);
  std::map<std::string, double> nominal;
  if (c.getParam("q_nominal", nominal)) p.q_nominal = nominal;
  p.validate();
  return p;
}

std::vector<st::CapsuleSpec> loadCapsules(ros::NodeHandle& pnh) {
  XmlRpc::XmlRpcValue list;
  if (!pnh.getParam("capsules", list) || list.getType() != XmlRpc::XmlRpcValue::TypeArray) {
    throw std::invalid_argument(
        "~capsules is not set: load config/capsules.yaml into the node's namespace "
        "(roslaunch safe_teleop bridge.launch does)");
  }
  std::vector<st::CapsuleSpec> caps;
  for (int i = 0; i < list.size(); ++i) {
    XmlRpc::XmlRpcValue& e = list[i];
    st::CapsuleSpec c;
    try {
      c.name = static_cast<std::string>(e["name"]);
      c.link = static_cast<std::string>(e["link"]);
      c.p0 = xmlVector3(e["p0"]);
      c.p1 = xmlVector3(e["p1"]);
      c.radius = xmlDouble(e["radius"]);
    } catch (const std::exception& ex) {
      throw std::invalid_argument("~capsules[" + std::to_string(i) + "] is malformed: " + ex.what());
    } catch (const XmlRpc::XmlRpcException& ex) {
      throw std::invalid_argument("~capsules[" + std::to_string(i) + "] is malformed: " +
                                  ex.getMessage());
    }
    caps.push_back(c);
  }
  return caps;
}

std::vector<std::pair<std::string, std::string>> loadPatternPairs(ros::NodeHandle& pnh,
                                                                  const std::string& key) {
  std::vector<std::pair<std::string, std::string>> out;
  XmlRpc::XmlRpcValue list;
  if (!pnh.getParam("collision_pairs/" + key, list)) return out;
  if (list.getType() != XmlRpc::XmlRpcValue::TypeArray) {
    throw std::invalid_argument("~collision_pairs/" + key + " must be a list");
  }
  for (int i = 0; i < list.size(); ++i) {
    if (list[i].getType() != XmlRpc::XmlRpcValue::TypeArray || list[i].size() != 2) {
      throw std::invalid_argument("~collision_pairs/" + key + "[" + std::to_string(i) +
                                  "] must be [pattern A, pattern B]");
    }
    out.emplace_back(static_cast<std::string>(list[i][0]), static_cast<std::string>(list[i][1]));
  }
  return out;
}

// --- geometry helpers --------------------------------------------------------------------

Eigen::Isometry3d toIsometry(const geometry_msgs::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << p.position.x, p.position.y, p.position.z;
  Eigen::Quaterniond q(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
  T.linear() = q.normalized().toRotationMatrix();
  return T;
}

bool poseValid(const geometry_msgs::Pose& p, bool allow_zero_quaternion) {
  const double v[7] = {p.position.x, p.position.y, p.position.z, p.orientation.x,
                       p.orientation.y, p.orientation.z, p.orientation.w};
  for (double x : v) {
    if (!std::isfinite(x)) return false;
  }
  const double n = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
  if (n < 1e-9) return allow_zero_quaternion;
  return std::abs(n - 1.0) < 1e-3;
}

Eigen::Isometry3d toIsometry(const geometry_msgs::Transform& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << t.translation.x, t.translation.y, t.translation.z;
  T.linear() = Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return T;
}

// A convex shape in its own frame: vertices and triangles.
struct LocalShape {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

// Circumscribed polytopes of the primitives (they contain the true shape).
LocalShape primitiveShape(const shape_msgs::SolidPrimitive& prim) {
  LocalShape s;
  auto dim = [&](size_t i) {
    if (prim.dimensions.size() <= i || !std::isfinite(prim.dimensions[i]) ||
        prim.dimensions[i] <= 0) {
      throw std::invalid_argument("primitive dimensions missing, non-finite or not positive");
    }
    return prim.dimensions[i];
  };
  const int k = 16;
  const double grow = 1.0 / std::cos(M_PI / k);  // polygon around the circle
  if (prim.type == shape_msgs::SolidPrimitive::BOX) {
    const Eigen::Vector3d h(dim(0) / 2, dim(1) / 2, dim(2) / 2);
    for (int x : {-1, 1})
      for (int y : {-1, 1})
        for (int z : {-1, 1}) s.vertices.emplace_back(x * h.x(), y * h.y(), z * h.z());
    s.triangles = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                   {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  } else if (prim.type == shape_msgs::SolidPrimitive::CYLINDER ||
             prim.type == shape_msgs::SolidPrimitive::CONE) {
    const double height = dim(0), radius = dim(1) * grow;
    const bool cone = prim.type == shape_msgs::SolidPrimitive::CONE;
    for (int i = 0; i < k; ++i) {
      const double a = 2 * M_PI * i / k;
      s.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -height / 2);
    }
    const int bottom = k;
    s.vertices.emplace_back(0, 0, -height / 2);
    if (cone) {
      s.vertices.emplace_back(0, 0, height / 2);
      for (int i = 0; i < k; ++i) {
        s.triangles.emplace_back(i, (i + 1) % k, bottom + 1);
        s.triangles.emplace_back((i + 1) % k, i, bottom);
      }
    } else {
      for (int i = 0; i < k; ++i) {
        s.vertices.emplace_back(radius * std::cos(2 * M_PI * i / k),
                                radius * std::sin(2 * M_PI * i / k), height / 2);
      }
      const int top = static_cast<int>(s.vertices.size());
      s.vertices.emplace_back(0, 0, height / 2);
      for (int i = 0; i < k; ++i) {
        const int j = (i + 1) % k;
        s.triangles.emplace_back(i, j, bottom + 1 + j);
        s.triangles.emplace_back(i, bottom + 1 + j, bottom + 1 + i);
        s.triangles.emplace_back(j, i, bottom);
        s.triangles.emplace_back(bottom + 1 + i, bottom + 1 + j, top);
      }
    }
  } else if (prim.type == shape_msgs::SolidPrimitive::SPHERE) {
    // Octahedron-based polytope, subdivided once, scaled so its faces lie outside the sphere.
    const double r = dim(0);
    std::vector<Eigen::Vector3d> v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                      {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    std::vector<Eigen::Vector3i> f = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                      {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    for (int level = 0; level < 2; ++level) {
      std::vector<Eigen::Vector3i> nf;
      std::map<std::pair<int, int>, int> mid;
      auto midpoint = [&](int a, int b) {
        const auto key = std::make_pair(std::min(a, b), std::max(a, b));
        auto it = mid.find(key);
        if (it != mid.end()) return it->second;
        v.push_back((v[a] + v[b]).normalized());
        mid[key] = static_cast<int>(v.size()) - 1;
        return mid[key];
      };
      for (const auto& t : f) {
        const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
        nf.emplace_back(t[0], ab, ca);
        nf.emplace_back(t[1], bc, ab);
        nf.emplace_back(t[2], ca, bc);
        nf.emplace_back(ab, bc, ca);
      }
      f = nf;
    }
    double inradius = 1.0;
    for (const auto& t : f) {
      const Eigen::Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized();
      inradius = std::min(inradius, std::abs(n.dot(v[t[0]])));
    }
    for (auto& p : v) p *= r / inradius;
    s.vertices = v;
    s.triangles = f;
  } else {
    throw std::invalid_argument("unsupported primitive type " + std::to_string(prim.type));
  }
  return s;
}

LocalShape meshShape(const shape_msgs::Mesh& mesh) {
  LocalShape s;
  for (const auto& p : mesh.vertices) s.vertices.emplace_back(p.x, p.y, p.z);
  for (const auto& t : mesh.triangles) {
    s.triangles.emplace_back(static_cast<int>(t.vertex_indices[0]),
                             static_cast<int>(t.vertex_indices[1]),
                             static_cast<int>(t.vertex_indices[2]));
  }
  return s;
}

// An obstacle object: its shapes in the object frame, their poses, and where it is.
struct HeldObject {
  std::string frame_id;
  ros::Time stamp;           // the message's stamp: tf is looked up there (latest as fallback)
  geometry_msgs::Pose pose;  // object pose in frame_id (identity when the message gave none)
  std::vector<LocalShape> shapes;
  std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>> shape_poses;
  moveit_msgs::CollisionObject message;  // the ADD (+ APPEND, MOVE) as held
};

}  // namespace

class BridgeNode {
 public:
  BridgeNode() : pnh_("~"), tf_listener_(tf_buffer_) {}
  ~BridgeNode() {
    running_ = false;
    if (control_thread_.joinable()) control_thread_.join();
  }

  bool init() {
    try {
      params_ = loadParams(pnh_);
      // What is published is what was certified: the controller writes its rows over the
      // trajectory lead and checks the point q + qdot * lead (docs/controller.md).
      double lead = 0.1;
      pnh_.param("node/trajectory_lead_s", lead, lead);
      if (!(lead > 0 && lead <= 1.0)) throw std::invalid_argument("~node/trajectory_lead_s must be in (0, 1] s");
      params_.command_horizon_s = lead;
      std::string description_param;
      pnh_.param<std::string>("robot_description_param", description_param, "/robot_description");
      std::string urdf;
      if (!nh_.getParam(description_param, urdf)) {
        ROS_FATAL("safe_teleop_bridge: no URDF on %s", description_param.c_str());
        return false;
      }
      const auto caps = loadCapsules(pnh_);
      const auto pairs = st::expandPairPatterns(caps, loadPatternPairs(pnh_, "pairs"),
                                                loadPatternPairs(pnh_, "exclude"));
      controller_.reset(new st::Controller(urdf, params_, caps, pairs));
      ROS_INFO("safe_teleop_bridge: %d dofs, %zu capsules, %zu self-collision pairs",
               controller_->dof(), caps.size(), pairs.size());
    } catch (const std::exception& ex) {
      ROS_FATAL("safe_teleop_bridge: bad configuration: %s", ex.what());
      return false;
    }
    ros::NodeHandle n(pnh_, "node");
    n.param("rate_hz", rate_hz_, 500.0);
    n.param("status_rate_hz", status_rate_hz_, 50.0);
    n.param("marker_rate_hz", marker_rate_hz_, 10.0);
    n.param("command_timeout_s", command_timeout_s_, 0.25);
    n.param("joint_state_timeout_s", joint_state_timeout_s_, 1.0);
    n.param("max_reference_jump_m", max_reference_jump_m_, 0.25);
    n.param("trajectory_lead_s", trajectory_lead_s_, 0.1);
    n.param("joint_state_stale_s", joint_state_stale_s_, 0.5);
    n.param("integration_tolerance", integration_tolerance_, 0.2);
    n.param("max_tracking_error", max_tracking_error_, 0.5);
    n.param("divergence_resume_s", divergence_resume_s_, 0.25);
    n.param("tracking_latency_s", tracking_latency_s_, 0.2);
    n.param("divergence_window_s", divergence_window_s_, 2.0);
    if (!(divergence_window_s_ > 0)) {
      ROS_FATAL("safe_teleop_bridge: ~node/divergence_window_s must be > 0");
      return false;
    }
    if (!(joint_state_stale_s_ > 0 && integration_tolerance_ > 0 &&
          max_tracking_error_ > integration_tolerance_ && divergence_resume_s_ >= 0)) {
      ROS_FATAL("safe_teleop_bridge: need joint_state_stale_s > 0, integration_tolerance > 0, "
                "max_tracking_error > integration_tolerance, divergence_resume_s >= 0");
      return false;
    }
    std::string global_world;
    nh_.param<std::string>("/safe_teleop/world_frame", global_world, "world");
    n.param<std::string>("world_frame", world_frame_, global_world);
    // Per-object safety distances (object id -> m); every other object: controller/d_safety_m.
    obstacle_d_safety_ = {{"support_surface", 0.01}};
    if (n.hasParam("obstacle_d_safety_m")) {
      std::map<std::string, double> own;
      if (!n.getParam("obstacle_d_safety_m", own)) {
        ROS_FATAL("safe_teleop_bridge: ~node/obstacle_d_safety_m must map object ids to metres");
        return false;
      }
      obstacle_d_safety_ = own;
    }
    for (const auto& kv : obstacle_d_safety_) {
      if (!(std::isfinite(kv.second) && kv.second >= 0 && kv.second < params_.d_influence_m)) {
        ROS_FATAL("safe_teleop_bridge: ~node/obstacle_d_safety_m[%s] = %g is not in "
                  "[0, d_influence_m)", kv.first.c_str(), kv.second);
        return false;
      }
    }
    if (!(rate_hz_ > 0 && rate_hz_ <= 5000 && status_rate_hz_ > 0 && marker_rate_hz_ > 0 &&
          command_timeout_s_ > 0 && max_reference_jump_m_ > 0 && trajectory_lead_s_ > 0)) {
      ROS_FATAL("safe_teleop_bridge: ~node rates, timeouts and jumps must be > 0");
      return false;
    }
    q_ = Eigen::VectorXd::Zero(controller_->dof());
    qdot_ = Eigen::VectorXd::Zero(controller_->dof());
    q_cmd_ = q_;
    q_meas_ = q_;
    q_hold_ = q_;
    q_open_ = q_;
    const auto names = controller_->jointNames();
    for (int i = 0; i < static_cast<int>(names.size()); ++i) dof_index_[names[i]] = i;
    groups_ = {{"arm_left_controller", {}}, {"arm_right_controller", {}},
               {"torso_controller", {"torso_lift_joint"}}};
    for (int i = 1; i <= 7; ++i) {
      groups_[0].second.push_back("arm_left_" + std::to_string(i) + "_joint");
      groups_[1].second.push_back("arm_right_" + std::to_string(i) + "_joint");
    }
    if (params_.use_head) groups_.push_back({"head_controller", {"head_1_joint", "head_2_joint"}});
    for (const auto& g : groups_) {
      for (const auto& j : g.second) {
        if (!dof_index_.count(j)) {
          ROS_FATAL("safe_teleop_bridge: joint %s of %s is not controlled", j.c_str(),
                    g.first.c_str());
          return false;
        }
      }
      trajectory_pubs_.push_back(nh_.advertise<trajectory_msgs::JointTrajectory>(
          "/" + g.first + "/command", 1));
    }
    cmd_vel_pub_ = nh_.advertise<geometry_msgs::Twist>("/mobile_base_controller/cmd_vel", 1);
    joint_command_pub_ = nh_.advertise<sensor_msgs::JointState>("/safe_teleop/joint_command", 1);
    status_pub_ = nh_.advertise<ControllerStatus>("/safe_teleop/controller_status", 1);
    marker_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("/safe_teleop/bridge_markers", 1);
    joint_sub_ = nh_.subscribe("/joint_states", 10, &BridgeNode::onJointState, this);
    using RefCallback = boost::function<void(const safe_teleop_msgs::CartesianReference::ConstPtr&)>;
    for (int arm = 0; arm < 2; ++arm) {
      const RefCallback cb = [this, arm](const safe_teleop_msgs::CartesianReference::ConstPtr& m) {
        onReference(m, arm);
      };
      ref_subs_[arm] = nh_.subscribe<safe_teleop_msgs::CartesianReference>(
          arm == 0 ? "/safe_teleop/left/reference" : "/safe_teleop/right/reference", 10, cb);
    }
    object_sub_ = nh_.subscribe("/collision_object", 50, &BridgeNode::onCollisionObject, this);
    avoidance_srv_ = nh_.advertiseService("/safe_teleop/set_avoidance", &BridgeNode::onSetAvoidance, this);
    clear_srv_ = nh_.advertiseService("/safe_teleop/clear_obstacles", &BridgeNode::onClearObstacles, this);
    start_time_ = ros::Time::now();
    n.param("realtime_priority", realtime_priority_, 0);
    running_ = true;
    control_thread_ = std::thread(&BridgeNode::controlLoop, this);
    status_timer_ = nh_.createTimer(ros::Duration(1.0 / status_rate_hz_), &BridgeNode::onStatus, this);
    marker_timer_ = nh_.createTimer(ros::Duration(1.0 / marker_rate_hz_), &BridgeNode::onMarkers, this);
    recover_timer_ = nh_.createTimer(ros::Duration(0.5), &BridgeNode::recoverObstacles, this, true);
    return true;
  }

 private:
  // --- inputs ----------------------------------------------------------------------------
  // Every /joint_states message updates the measured state q_meas_ (closed loop). The node
  // starts once every controlled joint has been seen (and, for the base, tf world ->
  // base_footprint: every cycle with use_base, once at the start with a fixed base).
  void onJointState(const sensor_msgs::JointState::ConstPtr& msg) {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    if (msg->name.size() != msg->position.size()) {
      badInput("joint_states: name and position sizes differ");
      return;
    }
    for (size_t i = 0; i < msg->name.size(); ++i) {
      if (dof_index_.count(msg->name[i]) && !std::isfinite(msg->position[i])) {
        badInput("joint_states: " + msg->name[i] + " is not finite");
        return;
      }
    }
    for (size_t i = 0; i < msg->name.size(); ++i) {
      auto it = dof_index_.find(msg->name[i]);
      if (it == dof_index_.end()) continue;
      q_meas_[it->second] = msg->position[i];
      seen_.insert(it->first);
    }
    if (seen_.size() + 3 < dof_index_.size()) return;  // wait for every controlled joint
    if (params_.use_base || !started_) {
      try {
        const auto tf = tf_buffer_.lookupTransform(world_frame_, "base_footprint", ros::Time(0),
                                                   ros::Duration(started_ ? 0.0 : 0.05));
        const Eigen::Isometry3d T = toIsometry(tf.transform);
        q_meas_[0] = T.translation().x();
        q_meas_[1] = T.translation().y();
        q_meas_[2] = std::atan2(T.linear()(1, 0), T.linear()(0, 0));
      } catch (const tf2::TransformException& ex) {
        if (!started_) {
          waiting_message_ = "no tf " + world_frame_ + " -> base_footprint: " + ex.what();
          ROS_WARN_THROTTLE(2.0, "safe_teleop_bridge: %s", waiting_message_.c_str());
          return;
        }
        // use_base: keep the last base pose; the joint_state age still counts the arms.
      }
    }
    q_meas_time_ = ros::Time::now();
    q_meas_stamp_ = msg->header.stamp.isZero() ? q_meas_time_ : msg->header.stamp;
    if (!started_) {
      q_ = q_open_ = q_meas_;
      started_ = true;
      ROS_INFO("safe_teleop_bridge: started from /joint_states (closed loop)");
    }
  }

  void onReference(const safe_teleop_msgs::CartesianReference::ConstPtr& msg, int arm) {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    const char* name = arm == 0 ? "left" : "right";
    if (!msg->arm.empty() && msg->arm != name) {
      badInput(std::string(name) + " reference says arm '" + msg->arm + "'");
      return;
    }
    const auto& tw = msg->feedforward;
    const double ff[6] = {tw.linear.x, tw.linear.y, tw.linear.z,
                          tw.angular.x, tw.angular.y, tw.angular.z};
    bool finite = poseValid(msg->pose, false);
    for (double v : ff) finite = finite && std::isfinite(v);
    if (!finite) {
      holdArm(arm);
      badInput(std::string(name) + " reference is not finite or its quaternion is not unit");
      return;
    }
    Eigen::Isometry3d T = toIsometry(msg->pose);
    Eigen::Matrix<double, 6, 1> twist;
    twist << ff[0], ff[1], ff[2], ff[3], ff[4], ff[5];
    if (!msg->header.frame_id.empty() && msg->header.frame_id != world_frame_) {
      try {
        const Eigen::Isometry3d Tw = worldFrom(msg->header.frame_id, msg->header.stamp);
        T = Tw * T;
        twist.head<3>() = Tw.linear() * twist.head<3>();
        twist.tail<3>() = Tw.linear() * twist.tail<3>();
      } catch (const std::exception& ex) {
        holdArm(arm);
        badInput(std::string(name) + " reference frame: " + ex.what());
        return;
      }
    }
    if (msg->engaged) {
      // An absurd jump from the last accepted reference (or, on engaging, from the hand).
      Eigen::Vector3d last;
      if (last_engaged_[arm]) {
        last = last_ref_[arm].translation();
      } else {
        last = controller_->linkPose(q_, arm == 0 ? params_.left_ee_link : params_.right_ee_link)
                   .translation();
      }
      if (started_ && (T.translation() - last).norm() > max_reference_jump_m_) {
        holdArm(arm);
        badInput(std::string(name) + " reference jumped by " +
                 std::to_string((T.translation() - last).norm()) + " m: dropped");
        return;
      }
    }
    st::ArmReference ref;
    ref.T_world_ee = T;
    ref.twist = twist;
    ref.engaged = msg->engaged;
    try {
      controller_->setReference(name, ref);
    } catch (const std::exception& ex) {
      holdArm(arm);
      badInput(ex.what());
      return;
    }
    last_ref_[arm] = T;
    last_engaged_[arm] = msg->engaged;
    last_ref_time_[arm] = ros::Time::now();
    stale_[arm] = false;
  }

  void holdArm(int arm) {
    // An engaged arm holds its measured pose from the next step; a held arm keeps its hold.
    controller_->holdArm(arm == 0 ? "left" : "right");
    last_engaged_[arm] = false;
  }

  void onCollisionObject(const moveit_msgs::CollisionObject::ConstPtr& msg) {
    try {
      applyCollisionObject(*msg);
      rejected_.erase(msg->id);
    } catch (const std::exception& ex) {
      rejectObstacle(msg->id, ex.what());
    }
  }

  // A dropped collision object: logged (warning), reported in ControllerStatus.message and
  // rejected_obstacles for 10 s; the rest of the set is kept.
  void rejectObstacle(const std::string& id, const std::string& why) {
    ROS_WARN("safe_teleop_bridge: collision object '%s' rejected: %s", id.c_str(), why.c_str());
    rejected_[id.empty() ? "<no id>" : id] = std::make_pair(ros::Time::now(), why);
    badInput("collision object '" + id + "' dropped: " + why);
  }

  // T_world_frame at the message's stamp; when tf has no transform at that stamp (too old, in
  // the future, a zero stamp), the latest one, with a (throttled) warning. Throws when there is
  // none at all.
  Eigen::Isometry3d worldFrom(const std::string& frame, const ros::Time& stamp = ros::Time()) {
    if (frame.empty() || frame == world_frame_) return Eigen::Isometry3d::Identity();
    if (!stamp.isZero()) {
      try {
        return toIsometry(tf_buffer_.lookupTransform(world_frame_, frame, stamp).transform);
      } catch (const tf2::TransformException& ex) {
        ROS_WARN_THROTTLE(2.0, "safe_teleop_bridge: tf %s <- %s at the stamp %.3f: %s; using "
                          "the latest transform", world_frame_.c_str(), frame.c_str(),
                          stamp.toSec(), ex.what());
        ++tf_fallbacks_;
      }
    }
    try {
      return toIsometry(tf_buffer_.lookupTransform(world_frame_, frame, ros::Time(0)).transform);
    } catch (const tf2::TransformException& ex) {
      throw std::invalid_argument("no transform " + world_frame_ + " <- " + frame + ": " +
                                  ex.what());
    }
  }

  // Shapes of a message (object frame), with their poses.
  void readShapes(const moveit_msgs::CollisionObject& msg, HeldObject& obj) {
    for (size_t i = 0; i < msg.primitives.size(); ++i) {
      obj.shapes.push_back(primitiveShape(msg.primitives[i]));
      if (i < msg.primitive_poses.size() && !poseValid(msg.primitive_poses[i], true)) {
        throw std::invalid_argument("primitive pose is not finite");
      }
      obj.shape_poses.push_back(i < msg.primitive_poses.size() ? toIsometry(msg.primitive_poses[i])
                                                               : Eigen::Isometry3d::Identity());
    }
    for (size_t i = 0; i < msg.meshes.size(); ++i) {
      obj.shapes.push_back(meshShape(msg.meshes[i]));
      if (i < msg.mesh_poses.size() && !poseValid(msg.mesh_poses[i], true)) {
        throw std::invalid_argument("mesh pose is not finite");
      }
      obj.shape_poses.push_back(i < msg.mesh_poses.size() ? toIsometry(msg.mesh_poses[i])
                                                          : Eigen::Isometry3d::Identity());
    }
  }

  // Puts the object's shapes into the controller (all or nothing).
  void placeObject(const std::string& id, const HeldObject& obj) {
    if (!poseValid(obj.pose, true)) throw std::invalid_argument("object pose is not finite");
    const Eigen::Isometry3d T = worldFrom(obj.frame_id, obj.stamp) * toIsometry(obj.pose);
    std::vector<std::vector<Eigen::Vector3d>> world(obj.shapes.size());
    for (size_t k = 0; k < obj.shapes.size(); ++k) {
      for (const auto& v : obj.shapes[k].vertices) world[k].push_back(T * obj.shape_poses[k] * v);
    }
    // Built (and validated) here, on the callback thread; handed over under the lock.
    std::vector<std::unique_ptr<st::ConvexObstacle>> built;
    for (size_t k = 0; k < obj.shapes.size(); ++k) {
      built.emplace_back(new st::ConvexObstacle(world[k], obj.shapes[k].triangles));
    }
    auto own = obstacle_d_safety_.find(id);
    const double d_s = own == obstacle_d_safety_.end() ? std::numeric_limits<double>::quiet_NaN()
                                                       : own->second;
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    removeFromController(id);
    for (size_t k = 0; k < built.size(); ++k) {
      controller_->setObstacle(id + "#" + std::to_string(k), std::move(built[k]), d_s);
      marker_meshes_[id + "#" + std::to_string(k)] = std::make_pair(world[k], obj.shapes[k].triangles);
    }
  }

  void removeFromController(const std::string& id) {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    for (const auto& oid : controller_->obstacleIds()) {
      if (oid.compare(0, id.size() + 1, id + "#") == 0) {
        controller_->removeObstacle(oid);
        marker_meshes_.erase(oid);
      }
    }
  }

  void applyCollisionObject(const moveit_msgs::CollisionObject& msg) {
    using moveit_msgs::CollisionObject;
    if (msg.operation == CollisionObject::REMOVE) {
      if (msg.id.empty()) {
        objects_.clear();
        std::lock_guard<std::recursive_mutex> lock(mutex_);
        controller_->clearObstacles();
        marker_meshes_.clear();
      } else {
        objects_.erase(msg.id);
        removeFromController(msg.id);
      }
      return;
    }
    if (msg.id.empty()) throw std::invalid_argument("empty id");
    if (msg.operation == CollisionObject::ADD || msg.operation == CollisionObject::APPEND) {
      HeldObject obj;
      const bool append = msg.operation == CollisionObject::APPEND && objects_.count(msg.id);
      if (append) obj = objects_[msg.id];
      if (!append) {
        obj.frame_id = msg.header.frame_id;
        obj.stamp = msg.header.stamp;
        obj.pose = msg.pose;
        obj.message = msg;
      }
      HeldObject added;
      readShapes(msg, added);
      if (append && msg.header.frame_id != obj.frame_id) {
        // Shapes of an APPEND in another frame: express them in the object's frame.
        const Eigen::Isometry3d T =
            (worldFrom(obj.frame_id, obj.stamp) * toIsometry(obj.pose)).inverse() *
            worldFrom(msg.header.frame_id, msg.header.stamp) * toIsometry(msg.pose);
        for (auto& p : added.shape_poses) p = T * p;
      } else if (append) {
        const Eigen::Isometry3d T = toIsometry(obj.pose).inverse() * toIsometry(msg.pose);
        for (auto& p : added.shape_poses) p = T * p;
      }
      obj.shapes.insert(obj.shapes.end(), added.shapes.begin(), added.shapes.end());
      obj.shape_poses.insert(obj.shape_poses.end(), added.shape_poses.begin(),
                             added.shape_poses.end());
      if (obj.shapes.empty()) throw std::invalid_argument("no mesh or primitive");
      placeObject(msg.id, obj);
      if (append) {
        obj.message.primitives.insert(obj.message.primitives.end(), msg.primitives.begin(),
                                      msg.primitives.end());
        obj.message.meshes.insert(obj.message.meshes.end(), msg.meshes.begin(), msg.meshes.end());
      }
      objects_[msg.id] = obj;
      return;
    }
    if (msg.operation == CollisionObject::MOVE) {
      auto it = objects_.find(msg.id);
      if (it == objects_.end()) throw std::invalid_argument("MOVE of an unknown object");
      HeldObject moved = it->second;
      moved.frame_id = msg.header.frame_id.empty() ? moved.frame_id : msg.header.frame_id;
      moved.stamp = msg.header.stamp;
      moved.pose = msg.pose;
      // Old-style MOVE: new shape poses, in the order primitives then meshes.
      std::vector<geometry_msgs::Pose> poses = msg.primitive_poses;
      poses.insert(poses.end(), msg.mesh_poses.begin(), msg.mesh_poses.end());
      for (size_t k = 0; k < poses.size() && k < moved.shape_poses.size(); ++k) {
        if (!poseValid(poses[k], true)) throw std::invalid_argument("shape pose is not finite");
        moved.shape_poses[k] = toIsometry(poses[k]);
      }
      placeObject(msg.id, moved);
      moved.message.header = msg.header;
      moved.message.pose = msg.pose;
      it->second = moved;
      return;
    }
    throw std::invalid_argument("unknown operation " + std::to_string(msg.operation));
  }

  void recoverObstacles(const ros::TimerEvent&) {
    ros::ServiceClient client =
        nh_.serviceClient<safe_teleop_msgs::GetCollisionObjects>("/safe_teleop/get_collision_objects");
    if (!client.exists()) return;
    safe_teleop_msgs::GetCollisionObjects srv;
    if (!client.call(srv)) return;
    for (const auto& co : srv.response.objects) {
      try {
        moveit_msgs::CollisionObject add = co;
        add.operation = moveit_msgs::CollisionObject::ADD;
        applyCollisionObject(add);
      } catch (const std::exception& ex) {
        rejectObstacle(co.id, std::string("recovered from the mesher, dropped: ") + ex.what());
      }
    }
    ROS_INFO("safe_teleop_bridge: recovered %zu obstacles from the mesher", srv.response.objects.size());
  }

  bool onSetAvoidance(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    controller_->setAvoidance(req.data);
    res.success = true;
    res.message = req.data ? "collision avoidance on" : "collision avoidance OFF";
    ROS_WARN("safe_teleop_bridge: %s", res.message.c_str());
    return true;
  }

  bool onClearObstacles(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    const size_t n = objects_.size();
    objects_.clear();
    {
      std::lock_guard<std::recursive_mutex> lock(mutex_);
      controller_->clearObstacles();
      marker_meshes_.clear();
    }
    res.success = true;
    res.message = "cleared " + std::to_string(n) + " obstacles";
    return true;
  }

  void badInput(const std::string& what) {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    ROS_WARN_THROTTLE(1.0, "safe_teleop_bridge: %s", what.c_str());
    last_bad_input_ = what;
    last_bad_input_time_ = ros::Time::now();
  }

  // --- closed loop -----------------------------------------------------------------------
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
  bool closedLoop(const ros::Time& now) {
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
      if (h.first < q_meas_stamp_ - ros::Duration(tracking_latency_s_)) continue;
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
    if (age > joint_state_stale_s_) {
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
      if (off > integration_tolerance_) {
        in_tolerance_since_ = ros::Time();
      } else if (in_tolerance_since_.isZero()) {
        in_tolerance_since_ = now;
      }
      if (in_tolerance_since_.isZero() ||
          (now - in_tolerance_since_).toSec() < divergence_resume_s_) {
        return halt(ControllerStatus::HALT_TRACKING_DIVERGED,
                    "tracking diverged (" + std::to_string(off) +
                        " from the hold point): holding until back in tolerance");
      }
      diverged_ = false;
      q_ = q_open_ = q_meas_;
      ROS_WARN("safe_teleop_bridge: back in tolerance: resuming from the measured state");
      return true;
    }
    if (tracking_error_ > max_tracking_error_) {
      diverged_ = true;
      in_tolerance_since_ = ros::Time();
      q_hold_ = q_meas_;
      int worst = 0;
      for (int i = 0; i < static_cast<int>(active.size()); ++i) {
        if (active[i] && std::abs(q_open_[i] - q_meas_[i]) > std::abs(q_open_[worst] - q_meas_[worst])) {
          worst = i;
        }
      }
      return halt(ControllerStatus::HALT_TRACKING_DIVERGED,
                  "tracking diverged: |q_command - q_measured| = " +
                      std::to_string(tracking_error_) + " > max_tracking_error " +
                      std::to_string(max_tracking_error_) + " (worst: " +
                      controller_->jointNames()[worst] + ", commanded " +
                      std::to_string(q_open_[worst]) + ", measured " +
                      std::to_string(q_meas_[worst]) + ")");
    }
    // Restart from a measurement once per new measurement (joint states come slower than the
    // loop: snapping to the same old one every cycle would stall the command).
    if (start_error > integration_tolerance_ && q_meas_time_ != resync_meas_time_) {
      q_ = q_meas_;  // this step starts from the measurement
      resync_meas_time_ = q_meas_time_;
      ++resyncs_;
    }
    return true;
  }

  // --- control loop ----------------------------------------------------------------------
  // Its own thread at ~node/rate_hz (absolute-time sleeps on CLOCK_MONOTONIC, so the period does
  // not drift); ROS callbacks (joint states, references, obstacles, services, status, markers)
  // run on the spinner thread and share the node's state under mutex_ only for short
  // sections: the expensive work (tf, shape conversion, convexity checks, FCL models) is done
  // before taking it, an obstacle is handed over as a built ConvexObstacle.
  void controlLoop() {
    if (realtime_priority_ > 0) {
      sched_param sp;
      sp.sched_priority = realtime_priority_;
      if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) != 0) {
        ROS_WARN("safe_teleop_bridge: SCHED_FIFO %d not permitted: normal priority",
                 realtime_priority_);
      }
    }
    const long period_ns = static_cast<long>(std::llround(1e9 / rate_hz_));
    timespec next;
    clock_gettime(CLOCK_MONOTONIC, &next);
    while (running_ && ros::ok()) {
      next.tv_nsec += period_ns;
      while (next.tv_nsec >= 1000000000L) {
        next.tv_nsec -= 1000000000L;
        ++next.tv_sec;
      }
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
      timespec woke;
      clock_gettime(CLOCK_MONOTONIC, &woke);
      const double late_us = (woke.tv_sec - next.tv_sec) * 1e6 + (woke.tv_nsec - next.tv_nsec) * 1e-3;
      std::lock_guard<std::recursive_mutex> lock(mutex_);
      period_error_us_[period_error_count_++ % period_error_us_.size()] = late_us;
      onControl(ros::Time::now());
      if (late_us > 50 * 1e6 / rate_hz_) {  // fell far behind (suspended): do not catch up
        clock_gettime(CLOCK_MONOTONIC, &next);
      }
    }
  }

  void onControl(const ros::Time& now) {
    if (!started_) {
      state_ = (now - start_time_).toSec() > joint_state_timeout_s_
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
      if (last_engaged_[arm] && (now - last_ref_time_[arm]).toSec() > command_timeout_s_) {
        holdArm(arm);
        stale_[arm] = true;
        ROS_WARN("safe_teleop_bridge: %s reference stream stale: holding", arm == 0 ? "left" : "right");
      }
      stale_any = stale_any || stale_[arm];
    }
    const double dt = 1.0 / rate_hz_;
    last_ = controller_->step(q_, dt);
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
                          params_.max_pairs);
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
    q_open_ += (q_meas_ - q_open_) * std::min(1.0, (1.0 / rate_hz_) / divergence_window_s_);
    open_history_.emplace_back(now, q_open_);
    while (!open_history_.empty() && (now - open_history_.front().first).toSec() > 1.0) {
      open_history_.pop_front();
    }
    publishCommands(now);
  }

  void publishCommands(const ros::Time& now) {
    for (size_t g = 0; g < groups_.size(); ++g) {
      trajectory_msgs::JointTrajectory traj;
      traj.header.stamp = now;
      traj.joint_names = groups_[g].second;
      trajectory_msgs::JointTrajectoryPoint pt;
      for (const auto& j : groups_[g].second) {
        const int i = dof_index_[j];
        pt.positions.push_back(q_cmd_[i]);
        pt.velocities.push_back(qdot_[i]);
      }
      pt.time_from_start = ros::Duration(trajectory_lead_s_);
      traj.points.push_back(pt);
      trajectory_pubs_[g].publish(traj);
    }
    if (params_.use_base) {
      geometry_msgs::Twist tw;
      const double c = std::cos(q_[2]), s = std::sin(q_[2]);
      tw.linear.x = c * qdot_[0] + s * qdot_[1];
      tw.linear.y = -s * qdot_[0] + c * qdot_[1];
      tw.angular.z = qdot_[2];
      cmd_vel_pub_.publish(tw);
    }
    sensor_msgs::JointState js;
    js.header.stamp = now;
    js.name = controller_->jointNames();
    js.position.assign(q_.data(), q_.data() + q_.size());
    js.velocity.assign(qdot_.data(), qdot_.data() + qdot_.size());
    joint_command_pub_.publish(js);
  }

  void onStatus(const ros::TimerEvent&) {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    ControllerStatus s;
    s.header.stamp = ros::Time::now();
    s.state = state_;
    s.message = state_message_;
    s.solve_time_us = last_.step_time_us;
    s.qp_status = last_.qp_status;
    s.avoidance_enabled = controller_->avoidance();
    s.obstacle_count = static_cast<uint32_t>(objects_.size());
    s.min_self_distance_m = started_ ? last_.min_self_distance_m : std::nan("");
    s.min_obstacle_distance_m = last_.min_obstacle_distance_m;
    if (!started_) s.min_obstacle_distance_m = std::numeric_limits<double>::infinity();
    s.active_constraint_count = static_cast<uint32_t>(last_.active_pairs.size());
    s.active_pairs = last_.active_pairs;
    s.tracking_error = tracking_error_;
    s.joint_state_age_s = started_ ? (s.header.stamp - q_meas_time_).toSec()
                                   : std::numeric_limits<double>::infinity();
    s.command_scale = last_.command_scale;
    s.min_command_margin_m = last_.min_command_margin_m;
    s.dropped_pairs = static_cast<uint32_t>(std::max(0, last_.dropped_pairs));
    {
      const size_t n = std::min(period_error_count_, period_error_us_.size());
      std::vector<double> e(period_error_us_.begin(), period_error_us_.begin() + n);
      if (!e.empty()) {
        std::sort(e.begin(), e.end());
        s.loop_period_error_p50_us = e[e.size() / 2];
        s.loop_period_error_p99_us = e[std::min(e.size() - 1, (e.size() * 99) / 100)];
        s.loop_period_error_max_us = e.back();
      }
    }
    for (auto it = rejected_.begin(); it != rejected_.end();) {
      if ((s.header.stamp - it->second.first).toSec() > 10.0) {
        it = rejected_.erase(it);
      } else {
        s.rejected_obstacles.push_back(it->first + ": " + it->second.second);
        ++it;
      }
    }
    status_pub_.publish(s);
  }

  // Markers: a snapshot of the capsules and pairs is taken under the lock (microseconds); the
  // obstacle meshes come from the spinner thread's own copies (marker_meshes_), so building
  // even 50 meshes of 5000 triangles never holds the control loop.
  void onMarkers(const ros::TimerEvent&) {
    if (marker_pub_.getNumSubscribers() == 0) return;
    std::vector<st::Controller::CapsuleWorld> capsules;
    std::vector<st::PairInfo> pairs;
    {
      std::lock_guard<std::recursive_mutex> lock(mutex_);
      if (!started_) return;
      capsules = controller_->capsulesAt(q_);
      pairs = last_.pairs;
    }
    visualization_msgs::MarkerArray arr;
    const ros::Time now = ros::Time::now();
    std::set<std::string> hot;  // capsules in an active constraint
    for (const auto& p : pairs) {
      if (p.active) {
        hot.insert(p.a);
        hot.insert(p.b);
      }
    }
    auto base = [&](const std::string& ns, int id, int type) {
      visualization_msgs::Marker m;
      m.header.frame_id = world_frame_;
      m.header.stamp = now;
      m.ns = ns;
      m.id = id;
      m.type = type;
      m.action = visualization_msgs::Marker::ADD;
      m.pose.orientation.w = 1.0;
      m.lifetime = ros::Duration(3.0 / marker_rate_hz_);
      return m;
    };
    int id = 0;
    for (const auto& c : capsules) {
      const bool active = hot.count(c.name) > 0;
      visualization_msgs::Marker ends = base("bridge_capsule_ends", id, visualization_msgs::Marker::SPHERE_LIST);
      visualization_msgs::Marker body = base("bridge_capsules", id, visualization_msgs::Marker::CYLINDER);
      for (auto* m : {&ends, &body}) {
        m->color.r = active ? 1.0f : 0.2f;
        m->color.g = active ? 0.1f : 0.6f;
        m->color.b = active ? 0.1f : 1.0f;
        m->color.a = 0.35f;
      }
      ends.scale.x = ends.scale.y = ends.scale.z = 2 * c.radius;
      for (const auto* e : {&c.a, &c.b}) {
        geometry_msgs::Point pt;
        pt.x = e->x();
        pt.y = e->y();
        pt.z = e->z();
        ends.points.push_back(pt);
      }
      const Eigen::Vector3d axis = c.b - c.a;
      const double len = axis.norm();
      const Eigen::Quaterniond qrot = len > 1e-9
          ? Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / len)
          : Eigen::Quaterniond::Identity();
      body.pose.position.x = 0.5 * (c.a.x() + c.b.x());
      body.pose.position.y = 0.5 * (c.a.y() + c.b.y());
      body.pose.position.z = 0.5 * (c.a.z() + c.b.z());
      body.pose.orientation.x = qrot.x();
      body.pose.orientation.y = qrot.y();
      body.pose.orientation.z = qrot.z();
      body.pose.orientation.w = qrot.w();
      body.scale.x = body.scale.y = 2 * c.radius;
      body.scale.z = std::max(len, 1e-4);
      arr.markers.push_back(ends);
      arr.markers.push_back(body);
      ++id;
    }
    id = 0;
    for (const auto& kv : marker_meshes_) {
      const auto& ob = kv.second;
      visualization_msgs::Marker m = base("bridge_obstacles", id++, visualization_msgs::Marker::TRIANGLE_LIST);
      m.scale.x = m.scale.y = m.scale.z = 1.0;
      m.color.r = 1.0f;
      m.color.g = 0.6f;
      m.color.a = 0.4f;
      for (const auto& t : ob.second) {
        for (int k = 0; k < 3; ++k) {
          geometry_msgs::Point pt;
          pt.x = ob.first[t[k]].x();
          pt.y = ob.first[t[k]].y();
          pt.z = ob.first[t[k]].z();
          m.points.push_back(pt);
        }
      }
      arr.markers.push_back(m);
    }
    visualization_msgs::Marker lines = base("bridge_closest_points", 0, visualization_msgs::Marker::LINE_LIST);
    lines.scale.x = 0.005;
    for (const auto& p : pairs) {
      if (!p.in_qp) continue;
      std_msgs::ColorRGBA col;
      col.r = 1.0f;
      col.g = p.active ? 0.0f : 0.9f;
      col.a = 1.0f;
      for (const auto* e : {&p.point_a, &p.point_b}) {
        geometry_msgs::Point pt;
        pt.x = e->x();
        pt.y = e->y();
        pt.z = e->z();
        lines.points.push_back(pt);
        lines.colors.push_back(col);
      }
    }
    if (lines.points.empty()) lines.action = visualization_msgs::Marker::DELETE;
    arr.markers.push_back(lines);
    marker_pub_.publish(arr);
  }

  ros::NodeHandle nh_, pnh_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  st::ControllerParams params_;
  std::unique_ptr<st::Controller> controller_;
  std::map<std::string, int> dof_index_;
  std::vector<std::pair<std::string, std::vector<std::string>>> groups_;
  std::vector<ros::Publisher> trajectory_pubs_;
  ros::Publisher cmd_vel_pub_, joint_command_pub_, status_pub_, marker_pub_;
  ros::Subscriber joint_sub_, ref_subs_[2], object_sub_;
  ros::ServiceServer avoidance_srv_, clear_srv_;
  ros::Timer status_timer_, marker_timer_, recover_timer_;
  double rate_hz_ = 500, status_rate_hz_ = 50, marker_rate_hz_ = 10, command_timeout_s_ = 0.25;
  double joint_state_timeout_s_ = 1.0, max_reference_jump_m_ = 0.25, trajectory_lead_s_ = 0.1;
  std::string world_frame_ = "world";
  std::recursive_mutex mutex_;  // the controller and the state the control loop shares
  // world meshes of the controller's obstacles for the markers (spinner thread only)
  std::map<std::string, std::pair<std::vector<Eigen::Vector3d>, std::vector<Eigen::Vector3i>>>
      marker_meshes_;
  std::thread control_thread_;
  std::atomic<bool> running_{false};
  int realtime_priority_ = 0;
  std::vector<double> period_error_us_ = std::vector<double>(2500, 0.0);  // last 5 s at 500 Hz
  size_t period_error_count_ = 0;
  std::map<std::string, double> obstacle_d_safety_;  // object id -> own d_s (m)
  Eigen::VectorXd q_, qdot_;
  Eigen::VectorXd q_cmd_;  // the published trajectory point (certified), size dof
  Eigen::VectorXd q_meas_;  // measured state (/joint_states, base from tf), size dof
  Eigen::VectorXd q_hold_;  // the point held while halted (divergence, stale joint states)
  Eigen::VectorXd q_open_;  // the commands integrated without resets (divergence check)
  ros::Time q_meas_time_, resync_meas_time_;
  ros::Time q_meas_stamp_;  // header stamp of the last measurement (receipt time when 0)
  std::deque<std::pair<ros::Time, Eigen::VectorXd>> open_history_;  // (time, q_open_), 1 s
  double tracking_latency_s_ = 0.05, divergence_window_s_ = 1.0;
  double joint_state_stale_s_ = 0.2, integration_tolerance_ = 0.02, max_tracking_error_ = 0.15;
  double divergence_resume_s_ = 0.25, tracking_error_ = 0.0;
  bool diverged_ = false, joint_state_stale_ = false;
  ros::Time in_tolerance_since_;
  uint64_t resyncs_ = 0;
  uint64_t tf_fallbacks_ = 0;  // lookups at a message stamp that fell back to the latest tf
  std::string waiting_message_ = "waiting for /joint_states with every controlled joint";
  std::set<std::string> seen_;
  bool started_ = false;
  ros::Time start_time_;
  Eigen::Isometry3d last_ref_[2] = {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  bool last_engaged_[2] = {false, false};
  bool stale_[2] = {false, false};
  ros::Time last_ref_time_[2];
  std::map<std::string, HeldObject> objects_;
  std::map<std::string, std::pair<ros::Time, std::string>> rejected_;  // id -> (when, why)
  st::StepResult last_;
  uint8_t state_ = ControllerStatus::WAITING_FOR_STATE;
  std::string state_message_ = "waiting for /joint_states";
  std::string last_bad_input_;
  ros::Time last_bad_input_time_;
};

int main(int argc, char** argv) {
  ros::init(argc, argv, "safe_teleop_bridge");
  BridgeNode node;
  if (!node.init()) return 1;
  ros::spin();
  return 0;
}
