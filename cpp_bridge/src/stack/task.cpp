#include "safe_teleop_core/stack/task.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace safe_teleop {

namespace {

const std::string* findOption(const ControllerParams& p, const std::string& task,
                              const std::string& key) {
  auto it = p.task_options.find(task + "." + key);
  return it == p.task_options.end() ? nullptr : &it->second;
}

// "1 2 3", "[1, 2, 3]" or "1,2,3" -> numbers.
std::vector<double> numbers(const std::string& text, const std::string& what) {
  std::string cleaned = text;
  for (char& c : cleaned) {
    if (c == '[' || c == ']' || c == ',' || c == '(' || c == ')') c = ' ';
  }
  std::istringstream in(cleaned);
  std::vector<double> out;
  std::string token;
  while (in >> token) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(token, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != token.size() || !std::isfinite(v)) {
      throw std::invalid_argument("task option " + what + ": not a number: '" + text + "'");
    }
    out.push_back(v);
  }
  return out;
}

}  // namespace

double Task::option(const ControllerParams& p, const std::string& key, double fallback) const {
  const std::string* v = findOption(p, name_, key);
  if (!v) return fallback;
  const auto values = numbers(*v, name_ + "." + key);
  if (values.size() != 1) {
    throw std::invalid_argument("task option " + name_ + "." + key + " must be one number");
  }
  return values[0];
}

std::string Task::option(const ControllerParams& p, const std::string& key,
                         const std::string& fallback) const {
  const std::string* v = findOption(p, name_, key);
  return v ? *v : fallback;
}

Eigen::Vector3d Task::option(const ControllerParams& p, const std::string& key,
                             const Eigen::Vector3d& fallback) const {
  const std::string* v = findOption(p, name_, key);
  if (!v) return fallback;
  const auto values = numbers(*v, name_ + "." + key);
  if (values.size() != 3) {
    throw std::invalid_argument("task option " + name_ + "." + key + " must be 3 numbers");
  }
  return Eigen::Vector3d(values[0], values[1], values[2]);
}

}  // namespace safe_teleop
