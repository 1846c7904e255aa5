# libFuzzer targets (clang, -DSNAKE_DC_BUILD_FUZZERS=ON; the whole build then carries ASan and
# UBSan): every file loader and the deserialization of every message type a process reads.
# `ctest` in the fuzz build runs each for SNAKE_DC_FUZZ_SECONDS from the committed seeds
# (corpus/<target>/, regression inputs included); a crash, leak, hang (> 5 s per input),
# sanitizer report or > 2 GiB fails it, leaving the input in the build folder's artifacts/.
set(SNAKE_DC_FUZZ_SECONDS 20 CACHE STRING "seconds each fuzz target runs under ctest")

add_custom_target(fuzzers)
function(snake_dc_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers ${name})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}/)
  add_test(NAME fuzz.${name}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
            LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0
            $<TARGET_FILE:${name}> -max_total_time=${SNAKE_DC_FUZZ_SECONDS} -timeout=5 -rss_limit_mb=2048
            -print_final_stats=1 -artifact_prefix=${artifacts} ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  file(MAKE_DIRECTORY ${work} ${artifacts})
endfunction()

snake_dc_add_fuzzer(fuzz_parameters LIBS snake_dc::controller)
snake_dc_add_fuzzer(fuzz_friction_offsets LIBS snake_dc::controller)
snake_dc_add_fuzzer(fuzz_launch_spec LIBS snake_dc::launch)
snake_dc_add_fuzzer(fuzz_module_calibration LIBS snake_dc::hal_core)
snake_dc_add_fuzzer(fuzz_world_config LIBS snake_dc::sim_core)
snake_dc_add_fuzzer(fuzz_experiment_config LIBS snake_dc::experiment)
snake_dc_add_fuzzer(fuzz_messages LIBS snake_dc::interfaces snake_dc::hal_core snake_dc::module_messages snake_dc::sim_core)
