# Example programs. Each is one translation unit.
foreach(example IN ITEMS lcch_segment lcch_features generate_sample_shapes)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${example}.cpp)
    add_executable(${example} ${example}.cpp)
    target_link_libraries(${example} PRIVATE CGAL::LCCH_segmentation)
  endif()
endforeach()
