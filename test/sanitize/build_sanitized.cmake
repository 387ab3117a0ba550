# Configures SOURCE_DIR into WORK_DIR/build with LCCH_SANITIZE=ON (-fsanitize=address,undefined,
# -O1 -g1, CGAL assertions on) and builds, with -j2, the tests of LCCH_SANITIZED_TEST_GROUPS and,
# when FUZZER is true, the libFuzzer harness of test/fuzz: one sub-build for both, compiled by CXX
# (clang++ when it is installed: under ASan it compiles these tests in about half of g++'s time
# and memory). The examples are not built: lcch_segment alone takes minutes under ASan, and its
# runs on hostile files are tested in the main build (the reader it calls is fuzzed). The tests
# sanitized_tests and fuzz_read_and_segment run what this builds.
set(build "${WORK_DIR}/build")
# GROUPS: the main build's LCCH_SANITIZED_TEST_GROUPS, comma-separated.
string(REPLACE "," ";" groups "${GROUPS}")
string(TIMESTAMP start "%s")
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${build}"
                        -DCMAKE_CXX_COMPILER=${CXX}
                        -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1"
                        -DLCCH_SANITIZE=ON -DLCCH_BUILD_TESTS=ON -DLCCH_BUILD_EXAMPLES=OFF
                        -DLCCH_BUILD_FUZZERS=${FUZZER}
                        "-DLCCH_SANITIZED_TEST_GROUPS=${groups}"
                        -DLCCH_PSB_DATA_DIR=${WORK_DIR}/no_psb_data
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring the sanitized build failed: ${rc}")
endif()
set(targets lcch_all_tests)
if(FUZZER)
  list(APPEND targets fuzz_read_and_segment)
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${build}" -j2 --target ${targets} RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the sanitized tests failed: ${rc}")
endif()
string(TIMESTAMP built "%s")
math(EXPR build_seconds "${built} - ${start}")
message(STATUS "sanitized build (${CXX}): ${build_seconds} s")
