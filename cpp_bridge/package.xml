<?xml version="1.0"?>
<package format="2">
  <name>safe_teleop_bridge</name>
  <version>0.1.0</version>
  <description>
    The whole-body QP control bridge of safe_teleop: a ROS-free C++ core (Eigen, FCL, urdfdom),
    the roscpp node around it, and a pybind11 module of the core.
  </description>
  <maintainer email="safe-teleop@example.org">safe_teleop maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>std_srvs</depend>
  <depend>shape_msgs</depend>
  <depend>moveit_msgs</depend>
  <depend>safe_teleop_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>urdfdom</depend>
  <depend>eigen</depend>
</package>
