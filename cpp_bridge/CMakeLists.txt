# safe_teleop_bridge: built two ways from this one file.
#  * by catkin_make (catkin_ws/src/safe_teleop_bridge links here): the core and the roscpp node;
#  * by the top-level CMakeLists.txt (standalone): the core, its gtest tests (ctest), the
#    benchmark and the pybind11 module `safe_teleop_core`.
cmake_minimum_required(VERSION 3.10)
project(safe_teleop_bridge CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)

# --- the ROS-free core -------------------------------------------------------------------
add_library(safe_teleop_core STATIC
  src/urdf_joints.cpp)
target_include_directories(safe_teleop_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${urdfdom_INCLUDE_DIRS})
target_link_libraries(safe_teleop_core PUBLIC ${urdfdom_LIBRARIES} Eigen3::Eigen)
target_compile_options(safe_teleop_core PRIVATE -Wall -Wextra)

if(CATKIN_DEVEL_PREFIX)
  # --- catkin: the roscpp shell ----------------------------------------------------------
  find_package(catkin REQUIRED COMPONENTS roscpp)
  catkin_package()
else()
  # --- standalone: tests, benchmark, Python module --------------------------------------
  enable_testing()
  find_package(GTest REQUIRED)
  add_executable(test_core test/test_urdf_joints.cpp)
  target_link_libraries(test_core safe_teleop_core GTest::gtest_main)
  include(GoogleTest)
  set(SAFE_TELEOP_TIAGO_URDF "" CACHE FILEPATH "tiago_dual.urdf for the tests that load it")
  gtest_discover_tests(test_core
    PROPERTIES ENVIRONMENT "SAFE_TELEOP_TIAGO_URDF=${SAFE_TELEOP_TIAGO_URDF}")

  # The module must match the ROS Python (Debian's /usr/bin/python3, or Noetic's python3).
  if(NOT PYTHON_EXECUTABLE)
    set(PYTHON_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(pybind11 CONFIG REQUIRED)
  pybind11_add_module(safe_teleop_core_py python/safe_teleop_core_module.cpp)
  set_target_properties(safe_teleop_core_py PROPERTIES
    OUTPUT_NAME safe_teleop_core
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
  target_link_libraries(safe_teleop_core_py PRIVATE safe_teleop_core)
endif()
