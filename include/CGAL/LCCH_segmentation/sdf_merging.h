// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 4 of the method, second half: adjacent regions whose histograms of shape diameter
// function values are alike (earth mover's distance below a threshold) are merged.

#ifndef CGAL_LCCH_SEGMENTATION_SDF_MERGING_H
#define CGAL_LCCH_SEGMENTATION_SDF_MERGING_H

#include <CGAL/LCCH_segmentation/concave_convex_features.h>
#include <CGAL/LCCH_segmentation/internal/enum_names.h>
#include <CGAL/LCCH_segmentation/internal/point_cloud.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/parameters.h>
#include <CGAL/LCCH_segmentation/region_growing.h>
#include <CGAL/LCCH_segmentation/shape_diameter_function.h>

#include <CGAL/Union_find.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {

/*!
  \ingroup PkgLCCHSegmentationStage4
  Which range of SDF values the bins of a region's histogram span.
*/
enum class Sdf_histogram_normalization
{
  /// One range for the whole shape: the values of all its points, from the low to the high
  /// quantile (`Sdf_merging_options::range_quantile`). Regions of different thickness fill
  /// different bins, so their histograms differ. The default.
  global,
  /// The paper's eq. (14): each region's own range, from its low to its high quantile. Only
  /// the shape of the distribution is compared: a thin part and a thick part whose values are
  /// spread alike look the same, which is why this is not the default.
  per_region
};

/// \cond SKIP_IN_MANUAL
namespace internal {
inline const std::array<std::pair<Sdf_histogram_normalization, const char*>, 2>& sdf_histogram_normalization_names()
{
  static const std::array<std::pair<Sdf_histogram_normalization, const char*>, 2> names = {
      {{Sdf_histogram_normalization::global, "global"},
       {Sdf_histogram_normalization::per_region, "per_region"}}};
  return names;
}
} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationStage4
  The name of `value`: the enumerator's name.
  \throws std::invalid_argument if `value` is not one of the enumerators
*/
inline std::string to_string(Sdf_histogram_normalization value)
{
  return internal::enum_to_name(internal::sdf_histogram_normalization_names(), value, "Sdf_histogram_normalization");
}

/*!
  \ingroup PkgLCCHSegmentationStage4
  The enumerator named `name`, the inverse of `to_string()`.
  \throws std::invalid_argument if `name` names no enumerator; the message lists the valid names
*/
inline Sdf_histogram_normalization sdf_histogram_normalization_from_string(const std::string& name)
{
  return internal::enum_from_name(internal::sdf_histogram_normalization_names(), name, "sdf histogram normalization");
}

/*!
  \ingroup PkgLCCHSegmentationStage4

  The parameters of the SDF remerging of stage 4 (see `merge_regions_by_sdf()`).

  The distance of two regions is the earth mover's distance of their normalized histograms:
  in one dimension, the L1 distance between the cumulative histograms divided by the number
  of bins, that is the Wasserstein distance between the two distributions measured in units
  of the histogram range. It lies in [0, 1): 0 for equal histograms, the distance between the
  means when the histograms do not overlap.
*/
struct Sdf_merging_options
{
  /// Number of bins of a histogram, at least 1. Default 20: a resolution of 5% of the range
  /// (a third of the default threshold), and about five values per bin in a region of a
  /// hundred points.
  std::size_t number_of_bins = 20;

  /// The range of the bins.
  Sdf_histogram_normalization normalization = Sdf_histogram_normalization::global;

  /// The share of values ignored at each end when the range is taken, in [0, 0.5); values
  /// beyond the range go into the end bins. Default 0.01: a handful of extreme values (points
  /// on sharp edges, rays that slipped through a gap) would otherwise stretch the global range
  /// and squeeze every region into a few bins. 0 is the plain min-max of eq. (14).
  double range_quantile = 0.01;

  /// Adjacent regions merge while their distance is below this, in [0, 1]. Default 0.14, for
  /// the global normalization. The distance of histograms that do not overlap is the
  /// difference of their mean thickness in units of the range, and the range spans the
  /// shape's thinnest to its thickest part: two parts of distinct thickness are a large part
  /// of the range apart, while two pieces of one part differ only by sampling noise and, on a
  /// part that thickens smoothly (a cone, a limb), by the difference of their mean thickness.
  /// On the generator's shapes halves of one part are at most 0.015 apart, the snowman's head
  /// and middle spheres 0.18.
  double threshold = 0.14;

  /// Pairs whose common border has at least this share of concave relations (values at or
  /// below minus the planar threshold) do not merge, whatever their SDF: a concave border is a
  /// part boundary by the minima rule, and two parts of equal thickness (a table leg as thick
  /// as the top) would otherwise merge. A value above 1 turns the veto off (the paper's stage 4). Used only
  /// when the features are given to the merging.
  double maximum_concave_border_share = 0.5;

  /// Pairs whose common border has at least this share of convex relations (values at or above
  /// the planar threshold) and few concave ones (`maximum_concave_per_convex`) merge whatever
  /// their SDF (unless `maximum_convex_thickness_ratio` says otherwise), before any other pair:
  /// by the minima rule a convex crease lies inside a part, not between two (the top and the
  /// side faces of a table's slab, the cap and the wall of a tube, the rim and the wall of a
  /// cup), and their thicknesses differ because the SDF measures across the slab on one face and
  /// along it on the other. A value above 1 turns this off. Used only when the features are
  /// given to the merging.
  double minimum_convex_border_share = 0.3;

  /// A convex border holds at most this many concave relations per convex one, in [0, 1].
  /// Default 0.1: noise and the points where a crease meets a concave corner put a few concave
  /// relations on a convex crease, while along a border that mixes convex and concave stretches
  /// neither rule applies. On a cloud that stage 0 smoothed the noise left tilts more of a
  /// crease's relations, and `segment_point_set()` doubles this (see the manual).
  double maximum_concave_per_convex = 0.1;

  /// The convex-border rule waives the thickness test, not the neck: a pair whose median SDFs
  /// differ by more than this factor merges along a convex border only if it also meets
  /// through a neck of at least `minimum_neck`. The rim of a thin part, a fish's fin or tail, a
  /// finger, is a convex crease, and where it runs into a thicker part it meets a patch of
  /// that part along a short stretch: attached there, not a face of one part with it (the tail
  /// of fish 223 of the Princeton benchmark took a large patch of the body that way). The faces
  /// of one part meet along borders as long as the faces: a side face of a slab of thickness `t`
  /// and length `L` meets the big face through a neck of about `2 sqrt(L / t)` (6 to 7 on the
  /// generator's table top), a tube's cap meets its wall through about `4 sqrt(pi)`, 7. At
  /// least 1; infinity: the convex rule needs no neck (as before). Default 1.5: on the 95
  /// Princeton models at sampling seeds 1, 2 and 3, 1-RI 0.0991, 0.1049 and 0.1078 (infinity)
  /// to 0.0995, 0.1012 and 0.1045 (mean 0.1039 to 0.1017; over the seeds Fish 0.205 to 0.182,
  /// Fourleg 0.210 to 0.197, Bird 0.077 to 0.071, Hand 0.147 to 0.149); 1.25: 0.0988, 0.1036,
  /// 0.1040; 2: 0.0987, 0.1039, 0.1050. With neck 1 instead of 3 for these pairs, 1.5: 0.0990,
  /// 0.1027, 0.1044; with neck 1 and any ratio: 0.1013, 0.1054, 0.1062 (a narrow convex border
  /// between pieces of equal thickness, on a hand's knuckles or a bust's face, is mostly a
  /// crease within one part).
  double maximum_convex_thickness_ratio = 1.5;

  /// Pairs merged on their SDF alone (not along a convex border, or along one between parts of
  /// unlike thickness: `maximum_convex_thickness_ratio`) must meet along a border at least this
  /// long relative to the smaller region: the neck of a pair is the number of
  /// border points on the side that has fewer of them, divided by the square root of the
  /// number of points of the smaller region, a ratio of a length to the square root of an
  /// area that does not depend on the density. By the short-cut rule parts are attached
  /// through narrow necks: a finger meets the palm, an arm the torso, along its cross-section,
  /// short beside its own extent, while two pieces of one part share a long border. For a
  /// tube of radius r and length L meeting a larger part at its end, with k = 16 neighbors
  /// (a border band about two points wide), the neck is about 2 sqrt(2 pi r / L): 3 keeps
  /// apart tubes longer than about 2.8 radii. Default 3. On the 95 Princeton models (20,000
  /// points, threshold 0.08) mean 1 - RI was 0.2144 without the neck, 0.2038 at 1.5, 0.2005
  /// at 2, 0.1983 at 3, 0.2020 at 4 and 0.2103 at 6. 0 turns this off (the paper's stage 4).
  /// Used only when the features are given to the merging.
  double minimum_neck = 3.;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

inline void check_sdf_merging_options(const Sdf_merging_options& o)
{
  if(!(o.maximum_concave_border_share >= 0.))
    throw Invalid_input_error("sdf_merging.maximum_concave_border_share must be non-negative");
  if(!(o.minimum_convex_border_share >= 0.))
    throw Invalid_input_error("sdf_merging.minimum_convex_border_share must be non-negative");
  if(!(o.maximum_concave_per_convex >= 0. && o.maximum_concave_per_convex <= 1.))
    throw Invalid_input_error("sdf_merging.maximum_concave_per_convex must lie in [0, 1], got " +
                              std::to_string(o.maximum_concave_per_convex));
  if(!(o.minimum_neck >= 0.))
    throw Invalid_input_error("sdf_merging.minimum_neck must be non-negative");
  if(!(o.maximum_convex_thickness_ratio >= 1.))
    throw Invalid_input_error("sdf_merging.maximum_convex_thickness_ratio must be at least 1 (infinity: off), got " +
                              std::to_string(o.maximum_convex_thickness_ratio));
  if(o.number_of_bins < 1)
    throw Invalid_input_error("sdf_merging.number_of_bins must be at least 1");
  if(!(o.range_quantile >= 0. && o.range_quantile < 0.5))
    throw Invalid_input_error("sdf_merging.range_quantile must lie in [0, 0.5), got " +
                              std::to_string(o.range_quantile));
  if(!(o.threshold >= 0. && o.threshold <= 1.))
    throw Invalid_input_error("sdf_merging.threshold must lie in [0, 1], got " + std::to_string(o.threshold));
}

// The low and high quantiles of non-empty values (reordered): the values at ranks
// floor(q (N-1)) and ceil((1-q) (N-1)).
inline std::pair<double, double> quantile_range(std::vector<double>& values, double q)
{
  CGAL_precondition(!values.empty());
  const double last = double(values.size() - 1);
  const std::size_t low = std::size_t(std::floor(q * last));
  const std::size_t high = std::size_t(std::ceil((1. - q) * last));
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(low), values.end());
  const double a = values[low];
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(high), values.end());
  const double b = values[high];
  return std::make_pair(a, b);
}

// The cumulative normalized histogram of `values` (not empty) over [low, high], values outside
// clamped into the end bins; a degenerate range puts every value into the middle bin.
inline std::vector<double> cumulative_sdf_histogram(const std::vector<double>& values, double low,
                                                    double high, std::size_t bins)
{
  std::vector<double> histogram(bins, 0.);
  for(double v : values)
  {
    std::size_t b = bins / 2;
    if(high > low)
    {
      const double x = (v - low) / (high - low) * double(bins);
      b = x <= 0. ? 0 : (x >= double(bins) ? bins - 1 : (std::min)(bins - 1, std::size_t(x)));
    }
    histogram[b] += 1.;
  }
  double cumulative = 0.;
  for(double& h : histogram)
  {
    cumulative += h;
    h = cumulative / double(values.size());
  }
  return histogram;
}

// The 1D earth mover's distance of two histograms given as cumulative histograms: the L1
// distance of the cumulative histograms divided by the number of bins, in [0, 1).
inline double earth_movers_distance(const std::vector<double>& cumulative_a,
                                    const std::vector<double>& cumulative_b)
{
  CGAL_precondition(cumulative_a.size() == cumulative_b.size() && !cumulative_a.empty());
  double sum = 0.;
  for(std::size_t k = 0; k < cumulative_a.size(); ++k)
    sum += std::abs(cumulative_a[k] - cumulative_b[k]);
  return sum / double(cumulative_a.size());
}

// The SDF values of the regions as they merge: per region its values, their upper median and
// their cumulative histogram, over the global range of the values or the region's own.
class Sdf_region_histograms
{
public:
  Sdf_region_histograms(const std::vector<std::size_t>& region_of_point, std::size_t R, const std::vector<double>& sdf,
                        const Sdf_merging_options& options)
    : m_values(R), m_cumulative(R), m_median(R, 0.), m_options(options)
  {
    std::vector<double> all;
    for(std::size_t i = 0; i < sdf.size(); ++i)
      if(sdf[i] != no_sdf_value && std::isfinite(sdf[i]))
      {
        m_values[region_of_point[i]].push_back(sdf[i]);
        all.push_back(sdf[i]);
      }
    if(all.empty())
      return;
    m_global_range = quantile_range(all, options.range_quantile);
    for(std::size_t r = 0; r < R; ++r)
      update(r);
  }

  bool has_values(std::size_t r) const { return !m_values[r].empty(); }
  double distance(std::size_t a, std::size_t b) const { return earth_movers_distance(m_cumulative[a], m_cumulative[b]); }
  // Whether the median SDFs of a pair (both with values) differ by more than `ratio`.
  bool unlike(std::size_t a, std::size_t b, double ratio) const
  {
    return (std::max)(m_median[a], m_median[b]) > ratio * (std::min)(m_median[a], m_median[b]);
  }
  // The values of b join those of a.
  void merge(std::size_t a, std::size_t b)
  {
    m_values[a].insert(m_values[a].end(), m_values[b].begin(), m_values[b].end());
    std::vector<double>().swap(m_values[b]);
    update(a);
  }

private:
  void update(std::size_t r)
  {
    if(m_values[r].empty())
      return;
    m_median[r] = median(m_values[r]);
    std::pair<double, double> range = m_global_range;
    if(m_options.normalization == Sdf_histogram_normalization::per_region)
    {
      std::vector<double> copy = m_values[r];
      range = quantile_range(copy, m_options.range_quantile);
    }
    m_cumulative[r] = cumulative_sdf_histogram(m_values[r], range.first, range.second, m_options.number_of_bins);
  }

  std::vector<std::vector<double> > m_values, m_cumulative;
  std::vector<double> m_median;
  std::pair<double, double> m_global_range;
  const Sdf_merging_options& m_options;
};

// One side of a border between regions: the graph entries from its points across the border,
// concave and convex ones among them, and the points that have such an entry.
struct Sdf_border_side
{
  std::size_t total = 0, concave = 0, convex = 0;
  std::vector<std::size_t> points; // sorted

  void absorb(const Sdf_border_side& other)
  {
    total += other.total;
    concave += other.concave;
    convex += other.convex;
    // A point may have neighbors in both merging regions: its sides join as sets.
    std::vector<std::size_t> joined;
    std::set_union(points.begin(), points.end(), other.points.begin(), other.points.end(), std::back_inserter(joined));
    points.swap(joined);
  }
};

// The borders of the regions as they merge, with, when the features are given, the kinds of
// their entries and the points on each side.
class Sdf_region_borders
{
public:
  Sdf_region_borders(const Neighborhood_graph& graph, const std::vector<std::size_t>& region_of_point, std::size_t R,
                     const Concave_convex_features* features)
    : m_size(R, 0), m_features(features)
  {
    for(std::size_t r : region_of_point)
      ++m_size[r];
    m_adjacency = Region_adjacency_graph<Sdf_border_side>(
      graph, region_of_point, R, [features](Sdf_border_side& side, std::size_t i, std::size_t e) {
        if(features == nullptr)
          return;
        ++side.total;
        if(side.points.empty() || side.points.back() != i)
          side.points.push_back(i);
        const double c = features->relation(e);
        if(c <= -features->thresholds().planar)
          ++side.concave;
        else if(c >= features->thresholds().planar)
          ++side.convex;
      });
  }

  const std::vector<Region_adjacency_graph<Sdf_border_side>::Neighbor>& adjacent(std::size_t r) const
  {
    return m_adjacency.neighbors(r);
  }

  // At least `share` of the border entries are concave (never without the features).
  bool concave(std::size_t a, std::size_t b, double share) const
  {
    const Sdf_border_side c = both_sides(a, b);
    return c.total > 0 && double(c.concave) >= share * double(c.total);
  }
  // At least `share` of the border entries are convex, and at most `concave_per_convex` concave
  // ones per convex one.
  bool convex(std::size_t a, std::size_t b, double share, double concave_per_convex) const
  {
    const Sdf_border_side c = both_sides(a, b);
    return c.total > 0 && double(c.convex) >= share * double(c.total) &&
           double(c.concave) <= concave_per_convex * double(c.convex);
  }
  // The border has fewer points on its smaller side than `minimum_neck` times the square root of
  // the smaller region's size (never without the features or with `minimum_neck` 0).
  bool narrow_neck(std::size_t a, std::size_t b, double minimum_neck) const
  {
    if(m_features == nullptr || minimum_neck <= 0.)
      return false;
    const Sdf_border_side* ab = m_adjacency.border(a, b);
    const Sdf_border_side* ba = m_adjacency.border(b, a);
    if(ab == nullptr || ba == nullptr)
      return true;
    const double side = double((std::min)(ab->points.size(), ba->points.size()));
    return side < minimum_neck * std::sqrt(double((std::min)(m_size[a], m_size[b])));
  }

  // Region b goes into a: its borders become a's.
  void merge(std::size_t a, std::size_t b)
  {
    m_adjacency.merge(a, b);
    m_size[a] += m_size[b];
  }

private:
  // The counts of the entries across the border, from both sides (none if not adjacent).
  Sdf_border_side both_sides(std::size_t a, std::size_t b) const
  {
    Sdf_border_side c;
    for(const Sdf_border_side* side : {m_adjacency.border(a, b), m_adjacency.border(b, a)})
      if(side != nullptr)
      {
        c.total += side->total;
        c.concave += side->concave;
        c.convex += side->convex;
      }
    return c;
  }

  Region_adjacency_graph<Sdf_border_side> m_adjacency;
  std::vector<std::size_t> m_size;
  const Concave_convex_features* m_features;
};

// Stage 4 remerging. `region_of_point[i]` in 0..number_of_regions-1; `mergeable[r] == 0` for
// regions that never merge (the boundary regions); `sdf` may hold `no_sdf_value`. Repeatedly
// merges the adjacent pair of mergeable regions (adjacent: some graph edge joins them) whose
// histograms are closest, while that distance is below the threshold; ties go to the pair
// of smallest ids. A region without any SDF value merges only across a convex border (with the
// features). Returns the new region of every
// point, ids contiguous in the order of first appearance by point index.
inline std::vector<std::size_t> merge_regions_by_sdf(const std::vector<std::size_t>& region_of_point,
                                                     std::size_t number_of_regions,
                                                     const std::vector<char>& mergeable,
                                                     const Neighborhood_graph& graph,
                                                     const std::vector<double>& sdf,
                                                     const Sdf_merging_options& options,
                                                     const Concave_convex_features* features = nullptr)
{
  check_sdf_merging_options(options);
  const std::size_t n = region_of_point.size();
  const std::size_t R = number_of_regions;
  CGAL_precondition(graph.number_of_points() == n && sdf.size() == n && mergeable.size() == R);
  for(std::size_t r : region_of_point)
    CGAL_precondition(r < R);
  Sdf_region_histograms histograms(region_of_point, R, sdf, options);
  Sdf_region_borders borders(graph, region_of_point, R, features);

  // A region without a value (its rays escaped: an open or one-sided part) has no thickness to
  // compare, but a convex border joins regions whatever their thickness.
  const auto candidate = [&](std::size_t r) { return mergeable[r] != 0; };
  typedef std::tuple<double, std::size_t, std::size_t> Entry; // (distance, smaller id, larger id)
  std::set<Entry> queue;
  std::map<std::pair<std::size_t, std::size_t>, double> distance_of;
  const auto push = [&](std::size_t a, std::size_t b) {
    if(a > b)
      std::swap(a, b);
    if(borders.concave(a, b, options.maximum_concave_border_share))
      return;
    // A convex border merges first (distance -1, below any threshold), unless it joins parts of
    // unlike thickness through a narrow neck; other pairs merge on their SDF, if their border
    // is not a narrow neck.
    const bool narrow = borders.narrow_neck(a, b, options.minimum_neck);
    const bool thicknesses = histograms.has_values(a) && histograms.has_values(b);
    const bool convex = borders.convex(a, b, options.minimum_convex_border_share,
                                       options.maximum_concave_per_convex) &&
                        !(narrow && thicknesses && histograms.unlike(a, b, options.maximum_convex_thickness_ratio));
    if(!convex && !thicknesses)
      return;
    if(!convex && narrow)
      return;
    const double d = convex ? -1. : histograms.distance(a, b);
    queue.insert(Entry(d, a, b));
    distance_of[std::make_pair(a, b)] = d;
  };
  const auto erase = [&](std::size_t a, std::size_t b) {
    if(a > b)
      std::swap(a, b);
    const auto it = distance_of.find(std::make_pair(a, b));
    if(it == distance_of.end())
      return;
    queue.erase(Entry(it->second, a, b));
    distance_of.erase(it);
  };
  for(std::size_t a = 0; a < R; ++a)
    if(candidate(a))
      for(const auto& nb : borders.adjacent(a))
        if(nb.region > a && candidate(nb.region))
          push(a, nb.region);

  CGAL::Union_find<std::size_t> sets;
  std::vector<CGAL::Union_find<std::size_t>::handle> set_of(R);
  for(std::size_t r = 0; r < R; ++r)
    set_of[r] = sets.make_set(r);
  while(!queue.empty() && std::get<0>(*queue.begin()) < options.threshold)
  {
    const std::size_t a = std::get<1>(*queue.begin()), b = std::get<2>(*queue.begin());
    // b goes into a: a's pairs and b's pairs are stale.
    for(const auto& nb : borders.adjacent(a))
      erase(a, nb.region);
    for(const auto& nb : borders.adjacent(b))
      erase(b, nb.region);
    borders.merge(a, b);
    histograms.merge(a, b);
    sets.unify_sets(set_of[a], set_of[b]);
    for(const auto& nb : borders.adjacent(a))
      if(candidate(nb.region))
        push(a, nb.region);
  }

  // The output numbers the merged regions by first appearance, so which region of a set is its
  // representative does not matter.
  std::vector<std::size_t> result(n);
  for(std::size_t i = 0; i < n; ++i)
    result[i] = *sets.find(set_of[region_of_point[i]]);
  return relabel_by_first_appearance(result, R);
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationStage4

  Stage 4's remerging of the regions by their shape diameters: adjacent regions (a graph edge
  joins them) that are not boundary regions merge, the pair whose SDF histograms are closest
  first, while that distance is below `Sdf_merging_options::threshold`. A merged region is a
  boundary region only if all its parts were; ids stay contiguous, in order of first appearance
  by point index. A region without any SDF value (every ray of its points escaped, as on an open
  or one-sided part) has no thickness to compare: it merges only across a convex border
  (`Sdf_merging_options::minimum_convex_border_share`), which joins regions whatever their
  thickness.

  \param graph the neighborhood graph (stage 0).
  \param features the concave-convex features over `graph` (stage 1), for the kinds of the
         borders (see `Sdf_merging_options`).
  \param sdf one shape diameter per point, `no_sdf_value` where there is none (see
         `compute_shape_diameter_function()`).
  \param regions the regions of stage 3, merged in place.
  \param options the parameters.
  \throws Invalid_input_error if a setting is out of its range, or the sizes of `sdf` or
          `regions.region_of_point` are not the number of points.
*/
inline void merge_regions_by_sdf(const Neighborhood_graph& graph, const Concave_convex_features& features,
                                 const std::vector<double>& sdf, Regions& regions,
                                 const Sdf_merging_options& options = Sdf_merging_options())
{
  const std::size_t n = graph.number_of_points();
  if(sdf.size() != n || regions.region_of_point.size() != n)
    throw Invalid_input_error("merge_regions_by_sdf: " + std::to_string(sdf.size()) + " shape diameters and " +
                              std::to_string(regions.region_of_point.size()) + " region ids for " +
                              std::to_string(n) + " points");
  std::vector<char> mergeable(regions.number_of_regions());
  for(std::size_t r = 0; r < mergeable.size(); ++r)
    mergeable[r] = regions.region_kind[r] != Region_kind::boundary;
  const std::vector<std::size_t> merged = internal::merge_regions_by_sdf(
    regions.region_of_point, regions.number_of_regions(), mergeable, graph, sdf, options, &features);
  std::vector<Region_kind> kinds(internal::number_of_ids(merged), Region_kind::boundary);
  for(std::size_t i = 0; i < merged.size(); ++i)
  {
    const Region_kind old = regions.region_kind[regions.region_of_point[i]];
    if(kinds[merged[i]] == Region_kind::boundary || old != Region_kind::boundary)
      kinds[merged[i]] = old;
  }
  regions.region_of_point = merged;
  regions.region_kind = kinds;
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_SDF_MERGING_H
