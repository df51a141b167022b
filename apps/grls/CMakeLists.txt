# grls, the sweep runner. The expansion, execution and aggregation live in a small library that
# the tests link too; the MPI executor is built only when MPI is found.
add_library(grls_lib STATIC sweep.cpp run.cpp summary.cpp plot.cpp local.cpp)
target_include_directories(grls_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grls_lib PUBLIC grl PRIVATE yaml-cpp)

add_executable(grls grls.cpp mpi.cpp)
target_link_libraries(grls PRIVATE grls_lib grl CLI11::CLI11)
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  message(STATUS "grls: MPI executor enabled (${MPI_C_LIBRARIES})")
  target_compile_definitions(grls PRIVATE GRL_SWEEP_MPI=1)
  target_link_libraries(grls PRIVATE MPI::MPI_C)
else()
  message(STATUS "grls: MPI not found, building without the MPI executor (install libopenmpi-dev)")
endif()
