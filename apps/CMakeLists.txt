foreach(app grld grlq)
  add_executable(${app} ${app}.cpp)
  target_link_libraries(${app} PRIVATE grl CLI11::CLI11)
endforeach()

# Parameter studies (grls)
add_subdirectory(grls)
