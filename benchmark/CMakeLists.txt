# Benchmark programs.
#
# psb_score: scoring half of the Princeton Segmentation Benchmark runner (headers in psb/,
# standard library only, no dependency on the package so that it compiles fast).
find_package(Threads REQUIRED)

add_executable(psb_score psb_score.cpp)
target_include_directories(psb_score PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(psb_score PRIVATE cxx_std_17)
target_link_libraries(psb_score PRIVATE Threads::Threads)
