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

# Sweep runner (apps/grls): its tests use the expansion and statistics directly and run grls.
if(TARGET grls_lib)
  target_link_libraries(grl_tests PRIVATE grls_lib)
  add_dependencies(grl_tests grls)
endif()
