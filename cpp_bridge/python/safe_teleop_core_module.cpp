// pybind11 module `safe_teleop_core`: the C++ core for simulation, replay, benchmarks and tests.
// The same Controller as the roscpp node (docs/architecture.md, rule 6).
// Units: m, rad, s; frame: world.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "safe_teleop_core/collision.hpp"
#include "safe_teleop_core/controller.hpp"
#include "safe_teleop_core/urdf_joints.hpp"

namespace py = pybind11;
using namespace safe_teleop;

namespace {

using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMatrixXi = Eigen::Matrix<long, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::vector<Eigen::Vector3d> toVertices(const RowMatrixXd& V) {
  if (V.cols() != 3) throw std::invalid_argument("vertices must be an N x 3 array");
  std::vector<Eigen::Vector3d> out;
  for (long i = 0; i < V.rows(); ++i) out.emplace_back(V(i, 0), V(i, 1), V(i, 2));
  return out;
}

std::vector<Eigen::Vector3i> toTriangles(const RowMatrixXi& F) {
  if (F.cols() != 3) throw std::invalid_argument("triangles must be an M x 3 array");
  std::vector<Eigen::Vector3i> out;
  for (long i = 0; i < F.rows(); ++i) {
    out.emplace_back(static_cast<int>(F(i, 0)), static_cast<int>(F(i, 1)),
                     static_cast<int>(F(i, 2)));
  }
  return out;
}

Eigen::Isometry3d toIsometry(const Eigen::Matrix4d& T) {
  if (!T.allFinite()) throw std::invalid_argument("pose is not finite");
  if ((T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9) {
    throw std::invalid_argument("pose must be a 4x4 homogeneous transform");
  }
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.matrix() = T;
  return out;
}

py::dict resultDict(const DistanceResult& d) {
  py::dict out;
  out["distance"] = d.distance;
  out["point_a"] = d.point_a;
  out["point_b"] = d.point_b;
  out["normal"] = d.normal;
  return out;
}

}  // namespace

PYBIND11_MODULE(safe_teleop_core, m) {
  m.doc() = "safe_teleop C++ core (no ROS): robot model, whole-body QP controller";

  py::class_<JointInfo>(m, "JointInfo")
      .def_readonly("name", &JointInfo::name)
      .def_readonly("type", &JointInfo::type)
      .def_readonly("lower", &JointInfo::lower)
      .def_readonly("upper", &JointInfo::upper)
      .def_readonly("velocity", &JointInfo::velocity)
      .def_readonly("effort", &JointInfo::effort)
      .def("__repr__", [](const JointInfo& j) { return "<JointInfo " + j.name + " " + j.type + ">"; });

  // std::invalid_argument becomes ValueError.
  m.def("joint_limits_from_urdf", &actuatedJointsFromUrdf, py::arg("urdf_xml"),
        "Actuated joints of a URDF string (urdfdom), sorted by name.");

  py::class_<CapsuleSpec>(m, "Capsule", "A capsule on a link: radius (m) around [p0, p1] (m, link frame).")
      .def(py::init([](const std::string& name, const std::string& link, const Eigen::Vector3d& p0,
                       const Eigen::Vector3d& p1, double radius) {
             CapsuleSpec c;
             c.name = name;
             c.link = link;
             c.p0 = p0;
             c.p1 = p1;
             c.radius = radius;
             return c;
           }),
           py::arg("name"), py::arg("link"), py::arg("p0"), py::arg("p1"), py::arg("radius"))
      .def_readwrite("name", &CapsuleSpec::name)
      .def_readwrite("link", &CapsuleSpec::link)
      .def_readwrite("p0", &CapsuleSpec::p0)
      .def_readwrite("p1", &CapsuleSpec::p1)
      .def_readwrite("radius", &CapsuleSpec::radius)
      .def("__repr__", [](const CapsuleSpec& c) { return "<Capsule " + c.name + " on " + c.link + ">"; });

  py::class_<ControllerParams>(m, "ControllerParams",
                               "Controller parameters (units in docs/controller.md).")
      .def(py::init([]() { return ControllerParams::tiagoDefaults(); }))
      .def_readwrite("controlled_joints", &ControllerParams::controlled_joints)
      .def_readwrite("use_base", &ControllerParams::use_base)
      .def_readwrite("use_head", &ControllerParams::use_head)
      .def_readwrite("left_ee_link", &ControllerParams::left_ee_link)
      .def_readwrite("right_ee_link", &ControllerParams::right_ee_link)
      .def_readwrite("weight_left", &ControllerParams::weight_left)
      .def_readwrite("weight_right", &ControllerParams::weight_right)
      .def_readwrite("orientation_weight", &ControllerParams::orientation_weight)
      .def_readwrite("gain_position", &ControllerParams::gain_position)
      .def_readwrite("gain_orientation", &ControllerParams::gain_orientation)
      .def_readwrite("max_position_error_m", &ControllerParams::max_position_error_m)
      .def_readwrite("max_orientation_error_rad", &ControllerParams::max_orientation_error_rad)
      .def_readwrite("damping_level1", &ControllerParams::damping_level1)
      .def_readwrite("hold_weight_scale", &ControllerParams::hold_weight_scale)
      .def_readwrite("posture_gain", &ControllerParams::posture_gain)
      .def_readwrite("posture_weight", &ControllerParams::posture_weight)
      .def_readwrite("posture_weight_base", &ControllerParams::posture_weight_base)
      .def_readwrite("damping_level2", &ControllerParams::damping_level2)
      .def_readwrite("q_nominal", &ControllerParams::q_nominal)
      .def_readwrite("velocity_scale", &ControllerParams::velocity_scale)
      .def_readwrite("position_margin", &ControllerParams::position_margin)
      .def_readwrite("base_linear_velocity_max", &ControllerParams::base_linear_velocity_max)
      .def_readwrite("base_angular_velocity_max", &ControllerParams::base_angular_velocity_max)
      .def_readwrite("avoidance", &ControllerParams::avoidance)
      .def_readwrite("d_influence_m", &ControllerParams::d_influence_m)
      .def_readwrite("d_safety_m", &ControllerParams::d_safety_m)
      .def_property(
          "self_d_safety_m",
          [](const ControllerParams& p) -> py::object {
            if (std::isnan(p.self_d_safety_m)) return py::none();
            return py::float_(p.self_d_safety_m);
          },
          [](ControllerParams& p, py::object v) {
            p.self_d_safety_m = v.is_none() ? std::numeric_limits<double>::quiet_NaN()
                                            : v.cast<double>();
          },
          "d_s of the robot's own pairs (m); None = d_safety_m")
      .def_readwrite("epsilon", &ControllerParams::epsilon)
      .def_readwrite("max_pairs", &ControllerParams::max_pairs)
      .def_readwrite("max_separation_velocity_mps",
                     &ControllerParams::max_separation_velocity_mps)
      .def_readwrite("violation_weight", &ControllerParams::violation_weight)
      .def_readwrite("max_recovery_depth_m", &ControllerParams::max_recovery_depth_m)
      .def_readwrite("command_horizon_s", &ControllerParams::command_horizon_s)
      .def_readwrite("command_check_tolerance_m", &ControllerParams::command_check_tolerance_m)
      .def_readwrite("max_joint_acceleration", &ControllerParams::max_joint_acceleration)
      .def_readwrite("max_feedforward_linear_mps", &ControllerParams::max_feedforward_linear_mps)
      .def_readwrite("max_feedforward_angular_radps",
                     &ControllerParams::max_feedforward_angular_radps)
      .def_readwrite("stack_levels", &ControllerParams::stack_levels,
                     "Task types per priority level, level 1 first (docs/controller.md, Stack).")
      .def_readwrite("stack_constraints", &ControllerParams::stack_constraints,
                     "Constraint types applied to every level, and certified_command.")
      .def_readwrite("qp_backend", &ControllerParams::qp_backend)
      .def_readwrite("task_options", &ControllerParams::task_options,
                     "Per-task options '<task>.<key>' -> text, e.g. {'gaze.gain': '2.0'}.")
      .def("validate", &ControllerParams::validate, "Raises ValueError naming the first bad value.");

  py::class_<PairInfo>(m, "PairInfo")
      .def_property_readonly("a", [](const PairInfo& p) { return p.a.str(); })
      .def_property_readonly("b", [](const PairInfo& p) { return p.b.str(); })
      .def_readonly("obstacle", &PairInfo::obstacle)
      .def_readonly("distance", &PairInfo::distance)
      .def_readonly("point_a", &PairInfo::point_a)
      .def_readonly("point_b", &PairInfo::point_b)
      .def_readonly("in_qp", &PairInfo::in_qp)
      .def_readonly("active", &PairInfo::active)
      .def("__repr__", [](const PairInfo& p) {
        return "<PairInfo " + p.a + "|" + p.b + " d=" + std::to_string(p.distance) + ">";
      });

  py::class_<StepResult>(m, "StepResult")
      .def_readonly("qdot", &StepResult::qdot)
      .def_readonly("status", &StepResult::status)
      .def_readonly("message", &StepResult::message)
      .def_readonly("qp_status", &StepResult::qp_status)
      .def_readonly("step_time_us", &StepResult::step_time_us)
      .def_readonly("kinematics_us", &StepResult::kinematics_us)
      .def_readonly("distances_us", &StepResult::distances_us)
      .def_readonly("qp1_us", &StepResult::qp1_us)
      .def_readonly("qp2_us", &StepResult::qp2_us)
      .def_readonly("step_cpu_us", &StepResult::step_cpu_us)
      .def_readonly("distance_queries", &StepResult::distance_queries)
      .def_readonly("min_self_distance_m", &StepResult::min_self_distance_m)
      .def_readonly("min_obstacle_distance_m", &StepResult::min_obstacle_distance_m)
      .def_readonly("constraint_rows", &StepResult::constraint_rows)
      .def_readonly("relaxed_rows", &StepResult::relaxed_rows)
      .def_readonly("dropped_pairs", &StepResult::dropped_pairs)
      .def_readonly("q_command", &StepResult::q_command)
      .def_readonly("command_horizon_s", &StepResult::command_horizon_s)
      .def_readonly("command_scale", &StepResult::command_scale)
      .def_readonly("min_command_margin_m", &StepResult::min_command_margin_m)
      .def_readonly("certify_us", &StepResult::certify_us)
      .def_readonly("active_pairs", &StepResult::active_pairs)
      .def_readonly("limiting_joints", &StepResult::limiting_joints)
      .def_readonly("pairs", &StepResult::pairs)
      .def_property_readonly("ok", [](const StepResult& r) { return r.status == "ok"; });

  py::class_<Controller>(m, "Controller",
                         "Whole-body QP velocity controller. q = [base_x, base_y, base_yaw, "
                         "controlled joints...] (see joint_names()).")
      .def(py::init([](const std::string& urdf_xml, const ControllerParams& params,
                       const std::vector<CapsuleSpec>& capsules,
                       const std::vector<std::pair<std::string, std::string>>& pairs) {
             return new Controller(urdf_xml, params, capsules, pairs);
           }),
           py::arg("urdf_xml"), py::arg("params"), py::arg("capsules") = std::vector<CapsuleSpec>(),
           py::arg("self_pairs") = std::vector<std::pair<std::string, std::string>>())
      .def("joint_names", &Controller::jointNames)
      .def_property_readonly("dof", &Controller::dof)
      .def_property_readonly("params", &Controller::params)
      .def("active_mask", &Controller::activeMask)
      .def("lower_limits", &Controller::lowerLimits)
      .def("upper_limits", &Controller::upperLimits)
      .def("velocity_limits", &Controller::velocityLimits)
      .def("nominal_posture", &Controller::nominalPosture)
      .def("link_names", [](const Controller& c) {
        std::vector<std::string> names;
        for (int i = 0; i < c.model().numLinks(); ++i) names.push_back(c.model().linkName(i));
        return names;
      })
      .def("set_reference",
           [](Controller& c, const std::string& arm, const Eigen::Matrix4d& T_world_ee,
              const Eigen::Matrix<double, 6, 1>& twist, bool engaged) {
             ArmReference r;
             r.T_world_ee = toIsometry(T_world_ee);
             r.twist = twist;
             r.engaged = engaged;
             c.setReference(arm, r);
           },
           py::arg("arm"), py::arg("T_world_ee"),
           py::arg("twist") = Eigen::Matrix<double, 6, 1>::Zero(), py::arg("engaged") = true,
           "arm 'left'|'right'; T_world_ee 4x4 (m); twist [v (m/s), w (rad/s)] world frame.")
      .def("hold", &Controller::holdArm, py::arg("arm"),
           "Hold an arm: an engaged arm holds its measured pose from the next step; a held arm "
           "keeps its hold (what the node does on a bad, jumped, stale or unresolvable reference).")
      .def("arm_engaged", &Controller::armEngaged, py::arg("arm"))
      .def("held_pose",
           [](const Controller& c, const std::string& arm) {
             return Eigen::Matrix4d(c.heldPose(arm).matrix());
           },
           py::arg("arm"), "The arm's current target T_world_ee (4x4): its hold when disengaged.")
      .def("clear_references", &Controller::clearReferences)
      .def("reset_motion", &Controller::resetMotion,
           "Forget the last commanded velocity: the acceleration bounds start from rest.")
      .def("set_obstacle",
           [](Controller& c, const std::string& id, const RowMatrixXd& V, const RowMatrixXi& F,
              py::object d_safety_m) {
             const double ds = d_safety_m.is_none() ? std::numeric_limits<double>::quiet_NaN()
                                                    : d_safety_m.cast<double>();
             c.setObstacle(id, toVertices(V), toTriangles(F), ds);
           },
           py::arg("id"), py::arg("vertices_world"), py::arg("triangles"),
           py::arg("d_safety_m") = py::none(),
           "Add or replace a convex obstacle: vertices N x 3 (m, world), triangles M x 3; "
           "d_safety_m: its own safety distance (m, in [0, d_influence_m)), None = the global.")
      .def("obstacle_d_safety", &Controller::obstacleSafetyDistance, py::arg("id"),
           "The safety distance (m) used for an obstacle: its own or the global d_safety_m.")
      .def("set_obstacle_excluded_capsules", &Controller::setObstacleExcludedCapsules,
           py::arg("id"), py::arg("patterns"),
           "Capsules the obstacle does not apply to: names matching these fnmatch patterns "
           "(e.g. the gripper for an object it may touch); [] = every capsule. set_obstacle "
           "clears it. ValueError on an unknown obstacle or a pattern matching no capsule.")
      .def("obstacle_excluded_capsules", &Controller::obstacleExcludedCapsules, py::arg("id"),
           "The capsule names the obstacle does not apply to ([] = it applies to all).")
      .def("remove_obstacle", &Controller::removeObstacle, py::arg("id"))
      .def("clear_obstacles", &Controller::clearObstacles)
      .def("obstacle_ids", &Controller::obstacleIds)
      .def("obstacle_mesh",
           [](const Controller& c, const std::string& id) {
             const ConvexObstacle* ob = c.obstacle(id);
             if (!ob) throw std::invalid_argument("no obstacle " + id);
             RowMatrixXd V(ob->vertices().size(), 3);
             RowMatrixXi F(ob->triangles().size(), 3);
             for (size_t i = 0; i < ob->vertices().size(); ++i) V.row(i) = ob->vertices()[i];
             for (size_t i = 0; i < ob->triangles().size(); ++i) {
               F.row(i) = ob->triangles()[i].cast<long>();
             }
             return py::make_tuple(V, F);
           },
           py::arg("id"), "(vertices N x 3, triangles M x 3) of an obstacle (world, m).")
      .def("set_avoidance", &Controller::setAvoidance, py::arg("on"))
      .def_property_readonly("avoidance", &Controller::avoidance)
      .def("set_use_base", &Controller::setUseBase, py::arg("on"))
      .def("step", &Controller::step, py::arg("q"), py::arg("dt"),
           py::call_guard<py::gil_scoped_release>(),
           "One control step at q (size dof) with period dt (s): a StepResult.")
      .def("link_pose",
           [](Controller& c, const Eigen::VectorXd& q, const std::string& link) {
             return Eigen::Matrix4d(c.linkPose(q, link).matrix());
           },
           py::arg("q"), py::arg("link"), "T_world_link (4x4) at q.")
      .def("link_jacobian",
           [](Controller& c, const Eigen::VectorXd& q, const std::string& link) {
             return Eigen::MatrixXd(c.linkJacobian(q, link));
           },
           py::arg("q"), py::arg("link"),
           "6 x dof [linear; angular] Jacobian of the link origin, world-aligned.")
      .def("stack_levels", [](const Controller& c) { return c.stack().levelNames(); },
           "Task types per level of the stack this controller runs.")
      .def("stack_constraints", [](const Controller& c) { return c.stack().constraintNames(); },
           "Constraint types (and certified_command) of the stack.")
      .def("qp_backend", [](const Controller& c) { return std::string(c.stack().backendName()); })
      .def("capsules", &Controller::capsules)
      .def("self_pairs", &Controller::selfPairs)
      .def("capsules_at",
           [](Controller& c, const Eigen::VectorXd& q) {
             py::list out;
             for (const auto& cw : c.capsulesAt(q)) {
               py::dict d;
               d["name"] = cw.name;
               d["link"] = cw.link;
               d["a"] = cw.a;
               d["b"] = cw.b;
               d["radius"] = cw.radius;
               out.append(d);
             }
             return out;
           },
           py::arg("q"), "World capsules at q: [{name, link, a, b, radius}].")
      .def("last_qp",
           [](const Controller& c, int level) {
             if (level < 1 || level > static_cast<int>(c.stack().levelNames().size())) {
               throw std::invalid_argument("level must be in 1..number of stack levels");
             }
             const QpProblem& p = c.lastQp(level);
             py::dict d;
             d["H"] = p.H;
             d["g"] = p.g;
             d["G"] = p.G;
             d["h"] = p.h;
             d["x"] = p.x;
             d["status"] = p.status;
             return d;
           },
           py::arg("level"),
           "The last QP of a level: min 0.5 x'Hx + g'x s.t. Gx <= h, and the solution x.");

  m.def("stack_task_types", []() { return TaskRegistry::instance().names(); },
        "Task types that a stack level may name.");
  m.def("stack_constraint_types",
        []() {
          auto names = ConstraintRegistry::instance().names();
          names.push_back("certified_command");
          return names;
        },
        "Constraint types that stack_constraints may name.");
  m.def("expand_pair_patterns", &expandPairPatterns, py::arg("capsules"), py::arg("patterns"),
        py::arg("exclude") = std::vector<std::pair<std::string, std::string>>(),
        "Self-collision pairs (capsule names) from [pattern A, pattern B] globs.");
  m.def("capsule_capsule_distance",
        [](const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, double ra,
           const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, double rb) {
          return resultDict(capsuleCapsuleDistance(a0, a1, ra, b0, b1, rb));
        },
        py::arg("a0"), py::arg("a1"), py::arg("ra"), py::arg("b0"), py::arg("b1"), py::arg("rb"),
        "Signed distance between two capsules (world): {distance, point_a, point_b, normal}.");
  m.def("capsule_convex_distance",
        [](const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, double r, const RowMatrixXd& V,
           const RowMatrixXi& F, bool libccd) {
          ConvexObstacle ob(toVertices(V), toTriangles(F));
          return resultDict(libccd ? ob.distanceToCapsuleLibccd(a0, a1, r)
                                   : ob.distanceToCapsule(a0, a1, r));
        },
        py::arg("a0"), py::arg("a1"), py::arg("radius"), py::arg("vertices"), py::arg("triangles"),
        py::arg("libccd") = false,
        "Signed distance capsule - convex polytope: {distance, point_a, point_b, normal}. "
        "libccd=True: libccd's GJK (FCL) where the controller uses its own (the reference).");
  m.def("solve_qp",
        [](const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& G,
           const Eigen::VectorXd& h) {
          DenseQpSolver s;
          Eigen::VectorXd x;
          const QpStatus st = s.solve(H, g, G, h, x);
          return py::make_tuple(x, std::string(qpStatusName(st)));
        },
        py::arg("H"), py::arg("g"), py::arg("G"), py::arg("h"),
        "min 0.5 x'Hx + g'x s.t. Gx <= h with the controller's solver: (x, status).");
}
