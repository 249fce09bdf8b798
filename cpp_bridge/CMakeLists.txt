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
find_package(fcl REQUIRED)  # Debian libfcl-dev 0.7

# eiquadprog (dense QP, Goldfarb-Idnani) from the cmeel wheel in the project's .venv
# (requirements/controller.txt). Only its include/ and lib/ are used: the whole cmeel.prefix must
# not go on CMAKE_PREFIX_PATH (its Boost 1.90 would shadow Debian's Boost, which roscpp uses).
get_filename_component(_bridge_real_dir "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
file(GLOB _cmeel_candidates
  "$ENV{VIRTUAL_ENV}/lib/python3*/site-packages/cmeel.prefix"
  "${_bridge_real_dir}/../.venv/lib/python3*/site-packages/cmeel.prefix")
set(SAFE_TELEOP_CMEEL_PREFIX "" CACHE PATH "cmeel.prefix that holds eiquadprog (auto when empty)")
set(_cmeel_hints ${SAFE_TELEOP_CMEEL_PREFIX} ${_cmeel_candidates})
find_path(EIQUADPROG_INCLUDE_DIR eiquadprog/eiquadprog-fast.hpp
  HINTS ${_cmeel_hints} PATH_SUFFIXES include NO_DEFAULT_PATH)
find_library(EIQUADPROG_LIBRARY eiquadprog
  HINTS ${_cmeel_hints} PATH_SUFFIXES lib NO_DEFAULT_PATH)
if(NOT EIQUADPROG_INCLUDE_DIR OR NOT EIQUADPROG_LIBRARY)
  message(FATAL_ERROR "eiquadprog not found: pip install -r requirements/controller.txt into "
                      ".venv, or set SAFE_TELEOP_CMEEL_PREFIX")
endif()
# Copy just eiquadprog's headers and library into the build tree: the cmeel include/ and lib/
# also hold Boost, urdfdom and console_bridge, which must not shadow Debian's (headers, RPATH).
set(_eiq_include "${CMAKE_CURRENT_BINARY_DIR}/eiquadprog_include")
set(_eiq_lib "${CMAKE_CURRENT_BINARY_DIR}/eiquadprog_lib")
file(COPY "${EIQUADPROG_INCLUDE_DIR}/eiquadprog" DESTINATION "${_eiq_include}")
file(COPY "${EIQUADPROG_LIBRARY}" DESTINATION "${_eiq_lib}")
get_filename_component(_eiq_name "${EIQUADPROG_LIBRARY}" NAME)
add_library(safe_teleop_eiquadprog SHARED IMPORTED)
set_target_properties(safe_teleop_eiquadprog PROPERTIES
  IMPORTED_LOCATION "${_eiq_lib}/${_eiq_name}"
  IMPORTED_NO_SONAME FALSE)
# Executables and the module find libeiquadprog.so at run time through their RPATH.
set(CMAKE_BUILD_RPATH "${_eiq_lib}")
set(CMAKE_INSTALL_RPATH "${_eiq_lib}")

# --- the ROS-free core -------------------------------------------------------------------
# An OBJECT library: every object file is linked into every binary that uses the core, so the
# task and constraint types that register themselves in their own file (src/stack/*.cpp,
# include/safe_teleop_core/stack/registry.hpp) are always there.
file(GLOB _stack_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/stack/*.cpp")
add_library(safe_teleop_core OBJECT
  src/urdf_joints.cpp
  src/kinematics.cpp
  src/collision.cpp
  src/qp.cpp
  src/controller_params.cpp
  src/controller.cpp
  src/shapes.cpp
  ${_stack_sources})
target_include_directories(safe_teleop_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${urdfdom_INCLUDE_DIRS})
target_include_directories(safe_teleop_core PRIVATE ${_eiq_include})
target_link_libraries(safe_teleop_core PUBLIC ${urdfdom_LIBRARIES} Eigen3::Eigen fcl
  safe_teleop_eiquadprog)
target_compile_options(safe_teleop_core PRIVATE -Wall -Wextra)

if(CATKIN_DEVEL_PREFIX)
  # --- catkin: the roscpp shell ----------------------------------------------------------
  set(_bridge_ros_deps roscpp std_msgs geometry_msgs sensor_msgs trajectory_msgs
      visualization_msgs shape_msgs std_srvs moveit_msgs safe_teleop_msgs tf2_ros)
  find_package(catkin REQUIRED COMPONENTS ${_bridge_ros_deps})
  catkin_package(CATKIN_DEPENDS ${_bridge_ros_deps})
  add_executable(safe_teleop_bridge_node src/bridge_node.cpp src/bridge/params.cpp
    src/bridge/obstacle_store.cpp src/bridge/control_loop.cpp src/bridge/markers.cpp
    src/bridge/status.cpp)
  target_include_directories(safe_teleop_bridge_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(safe_teleop_bridge_node safe_teleop_core ${catkin_LIBRARIES})
  add_dependencies(safe_teleop_bridge_node ${catkin_EXPORTED_TARGETS})
  # The install space carries libeiquadprog.so in <prefix>/lib and the installed node finds it
  # there ($ORIGIN/.. from lib/safe_teleop_bridge/), so it runs without this build folder.
  set_target_properties(safe_teleop_bridge_node PROPERTIES INSTALL_RPATH "$ORIGIN/..")
  install(TARGETS safe_teleop_bridge_node
    RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  install(FILES "${_eiq_lib}/${_eiq_name}" DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
  # The pybind11 module safe_teleop_core (replay, benchmarks) for the install space: built here
  # outside the devel space (the top-level CMake's build/python serves the source tree) and
  # installed beside the Python packages, finding libeiquadprog.so in <prefix>/lib.
  option(SAFE_TELEOP_INSTALL_PYMODULE "build and install the pybind11 module safe_teleop_core" ON)
  if(SAFE_TELEOP_INSTALL_PYMODULE)
    file(GLOB _pybind11_candidates
      "$ENV{VIRTUAL_ENV}/lib/python3*/site-packages/pybind11/share/cmake/pybind11"
      "${_bridge_real_dir}/../.venv/lib/python3*/site-packages/pybind11/share/cmake/pybind11")
    find_package(pybind11 2.12 CONFIG QUIET PATHS ${_pybind11_candidates} NO_DEFAULT_PATH)
    if(NOT pybind11_FOUND)
      find_package(pybind11 CONFIG REQUIRED)
    endif()
    pybind11_add_module(safe_teleop_core_py NO_EXTRAS python/safe_teleop_core_module.cpp)
    set_target_properties(safe_teleop_core_py PROPERTIES
      OUTPUT_NAME safe_teleop_core
      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/python
      INSTALL_RPATH "$ORIGIN/../..")
    target_link_libraries(safe_teleop_core_py PRIVATE safe_teleop_core)
    install(TARGETS safe_teleop_core_py LIBRARY DESTINATION ${CATKIN_GLOBAL_PYTHON_DESTINATION})
  endif()
else()
  # --- standalone: tests, benchmark, Python module --------------------------------------
  enable_testing()
  find_package(GTest REQUIRED)
  add_executable(test_core test/test_urdf_joints.cpp test/test_controller.cpp test/test_shapes.cpp)
  target_link_libraries(test_core safe_teleop_core GTest::gtest_main)
  # the live node's ROS-free parts (src/bridge/*.hpp without ROS headers)
  add_executable(test_bridge_parts test/test_bridge_safety_distance.cpp
    test/test_bridge_host_steal.cpp)
  target_include_directories(test_bridge_parts PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/bridge)
  target_link_libraries(test_bridge_parts GTest::gtest_main)
  include(GoogleTest)
  gtest_discover_tests(test_bridge_parts)
  set(SAFE_TELEOP_TIAGO_URDF "" CACHE FILEPATH "tiago_dual.urdf for the tests that load it")
  gtest_discover_tests(test_core
    PROPERTIES ENVIRONMENT "SAFE_TELEOP_TIAGO_URDF=${SAFE_TELEOP_TIAGO_URDF}")

  add_executable(bench_distance bench/bench_distance.cpp)
  target_link_libraries(bench_distance safe_teleop_core)

  # The module must match the ROS Python (Debian's /usr/bin/python3, or Noetic's python3).
  if(NOT PYTHON_EXECUTABLE)
    set(PYTHON_EXECUTABLE /usr/bin/python3)
  endif()
  # pybind11 >= 2.12 is needed for numpy 2 (Debian's 2.10 crashes on numpy 2 arrays): the pinned
  # wheel in .venv (requirements/controller.txt) comes first, the system one is the fallback.
  file(GLOB _pybind11_candidates
    "$ENV{VIRTUAL_ENV}/lib/python3*/site-packages/pybind11/share/cmake/pybind11"
    "${_bridge_real_dir}/../.venv/lib/python3*/site-packages/pybind11/share/cmake/pybind11")
  find_package(pybind11 2.12 CONFIG QUIET PATHS ${_pybind11_candidates} NO_DEFAULT_PATH)
  if(NOT pybind11_FOUND)
    find_package(pybind11 CONFIG REQUIRED)
  endif()
  message(STATUS "pybind11 ${pybind11_VERSION} from ${pybind11_DIR}")
  pybind11_add_module(safe_teleop_core_py python/safe_teleop_core_module.cpp)
  set_target_properties(safe_teleop_core_py PROPERTIES
    OUTPUT_NAME safe_teleop_core
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
  target_link_libraries(safe_teleop_core_py PRIVATE safe_teleop_core)
endif()
