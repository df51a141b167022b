find_package(benchmark REQUIRED)
file(GLOB GRL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(grl_bench ${GRL_BENCH_SOURCES})
target_link_libraries(grl_bench PRIVATE grl benchmark::benchmark benchmark::benchmark_main)
target_include_directories(grl_bench PRIVATE ${CMAKE_SOURCE_DIR}/src)
# The reference experiment's own file is what Core_SarsaLearningStep runs.
target_compile_definitions(grl_bench PRIVATE GRL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Benchmarks of add-ons that compare against their library used directly.
if(TARGET PkgConfig::GRL_ODE)
  target_link_libraries(grl_bench PRIVATE PkgConfig::GRL_ODE)
  target_compile_definitions(grl_bench PRIVATE GRL_BENCH_BARE_ODE=1)
endif()
