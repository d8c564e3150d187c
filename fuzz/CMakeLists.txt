# The case-loader fuzz target (docs/reliability.md). fuzz_replay runs it over the seed corpus and
# the regression inputs in every build (g++ included, as in CI); with ROTORAD_FUZZ (clang),
# fuzz_case is the libFuzzer executable (scripts/fuzz.sh runs it).
add_library(rotorad_fuzz_target STATIC fuzz_case.cpp)
target_link_libraries(rotorad_fuzz_target PUBLIC rotorad_sim rotorad_linear rotorad_trim rotorad_io rotorad_core)

add_executable(fuzz_replay replay_main.cpp)
target_link_libraries(fuzz_replay PRIVATE rotorad_fuzz_target)
add_test(NAME fuzz_replay COMMAND fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
set_tests_properties(fuzz_replay PROPERTIES LABELS "unit")

if(ROTORAD_FUZZ)
  add_executable(fuzz_case fuzz_case.cpp)
  target_link_libraries(fuzz_case PRIVATE rotorad_sim rotorad_linear rotorad_trim rotorad_io rotorad_core)
  target_link_options(fuzz_case PRIVATE -fsanitize=fuzzer)
  # a few seconds of fuzzing from the corpus, only in the fuzz build; new inputs go to the
  # build tree (libFuzzer writes into its first corpus directory), never into the sources
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz_new)
  add_test(NAME fuzz_case_smoke COMMAND fuzz_case -max_total_time=5 -timeout=10 -rss_limit_mb=4096
           -dict=${CMAKE_CURRENT_SOURCE_DIR}/toml.dict ${CMAKE_BINARY_DIR}/fuzz_new
           ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
endif()
