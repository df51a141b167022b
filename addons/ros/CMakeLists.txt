# ROS 1 add-on: communicator/ros (vectors over std_msgs/Float64MultiArray topics), so that
# agent/communicator and environment/communicator talk to ROS nodes, and grl_ros_agent, a node
# that runs a GRL agent for a remote environment. Debian: libroscpp-dev libstd-msgs-dev
# (+ python3-rosmaster for the test's master).
option(GRL_WITH_ROS "Build the ROS add-on when roscpp and std_msgs are found" ON)
if(NOT GRL_WITH_ROS)
  message(STATUS "GRL add-on ros: disabled (GRL_WITH_ROS=OFF)")
  set_property(GLOBAL APPEND PROPERTY GRL_DISABLED_ADDONS ros)
  return()
endif()
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(GRL_ROS QUIET roscpp std_msgs)
endif()
if(NOT GRL_ROS_FOUND)
  message(STATUS "GRL add-on ros: disabled (roscpp/std_msgs not found; install libroscpp-dev libstd-msgs-dev)")
  set_property(GLOBAL APPEND PROPERTY GRL_DISABLED_ADDONS ros)
  return()
endif()
message(STATUS "GRL add-on ros: enabled (roscpp ${GRL_ROS_roscpp_VERSION})")

# roscpp and its libraries are loaded only when a communicator/ros is configured: the bridge to
# them is a module of its own, next to libgrl, that communicator/ros opens on first use. ROS's
# message headers need C++17 (their allocator rebind is gone in C++20), so the module is compiled
# as C++17; libgrl keeps its command lines and does not link ROS.
grl_addon_sources(${CMAKE_CURRENT_SOURCE_DIR}/src/ros_communicator.cpp)
target_link_libraries(grl PRIVATE ${CMAKE_DL_LIBS})
add_library(grl_ros_bridge MODULE ${CMAKE_CURRENT_SOURCE_DIR}/src/ros_bridge.cpp)
set_target_properties(grl_ros_bridge PROPERTIES PREFIX "lib" CXX_STANDARD 17 CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})
target_compile_options(grl_ros_bridge PRIVATE ${GRL_ROS_CFLAGS_OTHER})
target_include_directories(grl_ros_bridge PRIVATE ${GRL_ROS_INCLUDE_DIRS})
target_link_libraries(grl_ros_bridge PRIVATE ${GRL_ROS_LINK_LIBRARIES})
# Built with libgrl, since libgrl loads it at run time rather than linking it.
add_dependencies(grl grl_ros_bridge)
include(GNUInstallDirs)
install(TARGETS grl_ros_bridge LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT python)

add_executable(grl_ros_agent ${CMAKE_CURRENT_SOURCE_DIR}/src/grl_ros_agent.cpp)
target_link_libraries(grl_ros_agent PRIVATE grl)

find_program(GRL_ROSMASTER rosmaster)
if(GRL_BUILD_TESTS)
  if(GRL_ROSMASTER)
    enable_testing()
    add_test(NAME ros.agent_node
      COMMAND bash ${CMAKE_SOURCE_DIR}/tests/addons/ros/ros_loop_test.sh ${GRL_ROSMASTER}
              $<TARGET_FILE:grld> $<TARGET_FILE:grl_ros_agent> ${CMAKE_SOURCE_DIR})
    set_tests_properties(ros.agent_node PROPERTIES TIMEOUT 180)
  else()
    message(STATUS "GRL add-on ros: test skipped (no rosmaster; install python3-rosmaster)")
  endif()
endif()
