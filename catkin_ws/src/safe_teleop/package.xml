<?xml version="1.0"?>
<package format="2">
  <name>safe_teleop</name>
  <version>0.1.0</version>
  <description>
    Safe bimanual teleoperation of a TIAGo++ with language-guided collision avoidance:
    the Python core library (no rospy), the rospy nodes, configuration and launch files.
  </description>
  <maintainer email="safe-teleop@example.org">safe_teleop maintainers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rospy</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>shape_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>moveit_msgs</depend>
  <depend>safe_teleop_msgs</depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <test_depend>rostest</test_depend>
</package>
