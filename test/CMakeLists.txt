# Test suite: Catch2 2.13, one executable per stage group to keep translation units few.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(lcch_catch_main OBJECT test_main.cpp)
target_link_libraries(lcch_catch_main PUBLIC Catch2::Catch2)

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

foreach(group IN ITEMS sample_shapes stage01 stage23 stage4 stage5 pipeline robustness psb_metrics psb_runner)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_${group}.cpp)
    lcch_add_test(test_${group} test_${group}.cpp)
  endif()
endforeach()
# The runner's charts are PNG files.
if(TARGET test_psb_runner)
  find_package(PNG REQUIRED)
  target_link_libraries(test_psb_runner PRIVATE PNG::PNG)
  # The runner's thumbnails use the examples' renderer.
  target_include_directories(test_psb_runner PRIVATE ${PROJECT_SOURCE_DIR}/examples)
endif()

# find_package(LCCH_segmentation) from an installed copy, as another project would use it.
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

# The software renderer of the examples.
find_package(PNG REQUIRED)
lcch_add_test(test_render test_render.cpp)
target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(test_render PRIVATE PNG::PNG)
