cmake_minimum_required(VERSION 3.10)
project(safe_teleop)
find_package(catkin REQUIRED COMPONENTS rospy safe_teleop_msgs)
catkin_python_setup()
catkin_package(CATKIN_DEPENDS rospy safe_teleop_msgs)
file(GLOB NODE_SCRIPTS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*)
if(NODE_SCRIPTS)
catkin_install_python(PROGRAMS ${NODE_SCRIPTS}
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()
# The install space holds what the nodes and the CLI read through safe_teleop.resources
# (<prefix>/share/safe_teleop, beside the package.xml catkin_package installs): config (incl.
# the rviz config), launch files, the replay scenes.
install(DIRECTORY config launch scenes DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# The CLI (`safe-teleop doctor`, `safe-teleop replay ...`) on the install space's PATH. Plain
# install(PROGRAMS): catkin_install_python would also put a wrapper into the devel space's bin/,
# ahead of the .venv's safe-teleop there.
install(PROGRAMS bin/safe-teleop DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
