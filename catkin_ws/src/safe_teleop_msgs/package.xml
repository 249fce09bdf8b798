<?xml version="1.0"?>
<package format="2">
  <name>safe_teleop_msgs</name>
  <version>0.1.0</version>
  <description>Messages and services of safe_teleop.</description>
  <maintainer email="safe-teleop@example.org">safe_teleop maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>moveit_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
