# A tiny project that uses the installed package through find_package, as a user would.
cmake_minimum_required(VERSION 3.16)
project(LCCH_consumer CXX)
find_package(LCCH_segmentation 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE CGAL::LCCH_segmentation)
