// Registries of the stack's task and constraint types (ROS-free core).
//
// A type registers itself, by name, in its own source file:
//   SAFE_TELEOP_REGISTER_TASK("gaze", GazeTask(setup));
// and a configuration names it (ControllerParams::stack_levels / stack_constraints), so adding
// a type is one new file plus a configuration line. The core is an OBJECT library
// (cpp_bridge/CMakeLists.txt), so every registration is linked into every binary.
#pragma once

#include "safe_teleop_core/stack/context.hpp"

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace safe_teleop {

template <class Base>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Base>(const StackSetup&)>;

  static Registry& instance() {
    static Registry registry;
    return registry;
  }
  bool add(const std::string& name, Factory factory) {
    factories_[name] = std::move(factory);
    return true;
  }
  // Throws std::invalid_argument naming the known types when `name` is not one.
  std::unique_ptr<Base> make(const std::string& name, const StackSetup& setup) const {
    auto it = factories_.find(name);
    if (it == factories_.end()) {
      std::string known;
      for (const auto& kv : factories_) known += (known.empty() ? "" : ", ") + kv.first;
      throw std::invalid_argument("unknown stack type '" + name + "' (known: " + known + ")");
    }
    return it->second(setup);
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& kv : factories_) out.push_back(kv.first);
    return out;
  }

 private:
  std::map<std::string, Factory> factories_;
};

class Task;
class Constraint;
using TaskRegistry = Registry<Task>;
using ConstraintRegistry = Registry<Constraint>;

}  // namespace safe_teleop

#define SAFE_TELEOP_REGISTRY_CAT2(a, b) a##b
#define SAFE_TELEOP_REGISTRY_CAT(a, b) SAFE_TELEOP_REGISTRY_CAT2(a, b)
// EXPR: an expression of the type, built from `const StackSetup& setup`.
#define SAFE_TELEOP_REGISTER_TASK(NAME, EXPR)                                                 \
  static const bool SAFE_TELEOP_REGISTRY_CAT(safe_teleop_task_registered_, __LINE__) =        \
      ::safe_teleop::TaskRegistry::instance().add(                                            \
          NAME, [](const ::safe_teleop::StackSetup& setup) {                                  \
            return std::unique_ptr<::safe_teleop::Task>(new EXPR);                            \
          })
#define SAFE_TELEOP_REGISTER_CONSTRAINT(NAME, EXPR)                                           \
  static const bool SAFE_TELEOP_REGISTRY_CAT(safe_teleop_constraint_registered_, __LINE__) =  \
      ::safe_teleop::ConstraintRegistry::instance().add(                                      \
          NAME, [](const ::safe_teleop::StackSetup& setup) {                                  \
            return std::unique_ptr<::safe_teleop::Constraint>(new EXPR);                      \
          })
