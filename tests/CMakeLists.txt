find_package(GTest REQUIRED)
include(GoogleTest)

# Two test executables: grl_tests, every tests/**/*_test.cpp (tests mirror src/) except the
# end-to-end learning results in tests/learning/, which are grl_learning_tests (ctest label
# `learning`, the others carry `unit`), so that slow builds (sanitizers) can leave them out.
file(GLOB_RECURSE GRL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB_RECURSE GRL_LEARNING_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/learning/*_test.cpp)
list(REMOVE_ITEM GRL_TEST_SOURCES ${GRL_LEARNING_TEST_SOURCES})
# Add-ons this build leaves out (each addons/*/CMakeLists.txt that returns early says so), for the
# tests that check what only the full build has, e.g. that docs/reference.md is current.
get_property(GRL_DISABLED_ADDONS_LIST GLOBAL PROPERTY GRL_DISABLED_ADDONS)
if(GRL_DISABLED_ADDONS_LIST)
  list(REMOVE_DUPLICATES GRL_DISABLED_ADDONS_LIST)
endif()
string(REPLACE ";" " " GRL_DISABLED_ADDONS "${GRL_DISABLED_ADDONS_LIST}")
set_source_files_properties(apps/grlq_test.cpp PROPERTIES
  COMPILE_DEFINITIONS "GRL_DISABLED_ADDONS=\"${GRL_DISABLED_ADDONS}\"")
foreach(exe grl_tests grl_learning_tests)
  if(exe STREQUAL grl_tests)
    add_executable(${exe} ${GRL_TEST_SOURCES} support/test_util.cpp support/alloc_counter.cpp)
    set(label unit)
  else()
    add_executable(${exe} ${GRL_LEARNING_TEST_SOURCES} support/test_util.cpp support/alloc_counter.cpp)
    set(label learning)
  endif()
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(${exe} PRIVATE grl GTest::gtest_main GTest::gmock)
  # GoogleTest and Eigen are in nearly every test file; parsing them once per executable keeps the
  # test build (most of a fresh CI run) short.
  target_precompile_headers(${exe} PRIVATE <gtest/gtest.h> <Eigen/Core> <string> <vector> <memory>)
  target_compile_definitions(${exe} PRIVATE
    GRL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    GRL_BIN_DIR="$<TARGET_FILE_DIR:grld>")
  add_dependencies(${exe} grld grlq)
  gtest_discover_tests(${exe}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT 900 LABELS ${label})
endforeach()

# grlc's JSON API (apps/grlc), tested without a browser in tests/apps/grlc_api_test.cpp.
target_link_libraries(grl_tests PRIVATE grlc_api)
# Release vs Debug determinism (scripts/determinism, docs/reliability.md): enabled only when the
# bin directory of a second build is given, e.g.
#   cmake --preset release -DGRL_COMPARE_BIN_DIR=$PWD/build/dev/bin
set(GRL_COMPARE_BIN_DIR "" CACHE PATH "bin directory of another build to compare outputs with")
if(GRL_COMPARE_BIN_DIR)
  add_test(NAME determinism_between_builds
    COMMAND ${CMAKE_SOURCE_DIR}/scripts/determinism $<TARGET_FILE_DIR:grld> ${GRL_COMPARE_BIN_DIR})
  set_tests_properties(determinism_between_builds PROPERTIES TIMEOUT 1800)
endif()

# ThreadSanitizer run (tsan preset; docs/reliability.md): the threaded code - experiment/multi and
# agent/dyna with planning threads - in a small executable with only the components its tests
# use (they register themselves, so the sources are compiled in directly), ctest label `threads`.
if(GRL_SANITIZE MATCHES "thread")
  set(GRL_THREAD_SOURCES
    core/component.cpp core/configurable.cpp core/configuration.cpp core/errors.cpp
    core/expression.cpp core/io.cpp core/log.cpp core/pause.cpp core/text.cpp core/tree.cpp
    experiments/online_learning.cpp experiments/multi.cpp experiments/progress.cpp
    environments/modeled.cpp environments/pendulum.cpp environments/task.cpp environments/regulator.cpp
    agents/dyna.cpp agents/td.cpp
    policies/policy.cpp policies/q.cpp policies/random.cpp discretizers/uniform.cpp
    samplers/greedy.cpp samplers/ornstein_ohlenbeck.cpp
    projectors/projection.cpp projectors/tile_coding.cpp projectors/sample_ann.cpp
    representations/representation.cpp representations/linear.cpp representations/llr.cpp
    predictors/sarsa.cpp predictors/logged.cpp predictors/model.cpp traces/enumerated.cpp
    observation_models/observation_model.cpp observation_models/approximated.cpp
    signals/signal.cpp)
  list(TRANSFORM GRL_THREAD_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/src/)
  add_executable(grl_thread_tests ${GRL_THREAD_SOURCES}
    experiments/multi_test.cpp agents/dyna_threads_test.cpp support/test_util.cpp)
  target_include_directories(grl_thread_tests PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/include)
  target_link_libraries(grl_thread_tests PRIVATE
    Eigen3::Eigen Threads::Threads yaml-cpp ${CMAKE_DL_LIBS} GTest::gtest_main)
  target_compile_definitions(grl_thread_tests PRIVATE
    GRL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    GRL_BIN_DIR="$<TARGET_FILE_DIR:grld>")
  # Only the threaded tests; multi_test.cpp also has a test of ConfigTree::relocated.
  gtest_discover_tests(grl_thread_tests
    TEST_FILTER "MultiExperiment.*:DynaThreads.*"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT 900 LABELS threads)
endif()

# AddressSanitizer + UBSan run of the configuration language (fuzz preset, clang; CI; see
# docs/reliability.md): the core and misc tests on the objects of the fuzz harnesses (core and a
# set of components, fuzz/CMakeLists.txt) plus the components these tests use, ctest label
# `core-asan`. The test of every type name needs the whole registry and is left out here.
if(GRL_FUZZ)
  file(GLOB GRL_CORE_TEST_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/misc/*_test.cpp)
  list(FILTER GRL_CORE_TEST_SOURCES EXCLUDE REGEX "config_type_names_test")
  set(GRL_CORE_TEST_EXTRA misc/converter.cpp misc/random_generators.cpp misc/trigger.cpp
    policies/random.cpp environments/windy.cpp)
  list(TRANSFORM GRL_CORE_TEST_EXTRA PREPEND ${CMAKE_SOURCE_DIR}/src/)
  add_executable(grl_core_tests ${GRL_CORE_TEST_SOURCES} ${GRL_CORE_TEST_EXTRA}
    support/test_util.cpp support/alloc_counter.cpp $<TARGET_OBJECTS:grl_fuzz_objects>)
  target_include_directories(grl_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(grl_core_tests PRIVATE grl_fuzz_objects GTest::gtest_main GTest::gmock)
  target_compile_definitions(grl_core_tests PRIVATE
    GRL_SOURCE_DIR="${CMAKE_SOURCE_DIR}" GRL_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(grl_core_tests
    TEST_FILTER "*-ConfigDump.SampleConfigurationsReloadAndRebuildIdentically"  # every cfg/ type
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT 900 LABELS core-asan)
endif()

# Sweep runner (apps/grls): its tests use the expansion and statistics directly and run grls.
if(TARGET grls_lib)
  target_link_libraries(grl_tests PRIVATE grls_lib)
  add_dependencies(grl_tests grls)
endif()
