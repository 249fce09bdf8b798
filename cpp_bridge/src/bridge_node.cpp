// safe_teleop_bridge: the roscpp shell around the whole-body controller core.
//
// Subscribes  /joint_states (sensor_msgs/JointState: the measured state, every message),
//             /safe_teleop/{left,right}/reference (safe_teleop_msgs/CartesianReference),
//             /collision_object (moveit_msgs/CollisionObject: ADD, REMOVE, APPEND, MOVE; meshes
//             and box/sphere/cylinder/cone primitives; any frame, transformed with tf2).
// Publishes   the JointTrajectory command of each controller of the robot profile
//             (robot/controllers, robot/command_topic: /arm_{left,right}_controller/command,
//             /torso_controller/command, /head_controller/command with use_head),
//             robot/base_command_topic (geometry_msgs/Twist, base frame; use_base),
//             /safe_teleop/joint_command (sensor_msgs/JointState: q and qdot, all dofs),
//             /safe_teleop/controller_status (safe_teleop_msgs/ControllerStatus, ~status_rate_hz),
//             /safe_teleop/bridge_markers (visualization_msgs/MarkerArray, ~marker_rate_hz).
// Services    /safe_teleop/set_avoidance (std_srvs/SetBool),
//             /safe_teleop/clear_obstacles (std_srvs/Trigger).
// Parameters  ~controller/* and ~node/* (config/bridge.yaml), ~capsules (config/capsules.yaml),
//             ~collision_pairs/{pairs,exclude} (config/collision_pairs.yaml), the robot profile
//             /safe_teleop/robot/* (config/robot.yaml; ~robot/* overrides; TIAGo++ defaults),
//             URDF from ~robot_description_param (default /robot_description). All read and
//             validated once at start (bridge/params.hpp); bridge.launch loads the files.
//
// Threads: the control loop (bridge/control_loop.hpp) on its own thread at ~node/rate_hz, which
// hands its commands to a publisher thread (roscpp's publish lock is node-wide); the
// main spinner (joint states, references, status) and an obstacle spinner (collision objects,
// services, markers, the obstacle recovery) hand data over through the loop's inbox, which the
// loop only try-locks; tf lookups and obstacle building happen on the spinners, outside it.
// After the first complete /joint_states the node runs closed loop. Stale references, a
// released clutch, NaN or absurd jumps hold the arm (zero task velocity); a QP failure commands
// zero velocity. Bad input is logged and dropped; the obstacle set is kept.
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <moveit_msgs/CollisionObject.h>
#include <safe_teleop_msgs/CartesianReference.h>
#include <safe_teleop_msgs/ControllerStatus.h>
#include <safe_teleop_msgs/GetCollisionObjects.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "bridge/control_loop.hpp"
#include "bridge/host_steal.hpp"
#include "bridge/markers.hpp"
#include "bridge/obstacle_store.hpp"
#include "bridge/params.hpp"
#include "bridge/ros_convert.hpp"
#include "bridge/status.hpp"
#include "safe_teleop_core/controller.hpp"

namespace st = safe_teleop;
using namespace safe_teleop_bridge;

class BridgeNode {
 public:
  BridgeNode() : pnh_("~"), tf_listener_(tf_buffer_) {}
  ~BridgeNode() {
    if (obstacle_spinner_) obstacle_spinner_->stop();
    if (loop_) loop_->stop();
  }

  bool init() {
    std::vector<TrajectoryGroup> groups;
    std::unique_ptr<st::Controller> controller;
    try {
      params_ = loadNodeParams(nh_, pnh_);
      controller.reset(new st::Controller(params_.urdf, params_.controller, params_.capsules,
                                          params_.pairs));
      groups = resolveTrajectoryGroups(params_, controller->jointNames(),
                                       controller->activeMask());
      ROS_INFO("safe_teleop_bridge: %d dofs, %zu capsules, %zu self-collision pairs, %zu "
               "trajectory controllers", controller->dof(), params_.capsules.size(),
               params_.pairs.size(), groups.size());
    } catch (const std::exception& ex) {
      ROS_FATAL("safe_teleop_bridge: bad configuration: %s", ex.what());
      return false;
    }
    const auto names = controller->jointNames();
    for (int i = 0; i < static_cast<int>(names.size()); ++i) dof_index_[names[i]] = i;
    q_meas_ = Eigen::VectorXd::Zero(controller->dof());
    store_.reset(new ObstacleStore(
        [this](const std::string& frame, const ros::Time& stamp) { return worldFrom(frame, stamp); },
        params_.obstacle_d_safety));
    loop_.reset(new ControlLoop(params_, std::move(controller), groups, nh_));
    steal_.setWindow(ControlLoop::kWindow / loop_->rateHz());  // the loop's lateness window

    // main queue: joint states, references, status
    joint_sub_ = nh_.subscribe("/joint_states", 10, &BridgeNode::onJointState, this);
    using RefCallback = boost::function<void(const safe_teleop_msgs::CartesianReference::ConstPtr&)>;
    for (int arm = 0; arm < 2; ++arm) {
      const RefCallback cb = [this, arm](const safe_teleop_msgs::CartesianReference::ConstPtr& m) {
        onReference(m, arm);
      };
      ref_subs_[arm] = nh_.subscribe<safe_teleop_msgs::CartesianReference>(
          arm == 0 ? "/safe_teleop/left/reference" : "/safe_teleop/right/reference", 10, cb);
    }
    status_pub_ = nh_.advertise<safe_teleop_msgs::ControllerStatus>("/safe_teleop/controller_status", 1);
    status_timer_ = nh_.createTimer(ros::Duration(1.0 / params_.status_rate_hz),
                                    &BridgeNode::onStatus, this);
    // obstacle queue (its own spinner thread): obstacles, services, markers, recovery
    onh_.setCallbackQueue(&obstacle_queue_);
    marker_pub_ = onh_.advertise<visualization_msgs::MarkerArray>("/safe_teleop/bridge_markers", 1);
    object_sub_ = onh_.subscribe("/collision_object", 50, &BridgeNode::onCollisionObject, this);
    avoidance_srv_ = onh_.advertiseService("/safe_teleop/set_avoidance", &BridgeNode::onSetAvoidance, this);
    clear_srv_ = onh_.advertiseService("/safe_teleop/clear_obstacles", &BridgeNode::onClearObstacles, this);
    marker_timer_ = onh_.createTimer(ros::Duration(1.0 / params_.marker_rate_hz),
                                     &BridgeNode::onMarkers, this);
    recover_timer_ = onh_.createTimer(ros::Duration(0.5), &BridgeNode::recoverObstacles, this, true);
    loop_->start();
    obstacle_spinner_.reset(new ros::AsyncSpinner(1, &obstacle_queue_));
    obstacle_spinner_->start();
    return true;
  }

 private:
  // --- inputs (main spinner) -------------------------------------------------------------
  // Every /joint_states message updates the measured state (closed loop). It is handed over
  // once every controlled joint has been seen (and, for the base, tf world -> base_frame:
  // every message with use_base, once at the start with a fixed base).
  void onJointState(const sensor_msgs::JointState::ConstPtr& msg) {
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
    std::string waiting;
    if (params_.controller.use_base || !complete_) {
      try {  // outside any lock the control loop takes
        const auto tf = tf_buffer_.lookupTransform(params_.world_frame, params_.base_frame,
                                                   ros::Time(0),
                                                   ros::Duration(complete_ ? 0.0 : 0.05));
        const Eigen::Isometry3d T = toIsometry(tf.transform);
        q_meas_[0] = T.translation().x();
        q_meas_[1] = T.translation().y();
        q_meas_[2] = std::atan2(T.linear()(1, 0), T.linear()(0, 0));
      } catch (const tf2::TransformException& ex) {
        if (!complete_) {
          waiting = "no tf " + params_.world_frame + " -> " + params_.base_frame + ": " + ex.what();
          ROS_WARN_THROTTLE(2.0, "safe_teleop_bridge: %s", waiting.c_str());
          std::lock_guard<std::mutex> lock(loop_->inbox().mutex);
          loop_->inbox().waiting_message = waiting;
          return;
        }
        // use_base: keep the last base pose; the joint_state age still counts the arms.
      }
    }
    const ros::Time now = ros::Time::now();
    complete_ = true;
    Inbox& in = loop_->inbox();
    std::lock_guard<std::mutex> lock(in.mutex);
    in.q_measured = q_meas_;  // same size: a copy, no allocation
    in.measured_time = now;
    in.measured_stamp = msg->header.stamp.isZero() ? now : msg->header.stamp;
    in.has_measurement = true;
  }

  void onReference(const safe_teleop_msgs::CartesianReference::ConstPtr& msg, int arm) {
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
    ReferenceEvent ev;
    ev.arm = arm;
    ev.received = ros::Time::now();
    if (!finite) {
      pushReference(ev, std::string(name) + " reference is not finite or its quaternion is not unit");
      return;
    }
    Eigen::Isometry3d T = toIsometry(msg->pose);
    Eigen::Matrix<double, 6, 1> twist;
    twist << ff[0], ff[1], ff[2], ff[3], ff[4], ff[5];
    if (!msg->header.frame_id.empty() && msg->header.frame_id != params_.world_frame) {
      try {  // the tf lookup happens here, outside the inbox lock
        const Eigen::Isometry3d Tw = worldFrom(msg->header.frame_id, msg->header.stamp);
        T = Tw * T;
        twist.head<3>() = Tw.linear() * twist.head<3>();
        twist.tail<3>() = Tw.linear() * twist.tail<3>();
      } catch (const std::exception& ex) {
        pushReference(ev, std::string(name) + " reference frame: " + ex.what());
        return;
      }
    }
    ev.ref.T_world_ee = T;
    ev.ref.twist = twist;
    ev.ref.engaged = msg->engaged;
    ev.hold = false;
    pushReference(ev, "");
  }

  // A reference for the loop; with a reason (bad_input non-empty): an order to hold the arm.
  void pushReference(ReferenceEvent ev, const std::string& bad_input) {
    ev.hold = !bad_input.empty();
    if (ev.hold) ROS_WARN_THROTTLE(1.0, "safe_teleop_bridge: %s", bad_input.c_str());
    Inbox& in = loop_->inbox();
    std::lock_guard<std::mutex> lock(in.mutex);
    in.references.push_back(ev);
    if (ev.hold) {
      in.bad_input = bad_input;
      in.bad_input_time = ev.received;
    }
  }

  void badInput(const std::string& what) {
    ROS_WARN_THROTTLE(1.0, "safe_teleop_bridge: %s", what.c_str());
    Inbox& in = loop_->inbox();
    std::lock_guard<std::mutex> lock(in.mutex);
    in.bad_input = what;
    in.bad_input_time = ros::Time::now();
  }

  // T_world_frame at the message's stamp; when tf has no transform at that stamp (too old, in
  // the future, a zero stamp), the latest one, with a (throttled) warning. Throws when there is
  // none at all.
  Eigen::Isometry3d worldFrom(const std::string& frame, const ros::Time& stamp) {
    const std::string& world = params_.world_frame;
    if (frame.empty() || frame == world) return Eigen::Isometry3d::Identity();
    if (!stamp.isZero()) {
      try {
        return toIsometry(tf_buffer_.lookupTransform(world, frame, stamp).transform);
      } catch (const tf2::TransformException& ex) {
        ROS_WARN_THROTTLE(2.0, "safe_teleop_bridge: tf %s <- %s at the stamp %.3f: %s; using "
                          "the latest transform", world.c_str(), frame.c_str(), stamp.toSec(),
                          ex.what());
        ++tf_fallbacks_;
      }
    }
    try {
      return toIsometry(tf_buffer_.lookupTransform(world, frame, ros::Time(0)).transform);
    } catch (const tf2::TransformException& ex) {
      throw std::invalid_argument("no transform " + world + " <- " + frame + ": " + ex.what());
    }
  }

  // --- obstacles, services, markers (obstacle spinner) -----------------------------------
  void onCollisionObject(const moveit_msgs::CollisionObject::ConstPtr& msg) {
    try {
      handOver(store_->apply(*msg));
      std::lock_guard<std::mutex> lock(rejected_mutex_);
      rejected_.erase(msg->id);
    } catch (const std::exception& ex) {
      rejectObstacle(msg->id, ex.what());
    }
  }

  void handOver(ObstacleOp op) {
    Inbox& in = loop_->inbox();
    std::lock_guard<std::mutex> lock(in.mutex);
    in.obstacles.push_back(std::move(op));
  }

  // A dropped collision object: logged (warning), reported in ControllerStatus.message and
  // rejected_obstacles for 10 s; the rest of the set is kept.
  void rejectObstacle(const std::string& id, const std::string& why) {
    ROS_WARN("safe_teleop_bridge: collision object '%s' rejected: %s", id.c_str(), why.c_str());
    {
      std::lock_guard<std::mutex> lock(rejected_mutex_);
      rejected_[id.empty() ? "<no id>" : id] = std::make_pair(ros::Time::now(), why);
    }
    badInput("collision object '" + id + "' dropped: " + why);
  }

  // Once, 0.5 s after start (tf has filled): the mesher's current set, so that a restarted
  // node knows its obstacles before it moves; the loop holds (WAITING_FOR_STATE) until this
  // has run, whether or not a mesher answers.
  void recoverObstacles(const ros::TimerEvent&) {
    recoverFromMesher();
    Inbox& in = loop_->inbox();
    std::lock_guard<std::mutex> lock(in.mutex);
    in.recovered = true;
  }

  void recoverFromMesher() {
    ros::ServiceClient client = onh_.serviceClient<safe_teleop_msgs::GetCollisionObjects>(
        "/safe_teleop/get_collision_objects");
    if (!client.exists()) return;
    safe_teleop_msgs::GetCollisionObjects srv;
    if (!client.call(srv)) {
      ROS_WARN("safe_teleop_bridge: /safe_teleop/get_collision_objects failed: starting with "
               "the obstacles received so far");
      return;
    }
    for (const auto& co : srv.response.objects) {
      try {
        moveit_msgs::CollisionObject add = co;
        add.operation = moveit_msgs::CollisionObject::ADD;
        handOver(store_->apply(add));
      } catch (const std::exception& ex) {
        rejectObstacle(co.id, std::string("recovered from the mesher, dropped: ") + ex.what());
      }
    }
    ROS_INFO("safe_teleop_bridge: recovered %zu obstacles from the mesher", srv.response.objects.size());
  }

  // A request the loop applies within a cycle; the service answers once it has.
  bool request(const std::function<void(Inbox&)>& what) {
    Inbox& in = loop_->inbox();
    uint64_t seq;
    {
      std::lock_guard<std::mutex> lock(in.mutex);
      what(in);
      seq = ++in.requests;
    }
    return loop_->waitApplied(seq, 1.0);
  }

  bool onSetAvoidance(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
    const bool on = req.data;
    res.success = request([on](Inbox& in) { in.avoidance = on ? 1 : 0; });
    res.message = on ? "collision avoidance on" : "collision avoidance OFF";
    if (!res.success) res.message += " requested, but the control loop did not apply it in 1 s";
    ROS_WARN("safe_teleop_bridge: %s", res.message.c_str());
    return true;
  }

  bool onClearObstacles(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    const size_t n = store_->size();
    ObstacleOp op = store_->clear();
    res.success = request([&op](Inbox& in) { in.obstacles.push_back(std::move(op)); });
    res.message = "cleared " + std::to_string(n) + " obstacles";
    if (!res.success) res.message += " (the control loop did not apply it in 1 s)";
    return true;
  }

  // Markers: the loop puts the capsules at its state into the snapshot when asked (the request
  // is served within a cycle, the markers use the last one); the obstacle meshes are the
  // store's own copies, so building even 50 meshes of 5000 triangles never holds the loop.
  void onMarkers(const ros::TimerEvent&) {
    if (marker_pub_.getNumSubscribers() == 0) return;
    loop_->requestCapsules();
    std::vector<st::Controller::CapsuleWorld> capsules;
    std::vector<st::PairInfo> pairs;
    {
      Snapshot& snap = loop_->snapshot();
      std::lock_guard<std::mutex> lock(snap.mutex);
      if (!snap.started) return;
      capsules = snap.capsules;
      pairs = snap.last.pairs;
    }
    marker_pub_.publish(buildMarkers(capsules, pairs, store_->meshes(), params_.world_frame,
                                     ros::Time::now(),
                                     ros::Duration(3.0 / params_.marker_rate_hz)));
  }

  // --- status (main spinner) ---------------------------------------------------------------
  void onStatus(const ros::TimerEvent&) {
    // the host's steal over the loop's lateness window (kWindow cycles), outside the locks
    steal_.add(ros::SteadyTime::now().toSec(), readStealMs());
    safe_teleop_msgs::ControllerStatus s;
    {
      std::lock_guard<std::mutex> rlock(rejected_mutex_);
      Snapshot& snap = loop_->snapshot();
      std::lock_guard<std::mutex> lock(snap.mutex);
      s = buildStatus(snap, *loop_, rejected_, ros::Time::now(), steal_.stealMs());
    }
    status_pub_.publish(s);
  }

  ros::NodeHandle nh_, pnh_, onh_;
  ros::CallbackQueue obstacle_queue_;
  std::unique_ptr<ros::AsyncSpinner> obstacle_spinner_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  NodeParams params_;
  std::unique_ptr<ControlLoop> loop_;
  std::unique_ptr<ObstacleStore> store_;  // obstacle spinner only
  std::map<std::string, int> dof_index_;
  ros::Publisher status_pub_, marker_pub_;
  ros::Subscriber joint_sub_, ref_subs_[2], object_sub_;
  ros::ServiceServer avoidance_srv_, clear_srv_;
  ros::Timer status_timer_, marker_timer_, recover_timer_;
  StealWindow steal_{5.0};  // main spinner (status) only; window set with the loop
  // main spinner only: the measurement being assembled
  Eigen::VectorXd q_meas_;
  std::set<std::string> seen_;
  bool complete_ = false;  // a complete measurement was handed over (the loop has started)
  std::mutex rejected_mutex_;  // obstacle spinner (writes) and status (reads); never the loop
  RejectedMap rejected_;
  std::atomic<uint64_t> tf_fallbacks_{0};
};

int main(int argc, char** argv) {
  ros::init(argc, argv, "safe_teleop_bridge");
  BridgeNode node;
  if (!node.init()) return 1;
  ros::spin();
  return 0;
}
