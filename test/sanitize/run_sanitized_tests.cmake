# Configures SOURCE_DIR into WORK_DIR/build with LCCH_SANITIZE=ON (-fsanitize=address,undefined,
# -O1 -g1, CGAL assertions on), builds the tests of LCCH_SANITIZED_TEST_GROUPS with -j2 and runs
# their ctest. The examples are not built: lcch_segment alone takes about 5 min under ASan, and
# its runs on hostile files are tested in the main build (the reader it calls is fuzzed).
# Fails on the first ASan, UBSan or LeakSanitizer report (they make the test programs fail).
set(build "${WORK_DIR}/build")
# GROUPS: the main build's LCCH_SANITIZED_TEST_GROUPS, comma-separated.
string(REPLACE "," ";" groups "${GROUPS}")
string(TIMESTAMP start "%s")
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${build}"
                        -DCMAKE_CXX_COMPILER=${CXX}
                        -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1"
                        -DLCCH_SANITIZE=ON -DLCCH_BUILD_TESTS=ON -DLCCH_BUILD_EXAMPLES=OFF
                        "-DLCCH_SANITIZED_TEST_GROUPS=${groups}"
                        -DLCCH_PSB_DATA_DIR=${WORK_DIR}/no_psb_data
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring the sanitized build failed: ${rc}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${build}" -j2 --target lcch_all_tests
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the sanitized tests failed: ${rc}")
endif()
string(TIMESTAMP built "%s")
math(EXPR build_seconds "${built} - ${start}")
message(STATUS "sanitized build: ${build_seconds} s")
execute_process(COMMAND "${CMAKE_COMMAND}" -E env
                        "ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1:detect_stack_use_after_return=1"
                        "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
                        ctest --test-dir "${build}" --output-on-failure -j2 --timeout 1500
                        -E "^find_package_consumer$"
                RESULT_VARIABLE rc)
string(TIMESTAMP finished "%s")
math(EXPR run_seconds "${finished} - ${built}")
message(STATUS "sanitized tests: ${run_seconds} s")
if(rc)
  message(FATAL_ERROR "the sanitized tests failed: ${rc}")
endif()
