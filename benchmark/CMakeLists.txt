# Benchmark programs.
#
# psb_score: scoring half of the Princeton Segmentation Benchmark runner (headers in psb/,
# standard library only, no dependency on the package so that it compiles fast).
# psb_benchmark: the runner (sampling, our method and its peers, scores, reports, charts);
# needs the package (CGAL), libpng, and optionally PCL 1.13 for the pcl_lccp / pcl_cpc peers.
find_package(Threads REQUIRED)

add_executable(psb_score psb_score.cpp)
target_include_directories(psb_score PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(psb_score PRIVATE cxx_std_17)
target_link_libraries(psb_score PRIVATE Threads::Threads)

find_package(PNG REQUIRED)

# psb_folds: the 5-fold check of method variants over runs at several seeds (psb/folds.h); the
# CSV reader of results.h draws charts too, hence libpng.
add_executable(psb_folds psb_folds.cpp)
target_include_directories(psb_folds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(psb_folds PRIVATE cxx_std_17)
target_link_libraries(psb_folds PRIVATE PNG::PNG)
option(LCCH_WITH_PCL "Build the PCL peers (LCCP, CPC) of psb_benchmark when PCL is found" OFF)

add_executable(psb_benchmark psb_benchmark.cpp)
target_include_directories(psb_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/examples)
target_compile_features(psb_benchmark PRIVATE cxx_std_17)
target_link_libraries(psb_benchmark PRIVATE CGAL::LCCH_segmentation PNG::PNG Threads::Threads)

if(LCCH_WITH_PCL)
  # PCL's config looks for VTK as an optional dependency of its 2d component (pulled in by
  # segmentation -> features); Debian's VTK config then fails on a missing MPI target. No PCL
  # part used here needs VTK: keep it out of the search.
  set(_lcch_disable_vtk ${CMAKE_DISABLE_FIND_PACKAGE_VTK})
  set(CMAKE_DISABLE_FIND_PACKAGE_VTK ON)
  find_package(PCL 1.13 QUIET COMPONENTS common octree segmentation)
  set(CMAKE_DISABLE_FIND_PACKAGE_VTK ${_lcch_disable_vtk})
  if(PCL_FOUND)
    # Its own object library: PCL's flags and headers stay out of the CGAL translation unit.
    add_library(psb_pcl_methods OBJECT psb/pcl_methods.cpp)
    target_include_directories(psb_pcl_methods PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PCL_INCLUDE_DIRS})
    target_compile_definitions(psb_pcl_methods PRIVATE ${PCL_DEFINITIONS})
    target_compile_features(psb_pcl_methods PRIVATE cxx_std_17)
    target_sources(psb_benchmark PRIVATE $<TARGET_OBJECTS:psb_pcl_methods>)
    target_compile_definitions(psb_benchmark PRIVATE LCCH_HAVE_PCL)
    target_link_libraries(psb_benchmark PRIVATE ${PCL_LIBRARIES})
    message(STATUS "psb_benchmark: PCL ${PCL_VERSION} peers pcl_lccp, pcl_cpc ON")
  else()
    message(WARNING "psb_benchmark: LCCH_WITH_PCL is ON but PCL 1.13 was not found; building without the PCL peers")
  endif()
else()
  message(STATUS "psb_benchmark: PCL peers OFF (-DLCCH_WITH_PCL=ON to build pcl_lccp, pcl_cpc)")
endif()

# psb_borders: the borders of a folder of segmentations on stage 5's own measures, against the
# humans' (psb/border_analysis.h).
add_executable(psb_borders psb_borders.cpp)
target_include_directories(psb_borders PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(psb_borders PRIVATE cxx_std_17)
target_link_libraries(psb_borders PRIVATE CGAL::LCCH_segmentation Threads::Threads)

# psb_variants: many variants of lcch's settings on the benchmark, the normals, features and shape
# diameters shared between the variants that agree on them (the parameter study's tool).
add_executable(psb_variants psb_variants.cpp)
target_include_directories(psb_variants PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(psb_variants PRIVATE cxx_std_17)
target_link_libraries(psb_variants PRIVATE CGAL::LCCH_segmentation PNG::PNG Threads::Threads)

# shapes_report: the pipeline on the generator's shapes, regions, Rand index and time per stage.
add_executable(shapes_report shapes_report.cpp)
target_link_libraries(shapes_report PRIVATE CGAL::LCCH_segmentation)

# psb_figures: every figure of the manual and README in one run (snowman, stages, category grid,
# runner thumbnails, charts), with the runner of psb_benchmark.
add_executable(psb_figures psb_figures.cpp)
target_include_directories(psb_figures PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/examples)
target_compile_definitions(psb_figures PRIVATE LCCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(psb_figures PRIVATE CGAL::LCCH_segmentation PNG::PNG Threads::Threads)
if(TARGET psb_pcl_methods)
  target_sources(psb_figures PRIVATE $<TARGET_OBJECTS:psb_pcl_methods>)
  target_compile_definitions(psb_figures PRIVATE LCCH_HAVE_PCL)
  target_link_libraries(psb_figures PRIVATE ${PCL_LIBRARIES})
endif()

# scaling_benchmark: time per stage and peak memory over cloud sizes (issue 7), with the PCL peers
# on the same clouds when they are built.
add_executable(scaling_benchmark scaling_benchmark.cpp)
target_include_directories(scaling_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(scaling_benchmark PRIVATE CGAL::LCCH_segmentation Threads::Threads)
if(TARGET psb_pcl_methods)
  target_sources(scaling_benchmark PRIVATE $<TARGET_OBJECTS:psb_pcl_methods>)
  target_compile_definitions(scaling_benchmark PRIVATE LCCH_HAVE_PCL)
  target_link_libraries(scaling_benchmark PRIVATE ${PCL_LIBRARIES})
endif()
