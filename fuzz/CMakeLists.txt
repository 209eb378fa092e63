# libFuzzer targets (LEGGO_FUZZ=ON, clang): the five YAML loaders and the
# CDR decoders, each run for a bounded time from its seed corpus by
# fuzz/run_fuzzer.sh (scripts/sanitize runs them in CI).
function(leggo_fuzzer name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE leggo_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

set(loaders robot gaits controller scenario plant)
set(index 1)
foreach(loader ${loaders})
  leggo_fuzzer(fuzz_${loader} fuzz_config.cpp)
  target_compile_definitions(fuzz_${loader} PRIVATE LEGGO_FUZZ_LOADER=${index})
  target_link_libraries(fuzz_${loader} PRIVATE leggo_config leggo_experiment)
  math(EXPR index "${index} + 1")
endforeach()
leggo_fuzzer(fuzz_cdr fuzz_cdr.cpp)
target_link_libraries(fuzz_cdr PRIVATE leggo_ros)

# One bounded run per target: LEGGO_FUZZ_SECONDS each (default 60).
set(LEGGO_FUZZ_SECONDS 60 CACHE STRING "seconds per fuzz target in the test run")
enable_testing()
foreach(target robot gaits controller scenario plant cdr)
  add_test(NAME fuzz.${target} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh
    $<TARGET_FILE:fuzz_${target}> ${target} ${LEGGO_FUZZ_SECONDS} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(fuzz.${target} PROPERTIES TIMEOUT 600)
endforeach()
