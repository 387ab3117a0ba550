// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 3 of the method: variational merging of over-segmented regions with quadric proxies,
// on the narrow band of adjacent regions, with a global priority queue.

#ifndef CGAL_LCCH_SEGMENTATION_VARIATIONAL_MERGING_H
#define CGAL_LCCH_SEGMENTATION_VARIATIONAL_MERGING_H

#include <CGAL/LCCH_segmentation/internal/enum_names.h>
#include <CGAL/LCCH_segmentation/internal/point_cloud.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/parameters.h>
#include <CGAL/LCCH_segmentation/quadric_proxy.h>
#include <CGAL/LCCH_segmentation/region_growing.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <optional>
#include <queue>
#include <tuple>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {

/*!
  \ingroup PkgLCCHSegmentationStage3
  How stage 3 prices the merge of two adjacent regions (the paper does not say).
*/
enum class Merging_pair_cost
{
  /// The mean squared distance of the points of both regions to a proxy fitted to their union.
  union_fit,
  /// \f$\max(E(R_j, Q_i), E(R_i, Q_j))\f$: the error of each region's points to the other's proxy.
  cross_error
};

/// \cond SKIP_IN_MANUAL
namespace internal {
inline const std::array<std::pair<Merging_pair_cost, const char*>, 2>& merging_pair_cost_names()
{
  static const std::array<std::pair<Merging_pair_cost, const char*>, 2> names = {
      {{Merging_pair_cost::union_fit, "union_fit"},
       {Merging_pair_cost::cross_error, "cross_error"}}};
  return names;
}
} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationStage3
  The name of `value`: the enumerator's name.
  \throws std::invalid_argument if `value` is not one of the enumerators
*/
inline std::string to_string(Merging_pair_cost value)
{
  return internal::enum_to_name(internal::merging_pair_cost_names(), value, "Merging_pair_cost");
}

/*!
  \ingroup PkgLCCHSegmentationStage3
  The enumerator named `name`, the inverse of `to_string()`.
  \throws std::invalid_argument if `name` names no enumerator; the message lists the valid names
*/
inline Merging_pair_cost merging_pair_cost_from_string(const std::string& name)
{
  return internal::enum_from_name(internal::merging_pair_cost_names(), name, "merging pair cost");
}

/*!
  \ingroup PkgLCCHSegmentationStage3
  The parameters of the variational merging (stage 3).
*/
struct Variational_merging_options
{
  /// The adaptive threshold is the value at this quantile of the non-zero initial pair costs,
  /// after dropping the outliers above Q3 + 3 IQR (the paper's "lowest 20 %").
  double quantile = 0.2;
  /// A floor under the adaptive threshold, as a relative RMS error: a union that one quadric
  /// fits within this fraction of its size is one surface, whatever the cost distribution.
  /// Without it, a shape made only of well-fitting pieces (an over-segmented ellipsoid) would
  /// stop merging at its quantile. Default 0.003.
  double error_floor = 0.003;
  /// A ceiling over the adaptive threshold, as a relative RMS error: a union that no quadric
  /// fits within this fraction of its size is not one surface. With few regions the quantile
  /// of a handful of pair costs is one of those costs, and the cheapest pair would always
  /// merge, even two spheres of a snowman; the ceiling stops that. Default 0.015.
  double error_ceiling = 0.015;
  /// A fixed threshold on the relative RMS error instead of the adaptive one. Default: none, the
  /// adaptive threshold.
  std::optional<double> threshold;
  /// How pairs are priced.
  Merging_pair_cost pair_cost = Merging_pair_cost::union_fit;
};

/*!
  \ingroup PkgLCCHSegmentationStage3
  What stage 3 did: the threshold it used, the number of merges and of proxy fits.
*/
struct Variational_merging_report
{
  double threshold = 0.;            ///< threshold on the relative RMS error of a union
  double noise = 0.;                ///< noise level of the samples (RMS distance to local planes)
  std::size_t merges = 0;           ///< number of merges
  std::size_t proxy_fits = 0;       ///< number of quadric fits
  std::size_t initial_pairs = 0;    ///< adjacent mergeable pairs at the start
};

/// \cond SKIP_IN_MANUAL
namespace internal {

inline void check_variational_merging_options(const Variational_merging_options& o)
{
  if(!(o.quantile >= 0. && o.quantile <= 1.))
    throw Invalid_input_error("variational_merging.quantile must lie in [0, 1], got " + std::to_string(o.quantile));
  if(!(o.error_floor >= 0.) || !(o.error_ceiling >= o.error_floor))
    throw Invalid_input_error("variational_merging.error_floor and error_ceiling must satisfy 0 <= floor <= ceiling, got " +
                              std::to_string(o.error_floor) + " and " + std::to_string(o.error_ceiling));
  if(o.threshold && !(*o.threshold >= 0.))
    throw Invalid_input_error("variational_merging.threshold must be non-negative, got " + std::to_string(*o.threshold));
}

template <typename NamedParameters>
Variational_merging_options variational_merging_options(const NamedParameters& np)
{
  const Variational_merging_options o = stage_options(
    np, [](const auto& options) { return options.variational_merging; }, Variational_merging_options());
  check_variational_merging_options(o);
  return o;
}

// The value at quantile q of the non-zero costs after dropping those above Q3 + 3 IQR.
inline double adaptive_threshold(std::vector<double> costs, double q)
{
  costs.erase(std::remove_if(costs.begin(), costs.end(), [](double c) { return !(c > 0.); }), costs.end());
  if(costs.empty())
    return 0.;
  std::sort(costs.begin(), costs.end());
  const auto at = [&](double t) { return costs[std::size_t(t * double(costs.size() - 1) + 0.5)]; };
  const double fence = at(0.75) + 3. * (at(0.75) - at(0.25));
  costs.erase(std::upper_bound(costs.begin(), costs.end(), fence), costs.end());
  return at(q);
}

// For every 8th point, the mean squared distance of the point and its neighbors to their
// least-squares plane.
inline std::vector<double> local_plane_residuals(const std::vector<Point>& points, const Neighborhood_graph& graph)
{
  std::vector<double> residuals;
  for(std::size_t i = 0; i < points.size(); i += 8)
  {
    std::vector<std::size_t> local(1, i);
    for(auto j : graph.neighbors(i))
      local.push_back(j);
    Quadric_proxy plane;
    plane.fit(points, local, 1e30); // a plane preference so large that the plane is kept
    residuals.push_back(plane.mean_squared_distance(points, local));
  }
  return residuals;
}

// The noise of the samples: the median of the local plane residuals. On a clean smooth surface
// it is the tiny curvature term (kappa h^2 / 2)^2; region fits cannot measure it, as they
// include misfit.
inline double squared_noise_level(const std::vector<Point>& points, const Neighborhood_graph& graph)
{
  return median(local_plane_residuals(points, graph));
}

// The regions of stage 3 as they merge: their points, their proxies and their adjacency, as
// sorted lists that follow the merges.
class Merged_regions
{
public:
  // A far outlier joins the region of its nearest points, but it must not shape that region's
  // proxy: a single point 1,000 sizes away makes the fit's RMS size, by which pair costs are
  // divided, a thousand times too large, and every pair of that region then merges. Points whose
  // spacing exceeds 20 times the median spacing are left out of the fits and of the errors (they
  // keep their region); a sampling never varies that much between neighbors.
  Merged_regions(const Neighborhood_graph& graph, Regions& regions, Merging_pair_cost pair_cost,
                 Variational_merging_report& report)
    : m_points(graph.points()), m_kind(regions.region_kind), m_pair_cost(pair_cost), m_report(report)
  {
    const std::size_t R = regions.number_of_regions();
    const std::vector<char> isolated = isolated_points(graph, 20.);
    // members: the points of a region, all of them (sorted); fitted: those not isolated. A
    // region of isolated points only is fitted on all its points, but they never enter another
    // region's fit: fitted[] stays free of isolated points through the merges.
    m_members.resize(R);
    m_fitted.resize(R);
    for(std::size_t i = 0; i < regions.region_of_point.size(); ++i)
    {
      m_members[regions.region_of_point[i]].push_back(i);
      if(!isolated[i])
        m_fitted[regions.region_of_point[i]].push_back(i);
    }
    m_proxy.resize(R);
    for(std::size_t r = 0; r < R; ++r)
      if(mergeable(r))
        fit(r);
    m_adjacency = Region_adjacency_graph<>(graph, regions.region_of_point, R);
    m_version.assign(R, 0);
    m_alive.assign(R, 1);
  }

  std::size_t size() const { return m_members.size(); }
  bool mergeable(std::size_t r) const { return m_kind[r] != Region_kind::boundary; }
  typedef std::vector<Region_adjacency_graph<>::Neighbor> Neighbors;
  // The neighbors of a living region, by increasing id.
  const Neighbors& neighbors(std::size_t r) const { return m_adjacency.neighbors(r); }
  std::size_t version(std::size_t r) const { return m_version[r]; }
  // Whether region r is alive and has not changed since `version`.
  bool current(std::size_t r, std::size_t version) const { return m_alive[r] && m_version[r] == version; }

  // The cost of merging a and b: the mean squared error relative to the squared size of the union.
  double price(std::size_t a, std::size_t b)
  {
    m_union.assign(m_fitted[a].begin(), m_fitted[a].end());
    m_union.insert(m_union.end(), m_fitted[b].begin(), m_fitted[b].end());
    if(m_union.empty())
    {
      m_union.assign(m_members[a].begin(), m_members[a].end());
      m_union.insert(m_union.end(), m_members[b].begin(), m_members[b].end());
    }
    Quadric_proxy q;
    q.fit(m_points, m_union);
    ++m_report.proxy_fits;
    const double size2 = q.scale() * q.scale();
    if(m_pair_cost == Merging_pair_cost::cross_error)
      return (std::max)(m_proxy[a].mean_squared_distance(m_points, fit_points(b)),
                        m_proxy[b].mean_squared_distance(m_points, fit_points(a))) / size2;
    return q.mean_squared_distance(m_points, m_union) / size2;
  }

  // Merges b into a (the larger of the two gives its kind) and returns the neighbors of the
  // merged region, whose pairs with it are to be priced again.
  const Neighbors& merge(std::size_t a, std::size_t b)
  {
    if(m_members[b].size() > m_members[a].size())
      m_kind[a] = m_kind[b];
    for(auto* lists : {&m_members, &m_fitted})
    {
      std::vector<std::size_t>& into = (*lists)[a];
      into.insert(into.end(), (*lists)[b].begin(), (*lists)[b].end());
      std::sort(into.begin(), into.end());
      std::vector<std::size_t>().swap((*lists)[b]);
    }
    m_alive[b] = 0;
    ++m_version[a];
    fit(a);
    m_adjacency.merge(a, b);
    return m_adjacency.neighbors(a);
  }

  // The merged regions, ids made contiguous.
  void write(Regions& regions) const
  {
    for(std::size_t r = 0; r < size(); ++r)
      for(std::size_t i : m_members[r])
        regions.region_of_point[i] = r;
    regions.region_kind = m_kind;
    compact_regions(regions);
  }

private:
  const std::vector<std::size_t>& fit_points(std::size_t r) const
  {
    return m_fitted[r].empty() ? m_members[r] : m_fitted[r];
  }
  void fit(std::size_t r)
  {
    m_proxy[r].fit(m_points, fit_points(r));
    ++m_report.proxy_fits;
  }

  const std::vector<Point>& m_points;
  std::vector<Region_kind> m_kind;
  Merging_pair_cost m_pair_cost;
  Variational_merging_report& m_report;
  std::vector<std::vector<std::size_t> > m_members, m_fitted;
  Region_adjacency_graph<> m_adjacency;
  std::vector<Quadric_proxy> m_proxy;
  std::vector<std::size_t> m_version;
  std::vector<char> m_alive;
  std::vector<std::size_t> m_union;
};

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationStage3

  Stage 3 of the method: merges adjacent regions that one quadric describes as well as two.

  Every region but the boundary ones gets a `Quadric_proxy`. Only adjacent regions are
  candidates (the narrow band): each adjacent pair of non-boundary regions is priced (see
  `Merging_pair_cost`; the cost is the mean squared Sampson distance divided by the squared
  size of the union, a relative error, so it does not depend on the scale of the input) and
  pushed on a global priority queue. The cheapest pair is popped; if its cost is below the
  threshold (the adaptive quantile clamped to [`error_floor`, `error_ceiling`]), the two merge, the merged
  region's proxy is refitted, and
  only the pairs of the merged region are priced again; entries of regions that changed are
  invalidated lazily (a version number per region). This repeats until no pair is below the
  threshold. A pass costs O(r_num * r_neigh) fits, not O(r_num^2).

  Boundary (saddle) regions separate parts and are never merged here.

  \param graph the neighborhood graph, with the positions.
  \param regions the regions of stage 2, merged in place; ids stay contiguous.
  \param options the parameters.
  \return what was done.
  \throws Invalid_input_error if a setting is out of its range.
*/
inline Variational_merging_report variational_merging(const Neighborhood_graph& graph, Regions& regions,
                                                      const Variational_merging_options& options =
                                                        Variational_merging_options())
{
  internal::check_variational_merging_options(options);
  Variational_merging_report report;
  if(regions.number_of_regions() < 2)
    return report;
  internal::Merged_regions merged(graph, regions, options.pair_cost, report);
  report.noise = std::sqrt(internal::squared_noise_level(graph.points(), graph));

  // cost, a, b, version of a, version of b
  typedef std::tuple<double, std::size_t, std::size_t, std::size_t, std::size_t> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
  std::vector<double> initial_costs;
  for(std::size_t a = 0; a < merged.size(); ++a)
    for(const auto& nb : merged.neighbors(a))
      if(const std::size_t b = nb.region; a < b && merged.mergeable(a) && merged.mergeable(b))
      {
        const double c = merged.price(a, b);
        initial_costs.push_back(c);
        queue.emplace(c, a, b, 0, 0);
      }
  report.initial_pairs = initial_costs.size();
  double threshold2 = 0.;
  if(options.threshold)
    threshold2 = *options.threshold * *options.threshold;
  else
    threshold2 = (std::min)((std::max)(internal::adaptive_threshold(initial_costs, options.quantile),
                                       options.error_floor * options.error_floor),
                            options.error_ceiling * options.error_ceiling);
  report.threshold = std::sqrt(threshold2);

  while(!queue.empty())
  {
    const Entry top = queue.top();
    queue.pop();
    const std::size_t a = std::get<1>(top), b = std::get<2>(top);
    if(!merged.current(a, std::get<3>(top)) || !merged.current(b, std::get<4>(top)) || std::get<0>(top) > threshold2)
      continue;
    ++report.merges;
    for(const auto& nb : merged.merge(a, b))
      if(const std::size_t r = nb.region; merged.mergeable(r))
      {
        const std::size_t lo = (std::min)(a, r), hi = (std::max)(a, r);
        queue.emplace(merged.price(lo, hi), lo, hi, merged.version(lo), merged.version(hi));
      }
  }
  merged.write(regions);
  return report;
}

/*!
  \ingroup PkgLCCHSegmentationStage3
  The same with the settings as named parameters.
  \tparam NamedParameters a sequence of \ref PkgLCCHSegmentationNamedParameters "named parameters".
  \param graph the neighborhood graph, with the positions.
  \param regions the regions of stage 2, merged in place; ids stay contiguous.
  \param np named parameters among the following ones:
  \cgalNamedParamsBegin
    \cgalParamNBegin{segmentation_options}
      \cgalParamDescription{the settings of the stages; this function reads `Segmentation_options::variational_merging`}
      \cgalParamType{`Segmentation_options`} \cgalParamDefault{`Segmentation_options()`}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \return what was done.
  \throws Invalid_input_error if a setting is out of its range.
*/
template <typename NamedParameters>
Variational_merging_report variational_merging(const Neighborhood_graph& graph, Regions& regions,
                                               const NamedParameters& np)
{
  return variational_merging(graph, regions, internal::variational_merging_options(np));
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_VARIATIONAL_MERGING_H
