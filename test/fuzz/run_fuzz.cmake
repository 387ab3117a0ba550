# Fuzzes test/fuzz/fuzz_read_and_segment.cpp, built with clang in the sanitized sub-build
# BUILD_DIR (the test sanitized_build), for SECONDS seconds starting from the corpus kept in
# test/fuzz/corpus (new inputs go to WORK_DIR/corpus, not into the repository). Any crash,
# sanitizer report, leak, timeout or out-of-memory fails, and the reproducer is left in
# WORK_DIR/artifacts/.
if(NOT CLANGXX OR NOT EXISTS "${CLANGXX}")
  message("fuzz: skipped, no clang++ (install clang and libclang-rt-14-dev)")
  return()
endif()
set(fuzzer "${BUILD_DIR}/test/fuzz/fuzz_read_and_segment")
if(NOT EXISTS "${fuzzer}")
  message(FATAL_ERROR "no fuzzer at ${fuzzer}: the test sanitized_build builds it")
endif()
file(MAKE_DIRECTORY "${WORK_DIR}/corpus" "${WORK_DIR}/artifacts")
execute_process(COMMAND "${CMAKE_COMMAND}" -E env "ASAN_OPTIONS=detect_leaks=1" "UBSAN_OPTIONS=print_stacktrace=1"
                        "TMPDIR=${WORK_DIR}"
                        "${fuzzer}"
                        -max_total_time=${SECONDS} -max_len=4096 -rss_limit_mb=2048 -timeout=30
                        -print_final_stats=1 -artifact_prefix=${WORK_DIR}/artifacts/
                        "${WORK_DIR}/corpus" "${SOURCE_DIR}/test/fuzz/corpus"
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "the fuzzer found a problem (exit ${rc}); reproducer in ${WORK_DIR}/artifacts/")
endif()
