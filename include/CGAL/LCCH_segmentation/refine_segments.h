// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 5 after the first concave splitting: rounds of graph cut and merging across weak cuts.

#ifndef CGAL_LCCH_SEGMENTATION_REFINE_SEGMENTS_H
#define CGAL_LCCH_SEGMENTATION_REFINE_SEGMENTS_H

#include <CGAL/LCCH_segmentation/boundary_graph_cut.h>
#include <CGAL/LCCH_segmentation/concave_convex_features.h>
#include <CGAL/LCCH_segmentation/concave_splitting.h>
#include <CGAL/LCCH_segmentation/internal/point_cloud.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/parameters.h>
#include <CGAL/LCCH_segmentation/region_growing.h>
#include <CGAL/LCCH_segmentation/segmentation_options.h>
#include <CGAL/LCCH_segmentation/weak_cut_merging.h>

#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {

/// \cond SKIP_IN_MANUAL
namespace internal {

// refine_segments(), with or without shape diameters (`sdf` may be null).
inline std::vector<std::size_t> refine_segments(const Neighborhood_graph& graph,
                                                const Concave_convex_features& features, Regions regions,
                                                const Segmentation_options& options, const std::vector<double>* sdf)
{
  const Graph_cut_options& cut_options = options.graph_cut;
  const Concave_split_options& split_options = options.splitting;
  check_segmentation_options(options); // rounds at least 1, among the others
  std::vector<std::size_t> segment, cut;
  for(std::size_t round = 0; round < cut_options.rounds; ++round)
  {
    if(round > 0)
    {
      // A segment the merging made may hold a limb joined with a patch round its root: split
      // those again. The others (one label of the cut) are left as they are.
      if(split_options.between_rounds)
      {
        const std::size_t count = internal::number_of_ids(segment);
        const std::size_t none = std::numeric_limits<std::size_t>::max();
        std::vector<std::size_t> first_label(count, none);
        std::vector<char> unmerged(count, 1);
        for(std::size_t i = 0; i < segment.size(); ++i)
        {
          std::size_t& first = first_label[segment[i]];
          if(first == none)
            first = cut[i];
          else if(first != cut[i])
            unmerged[segment[i]] = 0;
        }
        segment = split_at_concave_cuts(graph, features, std::move(segment), unmerged, split_options);
      }
      const std::size_t count = internal::number_of_ids(segment);
      regions.region_of_point = std::move(segment);
      regions.region_kind.assign(count, Region_kind::unclassified);
    }
    cut = boundary_graph_cut(graph, features, regions, cut_options, sdf);
    // Merging across weak cuts: the converse of the splitting, once the borders lie on the creases.
    segment = merge_across_weak_cuts(graph, features, cut, options.weak_cut_merging, sdf, options.sdf.sample_stride);
  }
  return segment;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationStage5

  The graph cut and the merging of stage 5, in `Graph_cut_options::rounds` rounds (the first
  concave splitting, which `segment_point_set()` runs before, is not part of it). Each round is
  `boundary_graph_cut()` followed by `merge_across_weak_cuts()`. The first round's labels are
  `regions`; each later round's labels are the segments of the round before, all of them parts
  (`Region_kind::unclassified`). Those that its merging made (holding more than one label of its
  cut) are first split again by `split_at_concave_cuts()`, unless `Concave_split_options::enabled` or
  `Concave_split_options::between_rounds` is false: this cuts a limb that the merging joined to its body
  together with a patch round its root. The graph cut then places the borders again with the
  quadric proxies and the median thicknesses of the merged segments, within a band around the
  borders of the round before, and the merging sees those borders.

  \param graph the neighborhood graph (stage 0), with the positions.
  \param features the concave-convex features over `graph` (stage 1).
  \param regions the regions of the first round, with their kinds (as for `boundary_graph_cut()`).
  \param sdf one shape diameter per point (stage 4), for the graph cuts and the merging.
  \param options the settings: this function reads `Segmentation_options::graph_cut` (the graph
         cuts, and the number of rounds), `Segmentation_options::weak_cut_merging` and
         `Segmentation_options::splitting` (the splitting between rounds; set its
         `between_rounds` to false for rounds of graph cut and merging alone).
  \pre as for `boundary_graph_cut()`.
  \throws Invalid_input_error if a setting of `options` is out of its range (those of every
          stage are checked, not only the ones read), or the size of `sdf` is not the number of
          points.

  \return the segment of every point, ids `0..K-1`.
*/
inline std::vector<std::size_t> refine_segments(const Neighborhood_graph& graph,
                                                const Concave_convex_features& features, Regions regions,
                                                const std::vector<double>& sdf,
                                                const Segmentation_options& options = Segmentation_options())
{
  return internal::refine_segments(graph, features, std::move(regions), options, &sdf);
}

/*!
  \ingroup PkgLCCHSegmentationStage5
  The same without shape diameters.
*/
inline std::vector<std::size_t> refine_segments(const Neighborhood_graph& graph,
                                                const Concave_convex_features& features, Regions regions,
                                                const Segmentation_options& options = Segmentation_options())
{
  return internal::refine_segments(graph, features, std::move(regions), options, nullptr);
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_REFINE_SEGMENTS_H
