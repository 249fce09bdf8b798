cmake_minimum_required(VERSION 3.10)
project(safe_teleop_msgs)
find_package(catkin REQUIRED COMPONENTS
  message_generation std_msgs geometry_msgs sensor_msgs moveit_msgs)
add_message_files(FILES
  CartesianReference.msg
  ObstacleCommand.msg
  SegmentedObject.msg
  SegmentedObjectArray.msg
  ControllerStatus.msg)
add_service_files(FILES GetCollisionObjects.srv LookAgain.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs moveit_msgs)
catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs sensor_msgs moveit_msgs)
