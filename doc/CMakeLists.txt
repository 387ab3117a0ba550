# Documentation: `cmake --build build --target doc` writes the HTML manual and reference into
# build/doc/html (open build/doc/html/index.html). Needs doxygen (Debian: apt-get install doxygen).
# With -DLCCH_BUILD_TESTS=ON the test doc_warnings builds it again and fails on any warning.
set(LCCH_DOC_OUTPUT ${CMAKE_CURRENT_BINARY_DIR})
set(LCCH_DOC_WARN_LOG ${CMAKE_CURRENT_BINARY_DIR}/doxygen_warnings.log)
# The scaling table of the performance section (benchmark/scaling_benchmark.cpp writes it): a
# page of its own, generated here so that the manual's link holds whether the table exists or not.
set(LCCH_DOC_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(scaling_table ${CMAKE_CURRENT_SOURCE_DIR}/LCCH_segmentation/scaling_table.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${scaling_table})
if(EXISTS ${scaling_table})
  file(READ ${scaling_table} scaling_text)
else()
  set(scaling_text "The scaling benchmark has not written its table yet: run `benchmark/scaling_benchmark` \
(issue 7), which writes `doc/LCCH_segmentation/scaling_table.md`, then reconfigure and rebuild the documentation. \
Until then, the per-stage times of the Princeton run are in \\ref lcch_performance.")
endif()
file(WRITE ${LCCH_DOC_GENERATED}/scaling.txt
  "/*!\n\\page lcch_scaling_page Scaling Benchmark\n\n"
  "Generated from `doc/LCCH_segmentation/scaling_table.md` by doc/CMakeLists.txt.\n\n"
  "${scaling_text}\n*/\n")
configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)

add_custom_target(doc
  COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE} -DDOXYFILE=${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
          -DLOG=${LCCH_DOC_WARN_LOG} -DFAIL=OFF -P ${CMAKE_CURRENT_SOURCE_DIR}/run_doxygen.cmake
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Building the HTML documentation in ${CMAKE_CURRENT_BINARY_DIR}/html"
  VERBATIM)

if(LCCH_BUILD_TESTS)
  add_test(NAME doc_warnings
           COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE} -DDOXYFILE=${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
                   -DLOG=${LCCH_DOC_WARN_LOG} -DFAIL=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/run_doxygen.cmake
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(doc_warnings PROPERTIES TIMEOUT 300)
endif()
