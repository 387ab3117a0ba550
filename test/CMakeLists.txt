# Test suite: Catch2 2.13, one executable per stage group to keep translation units few.
find_package(Catch2 2 REQUIRED)
include(Catch)

# clang++ (optional): the libFuzzer harness needs it, and the sanitized tests and the header
# check are built with it when it is there, in about half of g++'s time.
find_program(LCCH_CLANGXX NAMES clang++ clang++-14)
if(LCCH_CLANGXX)
  set(lcch_check_cxx ${LCCH_CLANGXX})
else()
  set(lcch_check_cxx ${CMAKE_CXX_COMPILER})
endif()

add_library(lcch_catch_main OBJECT test_main.cpp)
target_link_libraries(lcch_catch_main PUBLIC Catch2::Catch2)
if(LCCH_SANITIZE)
  # Catch2's own main is not what the sanitizers check (75 s to compile instrumented).
  target_compile_options(lcch_catch_main PRIVATE -fno-sanitize=all)
endif()

# lcch_add_test(<name> <sources...>): an executable linked with the package, registered in CTest.
function(lcch_add_test name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:lcch_catch_main>)
  target_link_libraries(${name} PRIVATE CGAL::LCCH_segmentation Catch2::Catch2)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/benchmark)
  target_compile_definitions(${name} PRIVATE
    LCCH_PSB_DATA_DIR="${LCCH_PSB_DATA_DIR}"
    LCCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(${name} PROPERTIES TIMEOUT 900)
endfunction()

set(LCCH_PSB_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data/psb" CACHE PATH
    "Princeton Segmentation Benchmark folder (off/, seg/); tests that need it skip when absent")

# The sanitized sub-build (LCCH_SANITIZE) builds only the groups that drive the package's entry
# points and its bad-input contract: one CGAL-heavy translation unit takes minutes under ASan
# (test_pipeline: 6 min to compile and 7.6 min to run on a 2-core CI machine).
set(LCCH_SANITIZED_TEST_GROUPS stage01 robustness CACHE STRING
    "Test groups of the sanitized build (LCCH_SANITIZE)")
# The longest to compile first: make -j2 starts targets in this order, and the runner's tests
# (three minutes alone) left last kept one core idle while they compiled.
foreach(group IN ITEMS psb_runner pipeline robustness mesh stage01 stage4 sample_shapes stage23 psb_metrics stage5)
  if(LCCH_SANITIZE AND NOT group IN_LIST LCCH_SANITIZED_TEST_GROUPS)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_${group}.cpp)
    lcch_add_test(test_${group} test_${group}.cpp)
  endif()
endforeach()
# The robustness tests also run the lcch_segment program on hostile files.
if(TARGET test_robustness AND TARGET lcch_segment)
  target_compile_definitions(test_robustness PRIVATE LCCH_SEGMENT_EXECUTABLE="$<TARGET_FILE:lcch_segment>")
  add_dependencies(test_robustness lcch_segment)
endif()
# test_mesh runs the example segment_surface_mesh on data/dumbbell.off, and lcch_render on its output.
if(TARGET test_mesh AND TARGET segment_surface_mesh)
  target_compile_definitions(test_mesh PRIVATE
    LCCH_SEGMENT_SURFACE_MESH_EXECUTABLE="$<TARGET_FILE:segment_surface_mesh>")
  add_dependencies(test_mesh segment_surface_mesh)
  if(TARGET lcch_render)
    target_compile_definitions(test_mesh PRIVATE LCCH_RENDER_EXECUTABLE="$<TARGET_FILE:lcch_render>")
    add_dependencies(test_mesh lcch_render)
  endif()
endif()
# test_pipeline runs the manual's example of the stages chained by hand.
if(TARGET test_pipeline)
  target_include_directories(test_pipeline PRIVATE ${PROJECT_SOURCE_DIR}/examples)
endif()
# The runner's charts are PNG files.
if(TARGET test_psb_runner)
  find_package(PNG REQUIRED)
  target_link_libraries(test_psb_runner PRIVATE PNG::PNG)
  # The runner's thumbnails use the examples' renderer.
  target_include_directories(test_psb_runner PRIVATE ${PROJECT_SOURCE_DIR}/examples)
endif()

# find_package(LCCH_segmentation) from an installed copy, as another project would use it.
if(NOT LCCH_SANITIZE)
add_test(NAME find_package_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(find_package_consumer PROPERTIES TIMEOUT 600)

# The C++ snippet of the README, extracted, built against the installed package and run.
add_test(NAME readme_snippet
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                 -DDATA=${PROJECT_SOURCE_DIR}/data/snowman.ply
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/readme
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/readme_snippet
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/readme/run_readme_snippet.cmake)
set_tests_properties(readme_snippet PROPERTIES TIMEOUT 600)

# Every header compiles alone: it includes what it uses.
add_test(NAME headers_self_contained
         COMMAND ${CMAKE_COMMAND} -DCXX=${lcch_check_cxx} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
                 "-DEIGEN_DIRS=$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>"
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/headers
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/headers/check_headers.cmake)
set_tests_properties(headers_self_contained PROPERTIES TIMEOUT 900 COST 1000)

# The software renderer of the examples.
find_package(PNG REQUIRED)
lcch_add_test(test_render test_render.cpp)
target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(test_render PRIVATE PNG::PNG)
endif()

# Everything a sanitized sub-build needs: the test executables and the program they run.
add_custom_target(lcch_all_tests)
foreach(group IN ITEMS sample_shapes stage01 stage23 stage4 stage5 pipeline robustness psb_metrics psb_runner render)
  if(TARGET test_${group})
    add_dependencies(lcch_all_tests test_${group})
  endif()
endforeach()

if(NOT LCCH_SANITIZE)
  # The tests of LCCH_SANITIZED_TEST_GROUPS (stage 0-1 entry points, robustness: bad input,
  # duplicates, outliers, cancellation, hostile files) and the libFuzzer harness, built again
  # with -fsanitize=address,undefined in a sub-build of their own (-O1 -g1, CGAL assertions on;
  # clang++ when installed, which the fuzzer needs, else the main build's compiler): the test
  # sanitized_build. sanitized_tests runs the tests clean: any ASan, UBSan or leak report fails.
  if(LCCH_CLANGXX)
    set(with_fuzzer ON)
  else()
    set(with_fuzzer OFF)
  endif()
  string(REPLACE ";" "," sanitized_groups "${LCCH_SANITIZED_TEST_GROUPS}")
  set(sanitized_dir ${CMAKE_CURRENT_BINARY_DIR}/sanitized)
  add_test(NAME sanitized_build
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DGROUPS=${sanitized_groups}
                   -DWORK_DIR=${sanitized_dir} -DCXX=${lcch_check_cxx} -DFUZZER=${with_fuzzer}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/sanitize/build_sanitized.cmake)
  # High costs: ctest -j2 starts the long sub-build first, beside the unit tests.
  set_tests_properties(sanitized_build PROPERTIES TIMEOUT 2400 COST 10000 FIXTURES_SETUP lcch_sanitized)
  add_test(NAME sanitized_tests
           COMMAND ${CMAKE_COMMAND} -DWORK_DIR=${sanitized_dir}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/sanitize/run_sanitized_tests.cmake)
  set_tests_properties(sanitized_tests PROPERTIES TIMEOUT 1800 COST 9000 FIXTURES_REQUIRED lcch_sanitized)

  # A bounded libFuzzer run (60 s) over read_point_set and segment_point_set; a crash, a
  # sanitizer report or a broken contract fails the test. Skipped, with a message, when clang++
  # is missing.
  set(LCCH_FUZZ_SECONDS 60 CACHE STRING "Duration of the fuzz_read_and_segment test, in seconds")
  add_test(NAME fuzz_read_and_segment
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${sanitized_dir}/build
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fuzz
                   -DCLANGXX=${LCCH_CLANGXX} -DSECONDS=${LCCH_FUZZ_SECONDS}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.cmake)
  set_tests_properties(fuzz_read_and_segment PROPERTIES TIMEOUT 1200 COST 8000 FIXTURES_REQUIRED lcch_sanitized
                       SKIP_REGULAR_EXPRESSION "fuzz: skipped")
endif()
