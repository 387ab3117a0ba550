# Example programs. Each is one translation unit.
foreach(example IN ITEMS lcch_segment lcch_features generate_sample_shapes segment_stage_by_stage segment_surface_mesh)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${example}.cpp)
    add_executable(${example} ${example}.cpp)
    target_link_libraries(${example} PRIVATE CGAL::LCCH_segmentation)
  endif()
endforeach()

# lcch_render: draws a labelled point set to PNG (software splats, libpng).
find_package(PNG REQUIRED)
add_executable(lcch_render lcch_render.cpp)
target_include_directories(lcch_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lcch_render PRIVATE CGAL::LCCH_segmentation PNG::PNG)
