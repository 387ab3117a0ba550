// psb_benchmark: runs segmentation methods on the Princeton Segmentation Benchmark and scores
// them against the human segmentations (see benchmark/README.md and psb/runner.h).
//
//   psb_benchmark --data DIR --out DIR [--models SEL] [--points N] [--seed S]
//                 [--methods lcch,cgal_sdf,one_segment[,pcl_lccp,pcl_cpc]] [--threads T]
//                 [--shard i/n] [--face-normals] [--param key=value]...
//   psb_benchmark --merge DIR1 DIR2 ... --out DIR
#include "psb/runner.h"

int main(int argc, char** argv) { return psb::benchmark_main(argc, argv); }
