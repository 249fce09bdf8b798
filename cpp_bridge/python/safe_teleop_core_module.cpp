// pybind11 module `safe_teleop_core`: the C++ core for simulation, replay, benchmarks and tests.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "safe_teleop_core/urdf_joints.hpp"

namespace py = pybind11;

PYBIND11_MODULE(safe_teleop_core, m) {
  m.doc() = "safe_teleop C++ core (no ROS): robot model, whole-body QP controller";

  py::class_<safe_teleop::JointInfo>(m, "JointInfo")
      .def_readonly("name", &safe_teleop::JointInfo::name)
      .def_readonly("type", &safe_teleop::JointInfo::type)
      .def_readonly("lower", &safe_teleop::JointInfo::lower)
      .def_readonly("upper", &safe_teleop::JointInfo::upper)
      .def_readonly("velocity", &safe_teleop::JointInfo::velocity)
      .def_readonly("effort", &safe_teleop::JointInfo::effort)
      .def("__repr__", [](const safe_teleop::JointInfo& j) {
        return "<JointInfo " + j.name + " " + j.type + ">";
      });

  // std::invalid_argument becomes ValueError.
  m.def("joint_limits_from_urdf", &safe_teleop::actuatedJointsFromUrdf, py::arg("urdf_xml"),
        "Actuated joints of a URDF string (urdfdom), sorted by name.");
}
