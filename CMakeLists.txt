# Top level: the C++ bridge's ROS-free core, its tests (ctest), benchmark and pybind11 module.
# The ROS side (messages, Python package, roscpp node) is built by catkin_make in catkin_ws/.
cmake_minimum_required(VERSION 3.10)
project(safe_teleop_workspace CXX)
enable_testing()
add_subdirectory(cpp_bridge)
