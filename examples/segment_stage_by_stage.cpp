// segment_stage_by_stage: the six stages of the method called one by one on a CGAL::Point_set_3,
// as segment_point_set() chains them, so that any stage can be looked at, replaced or tuned.
//
//   segment_stage_by_stage [INPUT]     (default: data/table.ply)
//
// It prints the number of regions after every stage and checks that the result is
// segment_point_set()'s.

#include <CGAL/LCCH_segmentation/boundary_graph_cut.h>
#include <CGAL/LCCH_segmentation/concave_convex_features.h>
#include <CGAL/LCCH_segmentation/concave_splitting.h>
#include <CGAL/LCCH_segmentation/estimate_normals.h>
#include <CGAL/LCCH_segmentation/io.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/refine_segments.h>
#include <CGAL/LCCH_segmentation/sdf_merging.h>
#include <CGAL/LCCH_segmentation/segment_point_set.h>
#include <CGAL/LCCH_segmentation/semantic_clustering.h>
#include <CGAL/LCCH_segmentation/shape_diameter_function.h>
#include <CGAL/LCCH_segmentation/variational_merging.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>

#include <algorithm>
#include <cstddef>
#include <iostream>
#include <string>
#include <vector>

namespace LS = CGAL::LCCH_segmentation;
namespace LP = CGAL::LCCH_segmentation::parameters;

// The segment of every point of `points`, stage by stage. Without a normal map, normals are
// estimated into one. `segment_point_set()` gives the same labels when the points are distinct
// and no more than its `simplification_size`, none is stray and the cloud does not read as noisy,
// and the normals are given: it first merges duplicates, sets stray points apart
// (`Segmentation_options::stray_distance`), simplifies larger clouds and smooths noisy ones
// (`Segmentation_options::smoothing_noise_level`), and estimated normals are rounded once more
// when they are read back from the map.
template <typename PointSet>
std::vector<std::size_t> segment_stage_by_stage(PointSet& points,
                                                const LS::Segmentation_options& options = LS::Segmentation_options(),
                                                std::ostream* log = nullptr)
{
  /// [stages]
  const auto np = LP::segmentation_options(options);
  const auto say = [&](const char* stage, std::size_t regions) {
    if(log != nullptr)
      *log << stage << ": " << regions << " regions\n";
  };
  // Stage 0: the kNN graph, which keeps the positions every later stage reads, and the normals.
  const LS::Neighborhood_graph graph = LS::build_neighborhood_graph(points, np);
  if(!points.has_normal_map())
    LS::estimate_normals(points, graph, np);
  // Stage 1: the relation of every edge and the histogram of every point.
  const LS::Concave_convex_features features = LS::compute_concave_convex_features(points, graph, np);
  // Stage 2: boundary regions around the saddles, part regions grown between them.
  LS::Regions regions = LS::semantic_clustering(graph, features, options.clustering);
  say("semantic clustering", regions.number_of_regions());
  // Stage 3: adjacent regions that one quadric fits merge.
  LS::variational_merging(graph, regions, options.variational_merging);
  say("variational merging", regions.number_of_regions());
  // Stage 4: the shape diameter function, and regions of like thickness merge.
  std::vector<double> sdf(points.size());
  LS::compute_shape_diameter_function(points, graph, CGAL::make_property_map(sdf), np);
  LS::merge_regions_by_sdf(graph, features, sdf, regions, options.sdf_merging);
  say("SDF merging", regions.number_of_regions());
  // Stage 5: the concave splitting, then the rounds of graph cut and merging across weak cuts.
  LS::split_at_concave_cuts(graph, features, regions, options.splitting);
  const std::vector<std::size_t> segments = LS::refine_segments(graph, features, regions, sdf, options);
  /// [stages]
  say("graph cut", segments.empty() ? 0 : *std::max_element(segments.begin(), segments.end()) + 1);
  return segments;
}

#ifndef LCCH_SEGMENT_STAGE_BY_STAGE_NO_MAIN
int main(int argc, char** argv)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
  const std::string input = argc > 1 ? argv[1] : "data/table.ply";
  try
  {
    CGAL::Point_set_3<Kernel::Point_3> points;
    LS::read_point_set(input, points);
    const std::vector<std::size_t> by_hand = segment_stage_by_stage(points, LS::Segmentation_options(), &std::cout);
    std::vector<std::size_t> whole(points.size());
    const std::size_t K = LS::segment_point_set(points, CGAL::make_property_map(whole));
    std::cout << K << " segments; segment_point_set() gives "
              << (whole == by_hand ? "the same labels" : "other labels (duplicates, simplification or estimated normals)")
              << "\n";
    return 0;
  }
  catch(const LS::Invalid_input_error& e)
  {
    std::cerr << "segment_stage_by_stage: " << e.what() << "\n";
    return 1;
  }
}
#endif
