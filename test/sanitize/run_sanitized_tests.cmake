# Runs the ctest of the sanitized sub-build that build_sanitized.cmake made in WORK_DIR/build.
# Fails on the first ASan, UBSan or LeakSanitizer report (they make the test programs fail).
set(build "${WORK_DIR}/build")
if(NOT EXISTS "${build}/CTestTestfile.cmake")
  message(FATAL_ERROR "no sanitized build in ${build}: the test sanitized_build makes it")
endif()
string(TIMESTAMP start "%s")
execute_process(COMMAND "${CMAKE_COMMAND}" -E env
                        "ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1:detect_stack_use_after_return=1"
                        "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
                        ctest --test-dir "${build}" --output-on-failure -j2 --timeout 1500
                        -E "^find_package_consumer$"
                RESULT_VARIABLE rc)
string(TIMESTAMP finished "%s")
math(EXPR run_seconds "${finished} - ${start}")
message(STATUS "sanitized tests: ${run_seconds} s")
if(rc)
  message(FATAL_ERROR "the sanitized tests failed: ${rc}")
endif()
