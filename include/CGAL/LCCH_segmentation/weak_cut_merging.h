// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 5, after the graph cut (not in the paper): adjacent segments merge when their border is
// not a cheap cut, the converse of the concave splitting.

#ifndef CGAL_LCCH_SEGMENTATION_WEAK_CUT_MERGING_H
#define CGAL_LCCH_SEGMENTATION_WEAK_CUT_MERGING_H

#include <CGAL/LCCH_segmentation/concave_convex_features.h>
#include <CGAL/LCCH_segmentation/concave_splitting.h>
#include <CGAL/LCCH_segmentation/internal/point_cloud.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/parameters.h>
#include <CGAL/LCCH_segmentation/region_growing.h>

#include <CGAL/Union_find.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {

/*!
  \ingroup PkgLCCHSegmentationStage5
  The parameters of the merging across weak cuts (see `merge_across_weak_cuts()`).
*/
struct Weak_cut_merging_options
{
  /// Merge at all. Default true.
  bool enabled = true;
  /// Two adjacent segments `A` and `B` merge when `sqrt(n)` times the normalized cut between
  /// them (in the graph of `A` and `B` alone, weighted as in `Concave_split_options`) is at
  /// least this, `n` the number of points: their border is too long, or too little concave, to
  /// be a cut the splitting would take. Default 5.
  double minimum_normalized_cut = 5.;
  /// Scale of the concavity in the edge weight, as in stage 5. Default 0.05.
  double concavity_scale = 0.05;
  /// Weight floor, as in `Concave_split_options`. Default 0.001.
  double weight_floor = 1e-3;
  /// When shape diameters are given, two segments whose median shape diameters differ by at
  /// most this factor also merge when `sqrt(m)` times their normalized cut is at least
  /// `like_minimum_part_normalized_cut`, `m` the number of points of the smaller one: the
  /// border measured against the segment it would cut off. Pieces of one body of one thickness
  /// (a noisy sphere cut into patches) meet along borders as long as the pieces are wide,
  /// while a part cut off along a concave crease or a neck scores low whatever its size. A
  /// segment most of whose sampled points have no shape diameter (a one-sided view, whose
  /// rays escape) has no median thickness and counts as alike to any. A ratio below 1 holds
  /// for no pair. Default 1.2.
  double like_thickness_ratio = 1.2;
  /// The bound of pairs of like thickness (see `like_thickness_ratio`). Default 0.5.
  double like_minimum_part_normalized_cut = 0.5;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

inline void check_weak_cut_merging_options(const Weak_cut_merging_options& o)
{
  check_bound(o.minimum_normalized_cut, "weak_cut_merging.minimum_normalized_cut", " (infinity: never)", false);
  if(!(o.like_thickness_ratio >= 0.) || !std::isfinite(o.like_thickness_ratio))
    throw Invalid_input_error("weak_cut_merging.like_thickness_ratio must be finite and non-negative (below 1: no pair), got " +
                              std::to_string(o.like_thickness_ratio));
  check_bound(o.like_minimum_part_normalized_cut, "weak_cut_merging.like_minimum_part_normalized_cut", " (infinity: never)", false);
  if(!(o.concavity_scale > 0.) || !std::isfinite(o.concavity_scale))
    throw Invalid_input_error("weak_cut_merging.concavity_scale must be finite and positive, got " +
                              std::to_string(o.concavity_scale));
}

// How far `value` exceeds `bound`: at least 1 when it reaches it (a bound of 0 is always
// exceeded, an infinite one never).
inline double exceeds(double value, double bound)
{
  return bound > 0. ? value / bound : std::numeric_limits<double>::infinity();
}

// The weight of the entries from one side of a border across it.
struct Border_weight
{
  double weight = 0.;
  void absorb(const Border_weight& other) { weight += other.weight; }
};

// The adjacency of segments with the weights of the kNN entries within and between them, kept
// up to date as segments merge. Weights come from `weight(entry)`.
class Segment_borders
{
public:
  typedef Region_adjacency_graph<Border_weight>::Neighbor Neighbor;

  template <typename EntryWeight>
  Segment_borders(const Neighborhood_graph& graph, const std::vector<std::size_t>& labels, std::size_t K,
                  const EntryWeight& weight)
    : m_inside(K, 0.), m_size(K, 0.)
  {
    for(std::size_t i = 0; i < labels.size(); ++i)
    {
      m_size[labels[i]] += 1.;
      for(std::size_t e = graph.entry_begin(i); e < graph.entry_end(i); ++e)
        if(graph.target(e) != i && labels[graph.target(e)] == labels[i])
          m_inside[labels[i]] += weight(e);
    }
    m_adjacency = Region_adjacency_graph<Border_weight>(
      graph, labels, K, [&](Border_weight& side, std::size_t, std::size_t e) { side.weight += weight(e); });
  }

  // The neighbors of a segment, by increasing id; none once it merged into another.
  const std::vector<Neighbor>& borders(std::size_t a) const { return m_adjacency.neighbors(a); }
  double size(std::size_t a) const { return m_size[a]; }

  // The weight of the entries between a and b. The graph is symmetric, so the two directions
  // agree up to rounding: average them.
  double weight_between(std::size_t a, std::size_t b) const
  {
    double between = 0.;
    for(const Border_weight* side : {m_adjacency.border(a, b), m_adjacency.border(b, a)})
      if(side != nullptr)
        between += 0.5 * side->weight;
    return between;
  }

  // W / vol(A) + W / vol(B) in the graph of A and B alone.
  double normalized_cut(std::size_t a, std::size_t b) const
  {
    const double w = weight_between(a, b);
    const double va = m_inside[a] + w, vb = m_inside[b] + w;
    return va > 0. && vb > 0. ? w / va + w / vb : 0.;
  }

  // b into a.
  void merge(std::size_t a, std::size_t b)
  {
    m_inside[a] += m_inside[b] + weight_between(a, b) * 2.;
    m_size[a] += m_size[b];
    m_adjacency.merge(a, b);
  }

private:
  std::vector<double> m_inside; // weight of the entries within a segment (both directions)
  std::vector<double> m_size;   // points
  Region_adjacency_graph<Border_weight> m_adjacency;
};

// The median shape diameter of every segment, taken again when segments merge. Without shape
// diameters no pair is alike. The SDF sampled every `sample_stride`-th point (indices 0, s,
// 2s, ...); when most of a segment's sampled points have no value, the median over its samples
// is no value either, and the few that have one (rays that met a far wall through the open
// side of a scan) do not stand for the segment.
class Segment_thickness
{
public:
  Segment_thickness(const std::vector<double>* sdf, const std::vector<std::size_t>& labels, std::size_t K,
                    std::size_t sample_stride)
    : m_values(sdf != nullptr ? K : 0), m_without(K, 0), m_median(K, 0.)
  {
    if(sdf == nullptr)
      return;
    for(std::size_t i = 0; i < labels.size(); ++i)
      if(is_shape_diameter((*sdf)[i]))
        m_values[labels[i]].push_back((*sdf)[i]);
      else if(i % sample_stride == 0)
        ++m_without[labels[i]];
    for(std::size_t a = 0; a < K; ++a)
      m_median[a] = known_median(a);
  }

  // The median shape diameter of a, 0 when it has none (or without shape diameters).
  double median_of(std::size_t a) const { return m_median[a]; }

  // Whether the medians of a and b differ by at most `ratio`. A segment without a median shape
  // diameter (the rays of its points escaped through the open side of a scan) has no thickness
  // to tell it apart, so it is alike to any.
  bool alike(std::size_t a, std::size_t b, double ratio) const
  {
    if(m_values.empty())
      return false;
    if(!(m_median[a] > 0.) || !(m_median[b] > 0.))
      return true;
    const double high = (std::max)(m_median[a], m_median[b]), low = (std::min)(m_median[a], m_median[b]);
    return high / low <= ratio;
  }

  // b into a.
  void merge(std::size_t a, std::size_t b)
  {
    if(m_values.empty())
      return;
    m_values[a].insert(m_values[a].end(), m_values[b].begin(), m_values[b].end());
    std::vector<double>().swap(m_values[b]);
    m_without[a] += m_without[b];
    m_without[b] = 0;
    m_median[a] = known_median(a);
  }

private:
  // 0 (no value) when the sampled points without a value outnumber those with one.
  double known_median(std::size_t a) const
  {
    return m_without[a] > m_values[a].size() ? 0. : median(m_values[a]);
  }

  std::vector<std::vector<double> > m_values;
  std::vector<std::size_t> m_without; // sampled points without a value
  std::vector<double> m_median;
};

// merge_across_weak_cuts(), with or without shape diameters (`sdf` may be null).
inline std::vector<std::size_t> merge_across_weak_cuts(const Neighborhood_graph& graph,
                                                       const Concave_convex_features& features,
                                                       std::vector<std::size_t> labels,
                                                       const Weak_cut_merging_options& options,
                                                       const std::vector<double>* sdf, std::size_t sdf_sample_stride)
{
  internal::check_weak_cut_merging_options(options);
  const std::size_t n = graph.number_of_points();
  if(sdf != nullptr && sdf->size() != n)
    throw Invalid_input_error("merge_across_weak_cuts: " + std::to_string(sdf->size()) + " shape diameters for " +
                              std::to_string(n) + " points");
  if(sdf_sample_stride < 1)
    throw Invalid_input_error("merge_across_weak_cuts: the sample stride of the shape diameters must be at least 1");
  const std::size_t K = internal::number_of_ids(labels);
  if(!options.enabled || n == 0 || K < 2)
    return internal::relabel_by_first_appearance(labels, K);
  internal::Segment_borders borders(graph, labels, K, [&](std::size_t e) {
    return internal::cut_weight(features.relation(e), options.concavity_scale, options.weight_floor);
  });
  const bool use_sdf = sdf != nullptr && options.like_thickness_ratio >= 1. &&
                       std::isfinite(options.like_minimum_part_normalized_cut);
  internal::Segment_thickness thickness(use_sdf ? sdf : nullptr, labels, K, sdf_sample_stride);
  const double root_n = std::sqrt(double(n));
  // How far the pair exceeds its bounds: merged while at least 1.
  const auto priority = [&](std::size_t a, std::size_t b) {
    const double c = borders.normalized_cut(a, b);
    const double whole = internal::exceeds(root_n * c, options.minimum_normalized_cut);
    if(!thickness.alike(a, b, options.like_thickness_ratio))
      return whole;
    return (std::max)(whole, internal::exceeds(std::sqrt((std::min)(borders.size(a), borders.size(b))) * c,
                                               options.like_minimum_part_normalized_cut));
  };
  CGAL::Union_find<std::size_t> sets;
  std::vector<CGAL::Union_find<std::size_t>::handle> set_of(K);
  for(std::size_t a = 0; a < K; ++a)
    set_of[a] = sets.make_set(a);
  for(;;)
  {
    double best = -1.;
    std::size_t best_a = 0, best_b = 0;
    for(std::size_t a = 0; a < K; ++a)
      for(const internal::Segment_borders::Neighbor& nb : borders.borders(a))
        if(nb.region > a)
        {
          const double s = priority(a, nb.region);
          if(s > best)
          {
            best = s;
            best_a = a;
            best_b = nb.region;
          }
        }
    if(!(best >= 1.))
      break;
    borders.merge(best_a, best_b);
    thickness.merge(best_a, best_b);
    sets.unify_sets(set_of[best_a], set_of[best_b]);
  }
  // The output numbers the merged segments by first appearance, so which label of a set is its
  // representative does not matter.
  for(std::size_t& l : labels)
    l = *sets.find(set_of[l]);
  return internal::relabel_by_first_appearance(labels, K);
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationStage5

  Merges adjacent segments whose border is not a cheap cut: the converse of
  `split_at_concave_cuts()`. For two adjacent segments `A` and `B`, with `W` the summed weight of
  the kNN edges between them and `vol(A)`, `vol(B)` those of the edges of each within `A` and
  `B`, the score is `sqrt(n) (W / vol(A) + W / vol(B))`. A pair qualifies when its score is at
  least `minimum_normalized_cut`; the pair that exceeds it by the largest factor merges, the
  scores of the merged segment are updated, and so on, until no pair qualifies: a small patch,
  or a patch cut off along a line that is hardly concave, joins its neighbor; parts separated
  by a concave crease or a neck stay apart. When `sdf` is given, a pair whose median shape
  diameters (over the points with a value; the medians of merged segments are taken again)
  differ by at most `like_thickness_ratio`, or one of which has no median (most of the points
  the SDF sampled, every `sdf_sample_stride`-th one, have no value), also
  qualifies when `sqrt(m)` times its normalized cut is at least
  `like_minimum_part_normalized_cut`, `m` the points of the smaller segment.

  Deterministic: ties are broken by the smaller labels.

  \return the labels after merging, contiguous `0..K'-1` in order of first appearance
  \param graph the kNN graph
  \param features the stage-1 features over it
  \param labels one label per point
  \param sdf one shape diameter per point (`no_sdf_value`, or any value that is not finite and
         positive, where there is none), as `compute_shape_diameter_function()` computes it
  \param options the parameters
  \param sdf_sample_stride the `Sdf_options::sample_stride` that `sdf` was computed with (the
         default is its default): only the points it sampled count toward a segment's points
         without a value
  \throws Invalid_input_error if the size of `sdf` is not the number of points, or
          `sdf_sample_stride` is 0
*/
inline std::vector<std::size_t> merge_across_weak_cuts(const Neighborhood_graph& graph,
                                                       const Concave_convex_features& features,
                                                       std::vector<std::size_t> labels, const std::vector<double>& sdf,
                                                       const Weak_cut_merging_options& options = Weak_cut_merging_options(),
                                                       std::size_t sdf_sample_stride = 4)
{
  return internal::merge_across_weak_cuts(graph, features, std::move(labels), options, &sdf, sdf_sample_stride);
}

/*!
  \ingroup PkgLCCHSegmentationStage5
  The same without shape diameters: only the normalized cut decides.
*/
inline std::vector<std::size_t> merge_across_weak_cuts(const Neighborhood_graph& graph,
                                                       const Concave_convex_features& features,
                                                       std::vector<std::size_t> labels,
                                                       const Weak_cut_merging_options& options = Weak_cut_merging_options())
{
  return internal::merge_across_weak_cuts(graph, features, std::move(labels), options, nullptr, 1);
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_WEAK_CUT_MERGING_H
