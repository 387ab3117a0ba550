# LCCH_segmentation: semantic-driven hybrid segmentation of point clouds (header-only).
cmake_minimum_required(VERSION 3.16)
project(LCCH_segmentation VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(LCCH_BUILD_EXAMPLES "Build the example programs" ON)
option(LCCH_BUILD_TESTS "Build the test suite" OFF)
option(LCCH_BUILD_BENCHMARKS "Build the benchmark programs" OFF)
option(LCCH_WITH_TBB "Use oneTBB for parallel stages when found" ON)
option(LCCH_SANITIZE "Build every target with -fsanitize=address,undefined (the sanitized_tests test does)" OFF)
option(LCCH_BUILD_FUZZERS "Build the libFuzzer harness of test/fuzz (needs clang and libclang-rt-14-dev)" OFF)

if(LCCH_SANITIZE)
  # Any finding stops the program: UBSan does not recover, ASan's leak checker runs at exit.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  # The tests shorten their slowest loops under the sanitizers (g++ and clang++ alike).
  add_compile_definitions(LCCH_SANITIZED)
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
if(LCCH_WITH_TBB)
  find_package(TBB QUIET)
  include(CGAL_TBB_support)
endif()

include(GNUInstallDirs)
add_library(LCCH_segmentation INTERFACE)
add_library(CGAL::LCCH_segmentation ALIAS LCCH_segmentation)
target_include_directories(LCCH_segmentation INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(LCCH_segmentation INTERFACE cxx_std_17)
target_link_libraries(LCCH_segmentation INTERFACE CGAL::CGAL CGAL::Eigen3_support)
if(TARGET CGAL::TBB_support)
  target_link_libraries(LCCH_segmentation INTERFACE CGAL::TBB_support)
  set(LCCH_HAS_TBB ON)
else()
  set(LCCH_HAS_TBB OFF)
endif()
message(STATUS "LCCH_segmentation: TBB support ${LCCH_HAS_TBB}")

# Installation and package config, so that `find_package(LCCH_segmentation)` works.
include(CMakePackageConfigHelpers)
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS LCCH_segmentation EXPORT LCCH_segmentationTargets)
set(LCCH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/LCCH_segmentation)
install(EXPORT LCCH_segmentationTargets NAMESPACE CGAL:: DESTINATION ${LCCH_CMAKE_DIR})
configure_package_config_file(cmake/LCCH_segmentationConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/LCCH_segmentationConfig.cmake
  INSTALL_DESTINATION ${LCCH_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/LCCH_segmentationConfigVersion.cmake
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/LCCH_segmentationConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/LCCH_segmentationConfigVersion.cmake
        DESTINATION ${LCCH_CMAKE_DIR})

if(LCCH_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(LCCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(LCCH_BUILD_FUZZERS)
  add_subdirectory(test/fuzz)
endif()
if(LCCH_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
# The HTML documentation (target `doc`, test doc_warnings), when doxygen is installed.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  add_subdirectory(doc)
else()
  message(STATUS "LCCH_segmentation: doxygen not found, no `doc` target")
endif()
