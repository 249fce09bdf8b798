// Reading and validating the node's parameters (params.hpp).
#include "params.hpp"

#include <xmlrpcpp/XmlRpcException.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace st = safe_teleop;

namespace safe_teleop_bridge {
namespace {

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

// Reads ~<ns>/<key> into value when it is set; a value of the wrong type is an error (roscpp's
// param() would silently keep the default). Records the key as known.
class Section {
 public:
  Section(ros::NodeHandle& pnh, std::string ns) : pnh_(pnh), ns_(std::move(ns)) {}

  template <class T>
  void read(const std::string& key, T& value, const char* type) {
    known_.insert(key);
    const std::string full = ns_ + "/" + key;
    if (!pnh_.hasParam(full)) return;
    if (!pnh_.getParam(full, value)) {
      throw std::invalid_argument("~" + full + " must be " + type);
    }
  }
  void num(const std::string& key, double& v) { read(key, v, "a number"); }
  void flag(const std::string& key, bool& v) { read(key, v, "true or false"); }
  // strictly an integer: roscpp would round a double (40.5 -> 41) without a word
  void integer(const std::string& key, int& v) {
    XmlRpc::XmlRpcValue x;
    read(key, x, "an integer");
    if (x.getType() == XmlRpc::XmlRpcValue::TypeInvalid) return;  // not set
    if (x.getType() != XmlRpc::XmlRpcValue::TypeInt) {
      throw std::invalid_argument("~" + ns_ + "/" + key + " must be an integer");
    }
    v = static_cast<int>(x);
  }
  void text(const std::string& key, std::string& v) { read(key, v, "a string"); }
  void known(const std::string& key) { known_.insert(key); }

  // Every key set under ~<ns> must be one this node reads (a typo is not silently ignored).
  void rejectUnknown() const {
    XmlRpc::XmlRpcValue all;
    if (!pnh_.getParam(ns_, all)) return;
    if (all.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
      throw std::invalid_argument("~" + ns_ + " must be a dictionary");
    }
    for (auto it = all.begin(); it != all.end(); ++it) {
      if (!known_.count(it->first)) {
        std::string names;
        for (const auto& k : known_) names += (names.empty() ? "" : ", ") + k;
        throw std::invalid_argument("unknown parameter ~" + ns_ + "/" + it->first +
                                    " (known: " + names + ")");
      }
    }
  }

 private:
  ros::NodeHandle& pnh_;
  std::string ns_;
  std::set<std::string> known_;
};

// The stack's configuration (stack_levels, stack_constraints, qp_backend, task_options) where
// this build's ControllerParams has it: read like safe_teleop.controller.load_params does
// (task_options values as text, lists joined by spaces), so the node and the pybind module
// compose the same stack. Detected at compile time, so the node builds with or without them.
template <class P, class = void>
struct HasStackParams : std::false_type {};
template <class P>
struct HasStackParams<P, std::void_t<decltype(std::declval<P&>().stack_levels),
                                     decltype(std::declval<P&>().stack_constraints),
                                     decltype(std::declval<P&>().qp_backend),
                                     decltype(std::declval<P&>().task_options)>>
    : std::true_type {};

std::string xmlText(XmlRpc::XmlRpcValue& v) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeString: return static_cast<std::string>(v);
    case XmlRpc::XmlRpcValue::TypeInt: return std::to_string(static_cast<int>(v));
    case XmlRpc::XmlRpcValue::TypeBoolean: return static_cast<bool>(v) ? "True" : "False";
    case XmlRpc::XmlRpcValue::TypeDouble: {
      char buf[32];
      std::snprintf(buf, sizeof(buf), "%.17g", static_cast<double>(v));
      return buf;
    }
    case XmlRpc::XmlRpcValue::TypeArray: {
      std::string out;
      for (int i = 0; i < v.size(); ++i) out += (i ? " " : "") + xmlText(v[i]);
      return out;
    }
    default: throw std::invalid_argument("expected a string, a number or a list of them");
  }
}

template <class P>
void readStack(Section& c, ros::NodeHandle& pnh, P& p) {
  if constexpr (HasStackParams<P>::value) {
    c.known("stack_levels");
    XmlRpc::XmlRpcValue levels;
    if (pnh.getParam("controller/stack_levels", levels)) {
      const std::string what = "~controller/stack_levels must be a list of lists of task types";
      if (levels.getType() != XmlRpc::XmlRpcValue::TypeArray) throw std::invalid_argument(what);
      p.stack_levels.clear();
      for (int l = 0; l < levels.size(); ++l) {
        if (levels[l].getType() != XmlRpc::XmlRpcValue::TypeArray) throw std::invalid_argument(what);
        std::vector<std::string> level;
        for (int t = 0; t < levels[l].size(); ++t) {
          if (levels[l][t].getType() != XmlRpc::XmlRpcValue::TypeString) {
            throw std::invalid_argument(what);
          }
          level.push_back(static_cast<std::string>(levels[l][t]));
        }
        p.stack_levels.push_back(level);
      }
    }
    c.read("stack_constraints", p.stack_constraints, "a list of constraint types");
    c.text("qp_backend", p.qp_backend);
    c.known("task_options");
    XmlRpc::XmlRpcValue options;
    if (pnh.getParam("controller/task_options", options)) {
      if (options.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
        throw std::invalid_argument("~controller/task_options must map '<task>.<key>' to values");
      }
      p.task_options.clear();
      for (auto it = options.begin(); it != options.end(); ++it) {
        try {
          p.task_options[it->first] = xmlText(it->second);
        } catch (const std::exception& ex) {
          throw std::invalid_argument("~controller/task_options/" + it->first + ": " + ex.what());
        }
      }
    }
  } else {
    (void)c;
    (void)pnh;
    (void)p;
  }
}

void readController(ros::NodeHandle& pnh, st::ControllerParams& p) {
  Section c(pnh, "controller");
  c.flag("use_base", p.use_base);
  c.flag("use_head", p.use_head);
  c.text("left_ee_link", p.left_ee_link);
  c.text("right_ee_link", p.right_ee_link);
  c.num("weight_left", p.weight_left);
  c.num("weight_right", p.weight_right);
  c.num("orientation_weight", p.orientation_weight);
  c.num("gain_position", p.gain_position);
  c.num("gain_orientation", p.gain_orientation);
  c.num("max_position_error_m", p.max_position_error_m);
  c.num("max_orientation_error_rad", p.max_orientation_error_rad);
  c.num("damping_level1", p.damping_level1);
  c.num("hold_weight_scale", p.hold_weight_scale);
  c.num("posture_gain", p.posture_gain);
  c.num("posture_weight", p.posture_weight);
  c.num("posture_weight_base", p.posture_weight_base);
  c.num("damping_level2", p.damping_level2);
  c.num("velocity_scale", p.velocity_scale);
  c.num("position_margin", p.position_margin);
  c.num("base_linear_velocity_max", p.base_linear_velocity_max);
  c.num("base_angular_velocity_max", p.base_angular_velocity_max);
  c.flag("avoidance", p.avoidance);
  c.num("d_influence_m", p.d_influence_m);
  c.num("d_safety_m", p.d_safety_m);
  c.num("self_d_safety_m", p.self_d_safety_m);  // unset: NaN = d_safety_m
  c.num("epsilon", p.epsilon);
  c.integer("max_pairs", p.max_pairs);
  c.num("max_separation_velocity_mps", p.max_separation_velocity_mps);
  c.num("violation_weight", p.violation_weight);
  c.num("max_recovery_depth_m", p.max_recovery_depth_m);
  c.known("command_horizon_s");  // set from ~node/trajectory_lead_s (the commanded horizon)
  c.num("command_check_tolerance_m", p.command_check_tolerance_m);
  c.num("max_joint_acceleration", p.max_joint_acceleration);
  c.num("max_feedforward_linear_mps", p.max_feedforward_linear_mps);
  c.num("max_feedforward_angular_radps", p.max_feedforward_angular_radps);
  std::map<std::string, double> nominal;
  c.read("q_nominal", nominal, "a map joint -> number (rad or m)");
  if (!nominal.empty()) p.q_nominal = nominal;
  readStack(c, pnh, p);
  c.rejectUnknown();
}

void readNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, NodeParams& p) {
  Section n(pnh, "node");
  n.num("rate_hz", p.rate_hz);
  n.num("status_rate_hz", p.status_rate_hz);
  n.num("marker_rate_hz", p.marker_rate_hz);
  n.integer("realtime_priority", p.realtime_priority);
  n.num("command_timeout_s", p.command_timeout_s);
  n.num("joint_state_timeout_s", p.joint_state_timeout_s);
  n.num("joint_state_stale_s", p.joint_state_stale_s);
  n.num("integration_tolerance", p.integration_tolerance);
  n.num("max_tracking_error", p.max_tracking_error);
  n.num("divergence_resume_s", p.divergence_resume_s);
  n.num("tracking_latency_s", p.tracking_latency_s);
  n.num("divergence_window_s", p.divergence_window_s);
  n.num("max_reference_jump_m", p.max_reference_jump_m);
  n.num("trajectory_lead_s", p.trajectory_lead_s);
  nh.param<std::string>("/safe_teleop/world_frame", p.world_frame, "world");
  n.text("world_frame", p.world_frame);
  if (pnh.hasParam("node/obstacle_d_safety_m")) {
    std::map<std::string, double> own;
    n.read("obstacle_d_safety_m", own, "a map object id -> metres");
    p.obstacle_d_safety = own;
  }
  n.known("obstacle_d_safety_m");
  n.rejectUnknown();

  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument(what);
  };
  require(p.trajectory_lead_s > 0 && p.trajectory_lead_s <= 1.0,
          "~node/trajectory_lead_s must be in (0, 1] s");
  require(p.divergence_window_s > 0, "~node/divergence_window_s must be > 0");
  require(p.joint_state_stale_s > 0 && p.integration_tolerance > 0 &&
              p.max_tracking_error > p.integration_tolerance && p.divergence_resume_s >= 0,
          "need ~node/joint_state_stale_s > 0, integration_tolerance > 0, "
          "max_tracking_error > integration_tolerance, divergence_resume_s >= 0");
  require(p.rate_hz > 0 && p.rate_hz <= 5000 && p.status_rate_hz > 0 && p.marker_rate_hz > 0 &&
              p.command_timeout_s > 0 && p.max_reference_jump_m > 0 &&
              p.joint_state_timeout_s > 0 && p.tracking_latency_s >= 0,
          "~node rates, timeouts and jumps must be > 0 (rate_hz at most 5000)");
  require(!p.world_frame.empty(), "~node/world_frame must not be empty");
  for (const auto& kv : p.obstacle_d_safety) {
    require(std::isfinite(kv.second) && kv.second >= 0 &&
                kv.second < p.controller.d_influence_m,
            "~node/obstacle_d_safety_m[" + kv.first + "] = " + std::to_string(kv.second) +
                " is not in [0, d_influence_m)");
  }
}

// ~robot/<key> when set, else /safe_teleop/robot/<key>; false when neither is.
bool robotParam(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& key,
                XmlRpc::XmlRpcValue& value, std::string& where) {
  if (pnh.getParam("robot/" + key, value)) {
    where = pnh.resolveName("robot/" + key);
    return true;
  }
  if (nh.getParam("/safe_teleop/robot/" + key, value)) {
    where = "/safe_teleop/robot/" + key;
    return true;
  }
  return false;
}

std::map<std::string, std::vector<std::string>> controllerMap(XmlRpc::XmlRpcValue& v,
                                                              const std::string& where) {
  if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
    throw std::invalid_argument(where + " must map controller names to lists of joint names");
  }
  std::map<std::string, std::vector<std::string>> out;
  for (auto it = v.begin(); it != v.end(); ++it) {
    XmlRpc::XmlRpcValue& joints = it->second;
    if (joints.getType() != XmlRpc::XmlRpcValue::TypeArray || joints.size() == 0) {
      throw std::invalid_argument(where + "/" + it->first + " must be a non-empty list of joints");
    }
    for (int i = 0; i < joints.size(); ++i) {
      if (joints[i].getType() != XmlRpc::XmlRpcValue::TypeString) {
        throw std::invalid_argument(where + "/" + it->first + "[" + std::to_string(i) +
                                    "] must be a joint name");
      }
      out[it->first].push_back(static_cast<std::string>(joints[i]));
    }
  }
  return out;
}

std::string robotText(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& key,
                      const std::string& fallback) {
  XmlRpc::XmlRpcValue v;
  std::string where;
  if (!robotParam(nh, pnh, key, v, where)) return fallback;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeString || static_cast<std::string>(v).empty()) {
    throw std::invalid_argument(where + " must be a non-empty string");
  }
  return static_cast<std::string>(v);
}

void readRobot(ros::NodeHandle& nh, ros::NodeHandle& pnh, NodeParams& p) {
  // TIAGo++ defaults (config/robot.yaml)
  p.controllers = {{"arm_left_controller", {}}, {"arm_right_controller", {}},
                   {"torso_controller", {"torso_lift_joint"}}};
  for (int i = 1; i <= 7; ++i) {
    p.controllers["arm_left_controller"].push_back("arm_left_" + std::to_string(i) + "_joint");
    p.controllers["arm_right_controller"].push_back("arm_right_" + std::to_string(i) + "_joint");
  }
  p.optional_controllers = {{"head_controller", {"head_1_joint", "head_2_joint"}}};
  XmlRpc::XmlRpcValue v;
  std::string where;
  if (robotParam(nh, pnh, "controllers", v, where)) p.controllers = controllerMap(v, where);
  if (robotParam(nh, pnh, "optional_controllers", v, where)) {
    p.optional_controllers = controllerMap(v, where);
  }
  if (p.controllers.empty()) throw std::invalid_argument("robot/controllers is empty");
  for (const auto& kv : p.optional_controllers) {
    if (p.controllers.count(kv.first)) {
      throw std::invalid_argument("controller " + kv.first +
                                  " is in both robot/controllers and robot/optional_controllers");
    }
  }
  p.command_topic = robotText(nh, pnh, "command_topic", p.command_topic);
  if (p.command_topic.find("{controller}") == std::string::npos) {
    throw std::invalid_argument("robot/command_topic must contain {controller}, e.g. "
                                "/{controller}/command (got " + p.command_topic + ")");
  }
  p.base_command_topic = robotText(nh, pnh, "base_command_topic", p.base_command_topic);
  p.base_frame = robotText(nh, pnh, "base_frame", p.base_frame);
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
    if (list[i].getType() != XmlRpc::XmlRpcValue::TypeArray || list[i].size() != 2 ||
        list[i][0].getType() != XmlRpc::XmlRpcValue::TypeString ||
        list[i][1].getType() != XmlRpc::XmlRpcValue::TypeString) {
      throw std::invalid_argument("~collision_pairs/" + key + "[" + std::to_string(i) +
                                  "] must be [pattern A, pattern B]");
    }
    out.emplace_back(static_cast<std::string>(list[i][0]), static_cast<std::string>(list[i][1]));
  }
  return out;
}

}  // namespace

NodeParams loadNodeParams(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  NodeParams p;
  p.controller = st::ControllerParams::tiagoDefaults();
  readController(pnh, p.controller);
  readNode(nh, pnh, p);  // after the controller: obstacle_d_safety is checked against d_i
  // What is published is what was certified: the controller writes its rows over the
  // trajectory lead and checks the point q + qdot * lead (docs/controller.md).
  p.controller.command_horizon_s = p.trajectory_lead_s;
  p.controller.validate();
  readRobot(nh, pnh, p);
  std::string description_param;
  pnh.param<std::string>("robot_description_param", description_param, "/robot_description");
  if (!nh.getParam(description_param, p.urdf) || p.urdf.empty()) {
    throw std::invalid_argument("no URDF on " + description_param);
  }
  p.capsules = loadCapsules(pnh);
  p.pairs = st::expandPairPatterns(p.capsules, loadPatternPairs(pnh, "pairs"),
                                   loadPatternPairs(pnh, "exclude"));
  return p;
}

std::vector<TrajectoryGroup> resolveTrajectoryGroups(const NodeParams& params,
                                                     const std::vector<std::string>& dof_names,
                                                     const std::vector<bool>& active) {
  std::map<std::string, int> index;
  for (int i = 0; i < static_cast<int>(dof_names.size()); ++i) index[dof_names[i]] = i;
  std::map<std::string, std::string> owner;  // joint -> controller
  std::vector<TrajectoryGroup> groups;
  auto add = [&](const std::string& name, const std::vector<std::string>& joints) {
    TrajectoryGroup g;
    g.name = name;
    g.joints = joints;
    g.topic = params.command_topic;
    g.topic.replace(g.topic.find("{controller}"), 12, name);
    for (const auto& j : joints) {
      if (!index.count(j)) {
        throw std::invalid_argument("robot/controllers: joint " + j + " of " + name +
                                    " is not a joint of the controller (URDF / controlled_joints)");
      }
      if (index[j] < 3) {
        throw std::invalid_argument("robot/controllers: " + j + " of " + name +
                                    " is a base dof (the base is commanded by base_command_topic)");
      }
      if (owner.count(j)) {
        throw std::invalid_argument("robot/controllers: joint " + j + " is in both " + owner[j] +
                                    " and " + name);
      }
      owner[j] = name;
    }
    groups.push_back(g);
  };
  for (const auto& kv : params.controllers) add(kv.first, kv.second);
  for (const auto& kv : params.optional_controllers) {
    int moving = 0;
    for (const auto& j : kv.second) {
      auto it = index.find(j);
      if (it != index.end() && it->second < static_cast<int>(active.size()) && active[it->second]) {
        ++moving;
      }
    }
    if (moving == 0) continue;  // e.g. the head without use_head
    if (moving != static_cast<int>(kv.second.size())) {
      throw std::invalid_argument("robot/optional_controllers/" + kv.first +
                                  ": only some of its joints move in the QP");
    }
    add(kv.first, kv.second);
  }
  for (int i = 3; i < static_cast<int>(dof_names.size()) && i < static_cast<int>(active.size());
       ++i) {
    if (active[i] && !owner.count(dof_names[i])) {
      throw std::invalid_argument("joint " + dof_names[i] +
                                  " moves in the QP but no controller in robot/controllers "
                                  "commands it");
    }
  }
  return groups;
}

}  // namespace safe_teleop_bridge
