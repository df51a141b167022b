# ZeroMQ communicators and the components that use them (manual appendices A.2, C, G.1, R.2), and
# the TCP environment server experiment/rpc/environment with its client environment/rpc.
#
# The RPC pair needs only POSIX sockets and is always built. The communicators need libzmq and
# cppzmq (Debian: libzmq3-dev, cppzmq-dev); GRL_WITH_ZEROMQ=OFF disables them.
option(GRL_WITH_ZEROMQ "Build the ZeroMQ add-on when libzmq and cppzmq are found" ON)

grl_addon_sources(${CMAKE_CURRENT_SOURCE_DIR}/src/rpc_environment.cpp)
# The Communicator interface is include/grl/communicators/communicator.h (other add-ons and the
# tests use it). The tests find out whether the add-on is built from the registry.

if(NOT GRL_WITH_ZEROMQ)
  message(STATUS "GRL add-on zeromq: disabled (GRL_WITH_ZEROMQ=OFF)")
  set_property(GLOBAL APPEND PROPERTY GRL_DISABLED_ADDONS zeromq)
  return()
endif()
find_package(cppzmq QUIET)
if(NOT cppzmq_FOUND)
  message(STATUS "GRL add-on zeromq: disabled (cppzmq/libzmq not found; install libzmq3-dev cppzmq-dev)")
  set_property(GLOBAL APPEND PROPERTY GRL_DISABLED_ADDONS zeromq)
  return()
endif()
message(STATUS "GRL add-on zeromq: enabled (libzmq ${ZeroMQ_VERSION})")
grl_addon_sources(${CMAKE_CURRENT_SOURCE_DIR}/src/zeromq_communicators.cpp
                  ${CMAKE_CURRENT_SOURCE_DIR}/src/communicator_components.cpp)
target_link_libraries(grl PRIVATE cppzmq)
