# The libFuzzer harness, built with clang (configure with -DCMAKE_CXX_COMPILER=clang++
# -DLCCH_BUILD_FUZZERS=ON; the fuzz_read_and_segment test does it in a sub-build).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LCCH_BUILD_FUZZERS needs clang++ (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
endif()
add_executable(fuzz_read_and_segment fuzz_read_and_segment.cpp)
target_link_libraries(fuzz_read_and_segment PRIVATE CGAL::LCCH_segmentation)
# Line tables are all a report's stack trace needs, and full debug information makes this
# translation unit markedly slower to compile.
target_compile_options(fuzz_read_and_segment PRIVATE -fsanitize=fuzzer,address,undefined
                       -fno-sanitize-recover=all -fno-omit-frame-pointer -gline-tables-only -O1)
target_link_options(fuzz_read_and_segment PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
