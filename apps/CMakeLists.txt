foreach(app grld grlq)
  add_executable(${app} ${app}.cpp)
  target_link_libraries(${app} PRIVATE grl CLI11::CLI11)
endforeach()

# The configurator (apps/grlc): JSON API library always, web server when cpp-httplib is found.
add_subdirectory(grlc)
