cmake_minimum_required(VERSION 3.25)
project(grl VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRL_BUILD_TESTS "Build the test suite" ON)
option(GRL_BUILD_BENCH "Build the benchmarks" ON)
set(GRL_SANITIZE "" CACHE STRING "Sanitizers to enable (e.g. address,undefined or thread)")

# Bit-identical results across build types: no contraction into FMA, no fast-math.
add_compile_options(-ffp-contract=off -Wall -Wextra -Wno-unused-parameter)
if(GRL_SANITIZE)
  add_compile_options(-fsanitize=${GRL_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${GRL_SANITIZE})
endif()

# Fuzzing (docs/reliability.md, scripts/fuzz): libFuzzer harnesses in fuzz/. Needs clang; every
# object gets coverage instrumentation, the harnesses link libFuzzer.
option(GRL_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang only; see the fuzz preset)" OFF)
if(GRL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GRL_FUZZ=ON needs clang (e.g. CXX=clang++-14), found ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # PNG pictures of visualizer/file (src/visualizations/canvas.cpp)

# The library: core plus every component under src/. Components register themselves with one
# macro in their own .cpp file; globbing means adding a component never edits a list here.
file(GLOB_RECURSE GRL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
add_library(grl SHARED ${GRL_SOURCES})
target_include_directories(grl PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>)
target_link_libraries(grl PUBLIC Eigen3::Eigen Threads::Threads PRIVATE yaml-cpp ZLIB::ZLIB ${CMAKE_DL_LIBS})
target_precompile_headers(grl PRIVATE <Eigen/Core> <string> <vector> <memory>)

# Optional add-ons: each addons/<name>/CMakeLists.txt checks its dependency, reports, and adds
# its sources to the grl library (or builds its own module) with grl_addon_sources().
function(grl_addon_sources)
  target_sources(grl PRIVATE ${ARGN})
endfunction()
file(GLOB GRL_ADDON_DIRS LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/addons/*)
foreach(dir ${GRL_ADDON_DIRS})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# Profile-guided optimisation of libgrl (after the add-ons, which add sources to it).
include(cmake/pgo.cmake)

add_subdirectory(apps)

if(GRL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(GRL_FUZZ)
  add_subdirectory(fuzz)
endif()
