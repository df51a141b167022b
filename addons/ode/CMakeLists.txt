# environment/ode: rigid-body scenes on the Open Dynamics Engine (double precision), scene files
# in XML (tinyxml2), expressions in muParser. Builds only when all three are found.
find_package(PkgConfig QUIET)
set(_grl_ode_reason "")
if(NOT PKG_CONFIG_FOUND)
  set(_grl_ode_reason "pkg-config not found")
else()
  pkg_check_modules(GRL_ODE QUIET IMPORTED_TARGET GLOBAL ode)
  pkg_check_modules(GRL_TINYXML2 QUIET IMPORTED_TARGET tinyxml2)
  pkg_check_modules(GRL_MUPARSER QUIET IMPORTED_TARGET muparser)
  if(NOT GRL_ODE_FOUND)
    set(_grl_ode_reason "ODE not found; install libode-dev")
  elseif(NOT GRL_TINYXML2_FOUND)
    set(_grl_ode_reason "tinyxml2 not found; install libtinyxml2-dev")
  elseif(NOT GRL_MUPARSER_FOUND)
    set(_grl_ode_reason "muParser not found; install libmuparser-dev")
  else()
    # The scene semantics assume double precision (the reference is built that way).
    include(CheckCXXSourceCompiles)
    set(CMAKE_REQUIRED_INCLUDES ${GRL_ODE_INCLUDE_DIRS})
    check_cxx_source_compiles("#include <ode/ode.h>
      #ifndef dDOUBLE
      #error single precision
      #endif
      int main() { return 0; }" GRL_ODE_DOUBLE)
    unset(CMAKE_REQUIRED_INCLUDES)
    if(NOT GRL_ODE_DOUBLE)
      set(_grl_ode_reason "ODE is not the double-precision build")
    endif()
  endif()
endif()

if(_grl_ode_reason)
  message(STATUS "GRL add-on ode: disabled (${_grl_ode_reason})")
  set_property(GLOBAL APPEND PROPERTY GRL_DISABLED_ADDONS ode)
  return()
endif()
message(STATUS "GRL add-on ode: enabled (ODE ${GRL_ODE_VERSION})")
grl_addon_sources(
  ${CMAKE_CURRENT_SOURCE_DIR}/scene.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/simulator.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ode_environment.cpp)
target_link_libraries(grl PRIVATE PkgConfig::GRL_ODE PkgConfig::GRL_TINYXML2 PkgConfig::GRL_MUPARSER)
target_include_directories(grl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/ode_environment.cpp TARGET_DIRECTORY grl APPEND PROPERTY
  COMPILE_DEFINITIONS GRL_ODE_SCENE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
