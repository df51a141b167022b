foreach(app grld grlq)
  add_executable(${app} ${app}.cpp)
  target_link_libraries(${app} PRIVATE grl CLI11::CLI11)
endforeach()

# The configurator (apps/grlc): JSON API library always, web server when cpp-httplib is found.
# enable_testing here so that ctest finds apps/grlc's browser test.
if(GRL_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(grlc)

# Parameter studies (grls)
add_subdirectory(grls)
