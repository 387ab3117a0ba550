# Builds the README's C++ snippet (extracted by run_readme_snippet.cmake into SNIPPET) against
# the installed package, as a reader of the README would.
cmake_minimum_required(VERSION 3.16)
project(LCCH_readme_snippet CXX)
find_package(LCCH_segmentation 0.1 REQUIRED)
add_executable(readme_snippet ${SNIPPET})
target_link_libraries(readme_snippet PRIVATE CGAL::LCCH_segmentation)
