# libFuzzer harnesses (GRL_FUZZ=ON, clang; built and run by scripts/fuzz, see docs/reliability.md).
#   grl_fuzz_config  YAML loading, references, expressions, instantiation, write-back
#   grl_fuzz_csv     importer/csv
# They are built from the core and a representative set of components compiled in directly (the
# components register themselves), not from the whole library, so that the fuzz build stays small:
# the configuration language is the same whatever types exist, and the seed configurations from
# cfg/ that use only these types instantiate completely.
set(GRL_FUZZ_SOURCES
  core/component.cpp core/configurable.cpp core/configuration.cpp core/errors.cpp
  core/expression.cpp core/io.cpp core/log.cpp core/pause.cpp core/text.cpp core/tree.cpp
  misc/csv.cpp signals/signal.cpp
  experiments/online_learning.cpp experiments/multi.cpp experiments/progress.cpp
  environments/modeled.cpp environments/pendulum.cpp environments/task.cpp environments/regulator.cpp
  agents/td.cpp policies/policy.cpp policies/q.cpp discretizers/uniform.cpp samplers/greedy.cpp
  projectors/projection.cpp projectors/tile_coding.cpp
  representations/representation.cpp representations/linear.cpp
  predictors/sarsa.cpp predictors/logged.cpp traces/enumerated.cpp)
list(TRANSFORM GRL_FUZZ_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/src/)
add_library(grl_fuzz_objects OBJECT ${GRL_FUZZ_SOURCES})
target_include_directories(grl_fuzz_objects PUBLIC ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(grl_fuzz_objects PUBLIC Eigen3::Eigen Threads::Threads yaml-cpp ${CMAKE_DL_LIBS})
foreach(name config csv)
  add_executable(grl_fuzz_${name} ${name}_fuzz.cpp $<TARGET_OBJECTS:grl_fuzz_objects>)
  target_link_libraries(grl_fuzz_${name} PRIVATE grl_fuzz_objects)
  target_link_options(grl_fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
