<?xml version="1.0"?>
<package format="2">
  <name>object_recognition_msgs</name>
  <version>0.4.2</version>
  <description>
    Compatibility subset of object_recognition_msgs (ObjectType only), built by safe_teleop
    where the system has no object_recognition_msgs. Wire-compatible with the ROS Noetic release.
  </description>
  <maintainer email="safe-teleop@example.org">safe_teleop maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
</package>
