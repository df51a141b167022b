# Profile-guided optimisation of libgrl (GCC), docs/performance.md, eleventh round.
#
# With GRL_PGO (on by default for Release builds with GCC, without sanitizers), building libgrl
# first builds an instrumented copy of it and grld in build/<preset>/pgo/build, runs the training
# experiments of cmake/pgo_train.cmake with it, and then compiles each of libgrl's sources with
# the counts its copy recorded (-fprofile-use). Profiles change only how the code is laid out,
# inlined and unrolled, not what it computes (no fast-math, no contraction into FMA): the outputs
# are the same as without GRL_PGO. Each object depends on a stamp of its own profile, which the
# training step touches only when that profile changed, so that editing one source recompiles
# that source (twice: instrumented and optimised) and retrains, but not the whole library.
#
# GRL_PGO_LTO (on by default with GRL_PGO) links the optimised libgrl with link-time
# optimisation as well. GRL_PGO_GENERATE is for the instrumented build only: it names the directory the profiles go
# to.

set(GRL_PGO_GENERATE "" CACHE PATH "Internal (the training build of GRL_PGO): instrument libgrl, writing profiles to this directory")
mark_as_advanced(GRL_PGO_GENERATE)

set(_grl_pgo_default OFF)
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT GRL_SANITIZE
   AND NOT GRL_FUZZ AND NOT GRL_PGO_GENERATE)
  set(_grl_pgo_default ON)
endif()
option(GRL_PGO "Optimise libgrl with profiles from training runs of an instrumented copy (GCC, Release)" ${_grl_pgo_default})

if(GRL_PGO_GENERATE)
  # Profiles are named after the objects' paths below the build directory, so that the optimised
  # build, in another directory, finds them.
  target_compile_options(grl PRIVATE -fprofile-generate=${GRL_PGO_GENERATE} -fprofile-update=single
                                     -fprofile-prefix-path=${CMAKE_BINARY_DIR})
  target_link_options(grl PRIVATE -fprofile-generate)
  return()
endif()
if(NOT GRL_PGO)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  message(FATAL_ERROR "GRL_PGO needs GCC (found ${CMAKE_CXX_COMPILER_ID}); configure with -DGRL_PGO=OFF")
endif()

set(_grl_pgo_dir ${CMAKE_BINARY_DIR}/pgo)
set(_grl_pgo_profiles ${_grl_pgo_dir}/profile)

# Every source of libgrl and its object's path below the build directory (the profile's name is
# that path with '/' as '#'; the stamp keeps the '/').
get_target_property(_grl_sources grl SOURCES)
set(_grl_pgo_stamps "")
set(_grl_pgo_names "")
foreach(src IN LISTS _grl_sources)
  if(NOT src MATCHES "\\.(cpp|cc|cxx)$")
    continue()
  endif()
  get_filename_component(abs "${src}" ABSOLUTE BASE_DIR "${CMAKE_SOURCE_DIR}")
  file(RELATIVE_PATH rel "${CMAKE_SOURCE_DIR}" "${abs}")
  if(rel MATCHES "^\\.\\.")
    continue()  # outside the source tree: CMake names such objects differently; left unprofiled
  endif()
  set(name "CMakeFiles/grl.dir/${rel}")
  list(APPEND _grl_pgo_names "${name}")
  set(stamp "${_grl_pgo_dir}/stamps/${name}.stamp")
  list(APPEND _grl_pgo_stamps "${stamp}")
  set_property(SOURCE "${abs}" APPEND PROPERTY OBJECT_DEPENDS "${stamp}")
endforeach()
list(JOIN _grl_pgo_names "\n" _grl_pgo_names_text)
file(WRITE ${_grl_pgo_dir}/objects.txt "${_grl_pgo_names_text}\n")

set(_grl_pgo_args -G "${CMAKE_GENERATOR}" -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
    "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DCMAKE_CXX_FLAGS_RELEASE=${CMAKE_CXX_FLAGS_RELEASE}"
    -DGRL_PGO=OFF -DGRL_PGO_GENERATE=${_grl_pgo_dir}/raw -DGRL_BUILD_TESTS=OFF -DGRL_BUILD_BENCH=OFF)
foreach(opt GRL_WITH_PYTHON GRL_WITH_MATLAB GRL_WITH_ROS GRL_WITH_ZEROMQ)
  if(DEFINED ${opt})
    list(APPEND _grl_pgo_args -D${opt}=${${opt}})
  endif()
endforeach()
string(REPLACE ";" "|" _grl_pgo_args_joined "${_grl_pgo_args}")

add_custom_target(grl_pgo_profiles
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DPGO_DIR=${_grl_pgo_dir}
          "-DCONFIGURE_ARGS=${_grl_pgo_args_joined}" -P ${CMAKE_SOURCE_DIR}/cmake/pgo_train.cmake
  BYPRODUCTS ${_grl_pgo_stamps}
  COMMENT "Profile-guided optimisation: instrumented libgrl and its training runs (build/.../pgo)"
  USES_TERMINAL VERBATIM)
add_dependencies(grl grl_pgo_profiles)

# With the profiles, link-time optimisation lets the speculative devirtualisation and inlining
# that the counts suggest cross source files (the learning step calls through the projector,
# representation, trace and environment interfaces, each in a file of its own).
option(GRL_PGO_LTO "Link libgrl with link-time optimisation as well (GRL_PGO builds)" ON)
if(GRL_PGO_LTO)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT _grl_ipo OUTPUT _grl_ipo_output LANGUAGES CXX)
  if(_grl_ipo)
    set_property(TARGET grl PROPERTY INTERPROCEDURAL_OPTIMIZATION ON)
  else()
    message(STATUS "GRL_PGO_LTO: link-time optimisation not supported here (${_grl_ipo_output})")
  endif()
endif()

target_compile_options(grl PRIVATE -fprofile-use=${_grl_pgo_profiles} -fprofile-partial-training
                                   -fprofile-prefix-path=${CMAKE_BINARY_DIR} -Wno-missing-profile)
# ccache would not see the profiles behind -fprofile-prefix-path: compile libgrl without it.
set_target_properties(grl PROPERTIES CXX_COMPILER_LAUNCHER "" C_COMPILER_LAUNCHER "")
message(STATUS "GRL_PGO: libgrl is optimised with profiles from ${_grl_pgo_dir}")
