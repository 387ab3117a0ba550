# Builds test/fuzz/fuzz_read_and_segment.cpp with CLANGXX in WORK_DIR/build, then fuzzes it for
# SECONDS seconds starting from the corpus kept in test/fuzz/corpus (new inputs go to
# WORK_DIR/corpus, not into the repository). Any crash, sanitizer report, leak, timeout or
# out-of-memory fails, and the reproducer is left in WORK_DIR/artifacts/.
if(NOT CLANGXX OR NOT EXISTS "${CLANGXX}")
  message("fuzz: skipped, no clang++ (install clang and libclang-rt-14-dev)")
  return()
endif()
set(build "${WORK_DIR}/build")
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${build}"
                        -DCMAKE_CXX_COMPILER=${CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
                        "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g"
                        -DLCCH_BUILD_FUZZERS=ON -DLCCH_BUILD_TESTS=OFF -DLCCH_BUILD_EXAMPLES=OFF
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring the fuzzer failed: ${rc}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${build}" --target fuzz_read_and_segment RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the fuzzer failed: ${rc}")
endif()
file(MAKE_DIRECTORY "${WORK_DIR}/corpus" "${WORK_DIR}/artifacts")
execute_process(COMMAND "${CMAKE_COMMAND}" -E env "ASAN_OPTIONS=detect_leaks=1" "UBSAN_OPTIONS=print_stacktrace=1"
                        "TMPDIR=${WORK_DIR}"
                        "${build}/test/fuzz/fuzz_read_and_segment"
                        -max_total_time=${SECONDS} -max_len=4096 -rss_limit_mb=2048 -timeout=30
                        -print_final_stats=1 -artifact_prefix=${WORK_DIR}/artifacts/
                        "${WORK_DIR}/corpus" "${SOURCE_DIR}/test/fuzz/corpus"
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "the fuzzer found a problem (exit ${rc}); reproducer in ${WORK_DIR}/artifacts/")
endif()
