# libFuzzer harnesses (GRL_FUZZ=ON; built and run by scripts/fuzz, see docs/reliability.md).
#   grl_fuzz_config  YAML loading, references, expressions, instantiation, write-back
#   grl_fuzz_csv     importer/csv
foreach(name config csv)
  add_executable(grl_fuzz_${name} ${name}_fuzz.cpp)
  target_include_directories(grl_fuzz_${name} PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(grl_fuzz_${name} PRIVATE grl)
  target_link_options(grl_fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
