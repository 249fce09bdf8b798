<?xml version="1.0"?>
<package format="2">
  <name>moveit_msgs</name>
  <version>0.11.4</version>
  <description>
    Compatibility subset of moveit_msgs (CollisionObject only), built by safe_teleop where the
    system has no moveit_msgs. Byte-identical on the wire to moveit_msgs 0.11.x (ROS Noetic), so
    MoveIt's planning scene can listen to the same topic.
  </description>
  <maintainer email="safe-teleop@example.org">safe_teleop maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>shape_msgs</depend>
  <depend>object_recognition_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
