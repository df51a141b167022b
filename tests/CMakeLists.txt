find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable: every tests/**/*_test.cpp (tests mirror src/).
file(GLOB_RECURSE GRL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(grl_tests ${GRL_TEST_SOURCES} support/test_util.cpp support/alloc_counter.cpp)
target_include_directories(grl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(grl_tests PRIVATE grl GTest::gtest_main GTest::gmock)
target_compile_definitions(grl_tests PRIVATE
  GRL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  GRL_BIN_DIR="$<TARGET_FILE_DIR:grld>")
add_dependencies(grl_tests grld grlq)
gtest_discover_tests(grl_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  DISCOVERY_TIMEOUT 120
  PROPERTIES TIMEOUT 900)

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
