# The grl_env and grl_agent MEX functions (manual 9).
#   Octave: built with `mkoctfile --mex` (Debian: octave-dev, formerly liboctave-dev) into
#           <build>/matlab/grl_env.mex and grl_agent.mex; use them with addpath('<build>/matlab').
#   Matlab: built with Matlab's MEX headers and libraries (CMake's FindMatlab, matlab_add_mex) into
#           <build>/matlab/grl_env.mexa64 etc. when a Matlab installation is found.
option(GRL_WITH_MATLAB "Build the MEX interface for Octave and Matlab when found" ON)
if(NOT GRL_WITH_MATLAB)
  message(STATUS "GRL add-on matlab: disabled (GRL_WITH_MATLAB=OFF)")
  set_property(GLOBAL APPEND PROPERTY GRL_DISABLED_ADDONS matlab)
  return()
endif()

set(GRL_MEX_DIR ${CMAKE_BINARY_DIR}/matlab)
set(GRL_MEX_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/grl_env.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/grl_agent.cpp)
set(GRL_MEX_ANY OFF)

find_program(GRL_MKOCTFILE mkoctfile)
find_program(GRL_OCTAVE_CLI octave-cli)
if(GRL_MKOCTFILE)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  get_target_property(GRL_EIGEN_INCLUDE Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  set(GRL_OCT_MEX_FILES)
  foreach(src ${GRL_MEX_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    set(out ${GRL_MEX_DIR}/${name}.mex)
    add_custom_command(
      OUTPUT ${out}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${GRL_MEX_DIR}
      COMMAND ${CMAKE_COMMAND} -E env "CXXFLAGS=-std=c++20 -O2 -fPIC -ffp-contract=off"
              ${GRL_MKOCTFILE} --mex -o ${out} -I${CMAKE_SOURCE_DIR}/include -I${GRL_EIGEN_INCLUDE}
              -I${CMAKE_CURRENT_SOURCE_DIR}/src ${src} -L$<TARGET_FILE_DIR:grl> -lgrl
              -Wl,-rpath,$<TARGET_FILE_DIR:grl>
      DEPENDS ${src} ${CMAKE_CURRENT_SOURCE_DIR}/src/mex_common.h grl
      COMMENT "mkoctfile --mex ${name}"
      VERBATIM)
    list(APPEND GRL_OCT_MEX_FILES ${out})
  endforeach()
  add_custom_target(grl_mex_octave ALL DEPENDS ${GRL_OCT_MEX_FILES})
  set(GRL_MEX_ANY ON)
  message(STATUS "GRL add-on matlab: Octave MEX enabled (${GRL_MKOCTFILE})")
  if(GRL_BUILD_TESTS AND GRL_OCTAVE_CLI)
    enable_testing()
    add_test(NAME octave.grl_mex
      COMMAND ${GRL_OCTAVE_CLI} --no-gui --norc --quiet --eval
              "addpath('${GRL_MEX_DIR}'); addpath('${CMAKE_SOURCE_DIR}/tests/addons/octave'); cd('${CMAKE_SOURCE_DIR}'); test_grl_mex"
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(octave.grl_mex PROPERTIES TIMEOUT 300)
  endif()
else()
  message(STATUS "GRL add-on matlab: Octave MEX disabled (mkoctfile not found; install octave-dev)")
endif()

find_package(Matlab QUIET COMPONENTS MX_LIBRARY)
if(Matlab_FOUND)
  foreach(src ${GRL_MEX_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    matlab_add_mex(NAME ${name}_matlab SRC ${src} LINK_TO grl OUTPUT_NAME ${name})
    target_include_directories(${name}_matlab PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    set_target_properties(${name}_matlab PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GRL_MEX_DIR})
  endforeach()
  set(GRL_MEX_ANY ON)
  message(STATUS "GRL add-on matlab: Matlab MEX enabled (${Matlab_ROOT_DIR})")
else()
  message(STATUS "GRL add-on matlab: Matlab MEX disabled (no Matlab installation found)")
endif()
if(GRL_MEX_ANY)
  message(STATUS "GRL add-on matlab: enabled")
else()
  message(STATUS "GRL add-on matlab: disabled (neither mkoctfile nor Matlab found)")
endif()
