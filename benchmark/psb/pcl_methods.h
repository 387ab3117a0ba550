// Princeton Segmentation Benchmark runner: the PCL peers "pcl_lccp" and "pcl_cpc".
//
// PCL 1.13's Locally Convex Connected Patches (Stein et al., CVPR 2014) and Constrained Planar
// Cuts (Schoeler et al., CVPR 2015), both on supervoxels (pcl::SupervoxelClustering), run on the
// same sampled points as our method. Defined in pcl_methods.cpp, a translation unit of its own
// that is compiled only when CMake finds PCL and LCCH_WITH_PCL is ON (the runner then sees the
// macro LCCH_HAVE_PCL).
//
// One fixed parameter set for every model (Pcl_parameters below); lengths are relative to the
// diagonal D of the bounding box of the sampled points, so the same set fits every model
// whatever its units:
//   supervoxels: voxel resolution 0.01 D, seed resolution 0.05 D (about 200-400 supervoxels on
//     a Princeton model), importance of colour 0 (the points have none), spatial 1, normal 4
//     (PCL's example values); the voxels' normals are the means of the points' normals;
//   LCCP: concavity tolerance 10 deg, sanity criterion on, smoothness check on (threshold 0.1),
//     extended convexity (k = 1), segments under 3 supervoxels merged into their largest
//     neighbour;
//   CPC: the same, plus up to 25 cuts, cutting segments of at least 20 supervoxels, minimum cut
//     score 0.16, locally constrained and directed cuts, not "clean" (as in the CPC paper),
//     10000 weighted-RANSAC iterations (PCL's seed 12345: deterministic).
// The set suits the default 20000 points per model (a few points per voxel); much sparser
// clouds break the voxel adjacency into crumbs. Choices and checks: benchmark/README.md.
// Normals: PCL's supervoxels would orient their own normals toward the origin (the camera of a
// single scan), which is meaningless on a closed shape and inverts convexity; both methods
// therefore ask for oriented normals (needs_normals()): the face normals with --face-normals,
// otherwise the package's estimate_normals() (jet fit, MST orientation, outward flip).
// Points that PCL leaves without a supervoxel get the label of the nearest labelled point
// (negative labels, filled by the runner).
#ifndef LCCH_PSB_PCL_METHODS_H
#define LCCH_PSB_PCL_METHODS_H

#include "psb/methods.h"

#include <memory>

namespace psb {

struct Pcl_parameters {
  // Supervoxels, lengths relative to the bounding-box diagonal.
  double voxel_resolution = 0.01;
  double seed_resolution = 0.05;
  double color_importance = 0.0;
  double spatial_importance = 1.0;
  double normal_importance = 4.0;
  // LCCP (and CPC's merging step).
  double concavity_tolerance_degrees = 10.0;
  bool sanity_check = true;
  bool smoothness_check = true;
  double smoothness_threshold = 0.1;
  unsigned k_factor = 1;
  unsigned min_segment_size = 3;  // supervoxels
  // CPC cuts.
  unsigned max_cuts = 25;
  unsigned cutting_min_segments = 20;  // supervoxels
  double min_cut_score = 0.16;
  bool locally_constrained = true;
  bool directed_cutting = true;
  bool clean_cutting = false;
  unsigned ransac_iterations = 10000;
};

std::unique_ptr<Point_method> make_pcl_lccp_method(const Pcl_parameters& parameters = Pcl_parameters());
std::unique_ptr<Point_method> make_pcl_cpc_method(const Pcl_parameters& parameters = Pcl_parameters());

}  // namespace psb

#endif  // LCCH_PSB_PCL_METHODS_H
