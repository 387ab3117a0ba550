// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 2 of the method: semantic clustering. Boundary (saddle) regions first, then planar,
// convex and weak-concave regions grown over the kNN graph, then regional competition.

#ifndef CGAL_LCCH_SEGMENTATION_SEMANTIC_CLUSTERING_H
#define CGAL_LCCH_SEGMENTATION_SEMANTIC_CLUSTERING_H

#include <CGAL/LCCH_segmentation/concave_convex_features.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/parameters.h>
#include <CGAL/LCCH_segmentation/region_growing.h>

#include <algorithm>
#include <cstddef>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {

/*!
  \ingroup PkgLCCHSegmentationStage2
  The thresholds of the semantic clustering (stage 2), with their defaults.
*/
struct Semantic_clustering_options
{
  /// A saddle feature point has at least this share of concave and weak concave relations.
  /// Default 0.48, the paper's.
  double saddle_concave_share = 0.48;
  /// ... and less than this share of planar relations (the paper's 0.15).
  double saddle_planar_share = 0.15;
  /// Boundary components with fewer points are dropped (the paper's step 4 of Algorithm 1).
  std::size_t minimum_boundary_size = 8;
  /// A point meets the planar attribute when its planar share is at least this.
  double planar_share = 0.7;
  /// Planar and convex regions take no point whose concave share (concave and weak concave)
  /// exceeds this: points next to a concave crease stay out of them (for weak-concave
  /// clustering and the competition), so that a crease blocks growth even where too few of its
  /// relations are concave to make saddle points. 1 is the paper's growth. Default 0: a convex
  /// region holds no concave relation.
  double maximum_growth_concave_share = 0.;
  /// A point meets the convex attribute when its convex and weak convex share is at least this.
  /// On a tube, relations are convex around the axis and planar along it, so about half of a
  /// point's relations are convex: at 0.5 tube points are convex points, and a convex region
  /// runs along the tubes and over their joints (fingers into the palm, a leg into the seat, the
  /// temples round the hinges of glasses), which no later stage can split. Above it convex
  /// regions keep to the doubly curved spots and the tubes go to the other kinds and the
  /// competition, to be joined by stages 3 and 4 where that fits. Default 0.65.
  double convex_share = 0.65;
  /// A point meets the weak-concave attribute when its weak concave share is at least this.
  /// Default 0.3.
  double weak_concave_share = 0.3;
  /// Planar, convex and weak-concave regions with fewer points are dissolved and their points
  /// left to the competition. Default: none given, max(10, n / 1000) for n points.
  std::optional<std::size_t> minimum_region_size;

  /// The minimum region size for `n` points.
  std::size_t minimum_region_size_for(std::size_t n) const
  {
    return minimum_region_size ? *minimum_region_size : (std::max)(std::size_t(10), n / 1000);
  }
};

/*!
  \ingroup PkgLCCHSegmentationStage2
  \cgalModels `RegionKind`

  Boundary (saddle) regions, the paper's Algorithm 1: seeds are saddle feature points (see
  `is_saddle_feature_point()`), by decreasing concave share; a region grows breadth-first
  through neighbors that are saddle feature points themselves.
*/
class Boundary_region_kind
{
public:
  /// The kind over the features of stage 1, with the saddle thresholds and the minimum
  /// boundary size of `options`. Both are referenced, not copied: they must outlive the kind.
  Boundary_region_kind(const Concave_convex_features& features, const Semantic_clustering_options& options)
    : m_features(features), m_options(options)
  {}
  /// Whether point `i` is a saddle feature point.
  bool is_seed(std::size_t i) const { return is_saddle(i); }
  /// The concave share of point `i`.
  double seed_priority(std::size_t i) const { return m_features.concave_share(i); }
  /// Whether point `j` is a saddle feature point.
  bool may_join(std::size_t, std::size_t, std::size_t j, std::size_t) const { return is_saddle(j); }
  /// `Semantic_clustering_options::minimum_boundary_size`.
  std::size_t minimum_region_size() const { return m_options.minimum_boundary_size; }
  /// `Region_kind::boundary`.
  Region_kind kind() const { return Region_kind::boundary; }

private:
  bool is_saddle(std::size_t i) const
  {
    return is_saddle_feature_point(m_features, i, m_options.saddle_concave_share, m_options.saddle_planar_share);
  }
  const Concave_convex_features& m_features;
  const Semantic_clustering_options& m_options;
};

/*!
  \ingroup PkgLCCHSegmentationStage2
  \cgalModels `RegionKind`

  Planar regions: seeds are points of the planar attribute (planar share at least
  `Semantic_clustering_options::planar_share`), by decreasing planar share; a region grows
  through planar relations to neighbors of the planar attribute.
*/
class Planar_region_kind
{
public:
  /// The kind over the features of stage 1 with the thresholds of `options`; regions of fewer
  /// than `minimum_size` points are dissolved. Both are referenced, not copied: they must
  /// outlive the kind.
  Planar_region_kind(const Concave_convex_features& features, const Semantic_clustering_options& options,
                     std::size_t minimum_size)
    : m_features(features), m_options(options), m_minimum_size(minimum_size)
  {}
  /// Whether point `i` meets the planar attribute and has no more concave share than
  /// `Semantic_clustering_options::maximum_growth_concave_share`.
  bool is_seed(std::size_t i) const
  {
    return attribute(i) >= m_options.planar_share &&
           m_features.concave_share(i) <= m_options.maximum_growth_concave_share;
  }
  /// The planar share of point `i`.
  double seed_priority(std::size_t i) const { return attribute(i); }
  /// Whether the relation of `entry` is planar and `j` would be a seed.
  bool may_join(std::size_t, std::size_t, std::size_t j, std::size_t entry) const
  {
    return m_features.relation_class(entry) == Relation_class::planar && is_seed(j);
  }
  /// The `minimum_size` given to the constructor.
  std::size_t minimum_region_size() const { return m_minimum_size; }
  /// `Region_kind::planar`.
  Region_kind kind() const { return Region_kind::planar; }

private:
  double attribute(std::size_t i) const { return m_features.share(i, Relation_class::planar); }
  const Concave_convex_features& m_features;
  const Semantic_clustering_options& m_options;
  std::size_t m_minimum_size;
};

/*!
  \ingroup PkgLCCHSegmentationStage2
  \cgalModels `RegionKind`

  Convex regions: seeds are points of the convex attribute (convex and weak convex share at
  least `Semantic_clustering_options::convex_share`), by decreasing share; a region grows
  through relations that are not concave (convex, weak convex or planar: along the axis of a
  cylinder relations are planar) to neighbors of the convex attribute.
*/
class Convex_region_kind
{
public:
  /// The kind over the features of stage 1 with the thresholds of `options`; regions of fewer
  /// than `minimum_size` points are dissolved. Both are referenced, not copied.
  Convex_region_kind(const Concave_convex_features& features, const Semantic_clustering_options& options,
                     std::size_t minimum_size)
    : m_features(features), m_options(options), m_minimum_size(minimum_size)
  {}
  /// Whether point `i` meets the convex attribute and has no more concave share than
  /// `Semantic_clustering_options::maximum_growth_concave_share`.
  bool is_seed(std::size_t i) const
  {
    return m_features.convex_share(i) >= m_options.convex_share &&
           m_features.concave_share(i) <= m_options.maximum_growth_concave_share;
  }
  /// The convex and weak convex share of point `i`.
  double seed_priority(std::size_t i) const { return m_features.convex_share(i); }
  /// Whether the relation of `entry` is planar, weak convex or convex and `j` would be a seed.
  bool may_join(std::size_t, std::size_t, std::size_t j, std::size_t entry) const
  {
    const Relation_class c = m_features.relation_class(entry);
    return (c == Relation_class::planar || c == Relation_class::weak_convex || c == Relation_class::convex) &&
           is_seed(j);
  }
  /// The `minimum_size` given to the constructor.
  std::size_t minimum_region_size() const { return m_minimum_size; }
  /// `Region_kind::convex`.
  Region_kind kind() const { return Region_kind::convex; }

private:
  const Concave_convex_features& m_features;
  const Semantic_clustering_options& m_options;
  std::size_t m_minimum_size;
};

/*!
  \ingroup PkgLCCHSegmentationStage2
  \cgalModels `RegionKind`

  Weak-concave regions, where regions of other kinds meet planar ones: seeds are points whose
  weak concave share is at least `Semantic_clustering_options::weak_concave_share`; a region
  grows through weak concave or planar relations to neighbors of that attribute.
*/
class Weak_concave_region_kind
{
public:
  /// The kind over the features of stage 1 with the thresholds of `options`; regions of fewer
  /// than `minimum_size` points are dissolved. Both are referenced, not copied.
  Weak_concave_region_kind(const Concave_convex_features& features, const Semantic_clustering_options& options,
                           std::size_t minimum_size)
    : m_features(features), m_options(options), m_minimum_size(minimum_size)
  {}
  /// Whether the weak concave share of point `i` is at least `Semantic_clustering_options::weak_concave_share`.
  bool is_seed(std::size_t i) const { return attribute(i) >= m_options.weak_concave_share; }
  /// The weak concave share of point `i`.
  double seed_priority(std::size_t i) const { return attribute(i); }
  /// Whether the relation of `entry` is weak concave or planar and `j` would be a seed.
  bool may_join(std::size_t, std::size_t, std::size_t j, std::size_t entry) const
  {
    const Relation_class c = m_features.relation_class(entry);
    return (c == Relation_class::weak_concave || c == Relation_class::planar) && is_seed(j);
  }
  /// The `minimum_size` given to the constructor.
  std::size_t minimum_region_size() const { return m_minimum_size; }
  /// `Region_kind::weak_concave`.
  Region_kind kind() const { return Region_kind::weak_concave; }

private:
  double attribute(std::size_t i) const { return m_features.share(i, Relation_class::weak_concave); }
  const Concave_convex_features& m_features;
  const Semantic_clustering_options& m_options;
  std::size_t m_minimum_size;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

inline void check_semantic_clustering_options(const Semantic_clustering_options& o)
{
  const std::pair<const char*, double> shares[] = {
    {"saddle_concave_share", o.saddle_concave_share}, {"saddle_planar_share", o.saddle_planar_share},
    {"planar_share", o.planar_share}, {"convex_share", o.convex_share},
    {"weak_concave_share", o.weak_concave_share}, {"maximum_growth_concave_share", o.maximum_growth_concave_share}};
  for(const auto& share : shares)
    if(!(share.second >= 0. && share.second <= 1.))
      throw Invalid_input_error(std::string("clustering.") + share.first + " must lie in [0, 1], got " +
                                std::to_string(share.second));
}

template <typename NamedParameters>
Semantic_clustering_options semantic_clustering_options(const NamedParameters& np)
{
  const Semantic_clustering_options o =
    stage_options(np, [](const auto& options) { return options.clustering; }, Semantic_clustering_options());
  check_semantic_clustering_options(o);
  return o;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationStage2

  Stage 2 of the method, semantic clustering, on the results of stages 0 and 1:
  1. boundary regions (`Boundary_region_kind`), components smaller than
     `minimum_boundary_size` dropped;
  2. planar regions (`Planar_region_kind`), then convex regions (`Convex_region_kind`), then
     weak-concave regions (`Weak_concave_region_kind`), each grown by `grow_regions()` over the
     points not yet assigned, regions smaller than the minimum region size dissolved;
  3. regional competition (`compete_for_unassigned_points()`).

  Every point ends in a region; ids are contiguous, in order of first appearance by point index.

  \param graph the neighborhood graph (stage 0).
  \param features the concave-convex features over `graph` (stage 1).
  \param options the thresholds.
  \return the regions: every point's region and every region's kind.
  \throws Invalid_input_error if the features do not have as many points as the graph, or a
          setting is out of its range.
*/
inline Regions semantic_clustering(const Neighborhood_graph& graph, const Concave_convex_features& features,
                                   const Semantic_clustering_options& options = Semantic_clustering_options())
{
  internal::check_semantic_clustering_options(options);
  const std::size_t n = graph.number_of_points();
  if(features.number_of_points() != n)
    throw Invalid_input_error("the features have " + std::to_string(features.number_of_points()) +
                              " points but the graph has " + std::to_string(n));
  Regions regions;
  regions.region_of_point.assign(n, no_region);
  const std::size_t minimum_size = options.minimum_region_size_for(n);
  grow_regions(graph, Boundary_region_kind(features, options), regions);
  grow_regions(graph, Planar_region_kind(features, options, minimum_size), regions);
  grow_regions(graph, Convex_region_kind(features, options, minimum_size), regions);
  grow_regions(graph, Weak_concave_region_kind(features, options, minimum_size), regions);
  compete_for_unassigned_points(graph, regions);
  internal::compact_regions(regions);
  return regions;
}

/*!
  \ingroup PkgLCCHSegmentationStage2
  The same, with the settings given as named parameters.
  \tparam NamedParameters a sequence of \ref PkgLCCHSegmentationNamedParameters "named parameters".
  \param graph the neighborhood graph (stage 0).
  \param features the concave-convex features over `graph` (stage 1).
  \param np named parameters among the following ones:
  \cgalNamedParamsBegin
    \cgalParamNBegin{segmentation_options}
      \cgalParamDescription{the settings of the stages; this function reads `Segmentation_options::clustering`}
      \cgalParamType{`Segmentation_options`} \cgalParamDefault{`Segmentation_options()`}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \return the regions: every point's region and every region's kind.
  \throws Invalid_input_error if a share lies outside [0, 1] or the features do not match the graph.
*/
template <typename NamedParameters>
Regions semantic_clustering(const Neighborhood_graph& graph, const Concave_convex_features& features,
                            const NamedParameters& np)
{
  return semantic_clustering(graph, features, internal::semantic_clustering_options(np));
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_SEMANTIC_CLUSTERING_H
