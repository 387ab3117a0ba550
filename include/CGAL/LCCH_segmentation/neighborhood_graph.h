// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 0 of the method: the symmetric k-nearest-neighbor graph of a point set.

#ifndef CGAL_LCCH_SEGMENTATION_NEIGHBORHOOD_GRAPH_H
#define CGAL_LCCH_SEGMENTATION_NEIGHBORHOOD_GRAPH_H

#include <CGAL/LCCH_segmentation/internal/point_cloud.h>
#include <CGAL/LCCH_segmentation/parameters.h>

#include <CGAL/Iterator_range.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/for_each.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {

/*!
  \ingroup PkgLCCHSegmentationStage0

  The symmetric k-nearest-neighbor graph of a point set, over the indices `0..n-1` of the
  points in the order of the input range: `i` and `j` are adjacent when either is among the
  `k` nearest neighbors of the other. It is stored in compressed rows: the neighbors of `i`
  are the entries `entry_begin(i)..entry_end(i)-1`, sorted by index, and every per-edge value
  computed by later stages (such as the relation values of stage 1) is stored per entry, so it
  is read with the same index. Each undirected edge appears twice, once from each end.

  Exact duplicates of a point are among its neighbors (they are at distance 0); stages that
  need a direction between neighbors skip them.
*/
class Neighborhood_graph
{
public:
  /// Index of a point.
  typedef std::uint32_t Index;
  /// The neighbors of one point.
  typedef CGAL::Iterator_range<const Index*> Neighbor_range;

  /// An empty graph.
  Neighborhood_graph() : m_offsets(1, 0), m_k(0) {}

  /// Builds the graph from compressed rows (used by `build_neighborhood_graph()`).
  /// \pre `offsets.size() == spacing.size() + 1`, `offsets.front() == 0`, `offsets.back() == targets.size()`.
  Neighborhood_graph(std::vector<std::size_t> offsets, std::vector<Index> targets,
                     std::vector<double> spacing, std::size_t k)
    : m_offsets(std::move(offsets)), m_targets(std::move(targets)), m_spacing(std::move(spacing)), m_k(k)
  {
    CGAL_precondition(m_offsets.size() == m_spacing.size() + 1);
    CGAL_precondition(m_offsets.front() == 0 && m_offsets.back() == m_targets.size());
  }

  /// Number of points (vertices).
  std::size_t number_of_points() const { return m_offsets.size() - 1; }
  /// Number of undirected edges.
  std::size_t number_of_edges() const { return m_targets.size() / 2; }
  /// Number of entries, twice the number of edges: the size of a per-entry array.
  std::size_t number_of_entries() const { return m_targets.size(); }
  /// The `k` the graph was built with.
  std::size_t k() const { return m_k; }

  /// First entry of point `i`.
  std::size_t entry_begin(std::size_t i) const { return m_offsets[i]; }
  /// One past the last entry of point `i`.
  std::size_t entry_end(std::size_t i) const { return m_offsets[i + 1]; }
  /// Number of neighbors of point `i`.
  std::size_t degree(std::size_t i) const { return m_offsets[i + 1] - m_offsets[i]; }
  /// The neighbor stored at an entry.
  Index target(std::size_t entry) const { return m_targets[entry]; }
  /// The neighbors of point `i`, by increasing index.
  Neighbor_range neighbors(std::size_t i) const
  {
    return Neighbor_range(m_targets.data() + m_offsets[i], m_targets.data() + m_offsets[i + 1]);
  }

  /// Mean distance from point `i` to its `k` nearest neighbors: the local sampling spacing.
  double spacing(std::size_t i) const { return m_spacing[i]; }
  /// Mean of `spacing(i)` over all points.
  double mean_spacing() const
  {
    if(m_spacing.empty())
      return 0.;
    return std::accumulate(m_spacing.begin(), m_spacing.end(), 0.) / double(m_spacing.size());
  }

  /// Connected components: the component id of each point (ids `0..c-1` in order of the
  /// smallest point index of each component) and, as return value, their number `c`.
  std::size_t connected_components(std::vector<std::size_t>& component) const
  {
    const std::size_t n = number_of_points();
    component.assign(n, std::size_t(-1));
    std::vector<Index> stack;
    std::size_t count = 0;
    for(std::size_t seed = 0; seed < n; ++seed)
    {
      if(component[seed] != std::size_t(-1))
        continue;
      component[seed] = count;
      stack.assign(1, Index(seed));
      while(!stack.empty())
      {
        const Index i = stack.back();
        stack.pop_back();
        for(Index j : neighbors(i))
          if(component[j] == std::size_t(-1))
          {
            component[j] = count;
            stack.push_back(j);
          }
      }
      ++count;
    }
    return count;
  }

private:
  std::vector<std::size_t> m_offsets;
  std::vector<Index> m_targets;
  std::vector<double> m_spacing;
  std::size_t m_k;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// Far outliers: points whose spacing exceeds `factor` times the median spacing. A sampling
// never varies that much between neighbors, and such a point must not weigh in the votes and
// fits of the points it happens to be joined to (its spacing, or area, is huge).
inline std::vector<char> isolated_points(const Neighborhood_graph& graph, double factor = 20.)
{
  const std::size_t n = graph.number_of_points();
  std::vector<char> isolated(n, 0);
  if(n == 0)
    return isolated;
  std::vector<double> spacing(n);
  for(std::size_t i = 0; i < n; ++i)
    spacing[i] = graph.spacing(i);
  std::nth_element(spacing.begin(), spacing.begin() + std::ptrdiff_t(n / 2), spacing.end());
  const double limit = factor * spacing[n / 2];
  for(std::size_t i = 0; i < n; ++i)
    isolated[i] = graph.spacing(i) > limit ? 1 : 0;
  return isolated;
}


// The k nearest neighbors of every point (self excluded), sorted by (distance, index), and the
// mean distance to them. Ties are broken by index so that results never depend on the tree.
template <typename ConcurrencyTag>
void k_nearest_neighbors(const std::vector<Point>& points, std::size_t k,
                         std::vector<Neighborhood_graph::Index>& knn, std::vector<double>& spacing,
                         const Progress& progress = Progress())
{
  typedef Neighborhood_graph::Index Index;
  typedef Indexed_map<Point> Point_map;
  typedef CGAL::Search_traits_3<Kernel> Traits_base;
  typedef CGAL::Search_traits_adapter<Index, Point_map, Traits_base> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  typedef typename Search::Tree Tree;
  typedef typename Search::Distance Distance;

  const std::size_t n = points.size();
  CGAL_precondition(n > k);
  Point_map point_map(points);
  std::vector<Index> indices(n);
  std::iota(indices.begin(), indices.end(), Index(0));
  Tree tree(indices.begin(), indices.end(), typename Tree::Splitter(), Traits(point_map));
  tree.template build<ConcurrencyTag>();
  Distance distance(point_map);

  knn.assign(n * k, 0);
  spacing.assign(n, 0.);
  const std::size_t chunk = 4096;
  const std::size_t chunks = (n + chunk - 1) / chunk;
  std::atomic<std::size_t> finished(0);
  std::atomic<bool> stop(false);
  std::vector<std::size_t> chunk_ids(chunks);
  std::iota(chunk_ids.begin(), chunk_ids.end(), std::size_t(0));
  CGAL::for_each<ConcurrencyTag>(chunk_ids, [&](std::size_t c) {
    if(stop)
      return false;
    std::vector<std::pair<double, Index> > found;
    for(std::size_t i = c * chunk; i < (std::min)(n, (c + 1) * chunk); ++i)
    {
      // k + 1 hits: i itself, unless more than k duplicates of i hide it.
      Search search(tree, points[i], static_cast<unsigned int>(k + 1), 0, true, distance);
      found.clear();
      for(const auto& hit : search)
        if(hit.first != Index(i))
          found.emplace_back(hit.second, hit.first);
      std::sort(found.begin(), found.end());
      if(found.size() > k)
        found.resize(k);
      double sum = 0.;
      for(std::size_t a = 0; a < found.size(); ++a)
      {
        knn[i * k + a] = found[a].second;
        sum += std::sqrt(found[a].first);
      }
      // k + 1 hits of which at most one is i itself: found holds exactly k neighbors.
      CGAL_assertion(found.size() == k);
      spacing[i] = found.empty() ? 0. : sum / double(found.size());
    }
    const std::size_t f = ++finished;
    if(std::is_same<ConcurrencyTag, CGAL::Sequential_tag>::value || f % 8 == 0)
      if(!progress.report(double(f) / double(chunks)))
        stop = true;
    return true;
  });
  if(stop)
    throw Cancelled();
}

// The symmetric graph of a directed k-nearest-neighbor table.
inline Neighborhood_graph symmetrize(const std::vector<Neighborhood_graph::Index>& knn,
                                     std::vector<double> spacing, std::size_t k)
{
  typedef Neighborhood_graph::Index Index;
  const std::size_t n = spacing.size();
  std::vector<std::size_t> degree(n + 1, 0);
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t a = 0; a < k; ++a)
    {
      ++degree[i];
      ++degree[knn[i * k + a]];
    }
  std::vector<std::size_t> offsets(n + 1, 0);
  for(std::size_t i = 0; i < n; ++i)
    offsets[i + 1] = offsets[i] + degree[i];
  std::vector<Index> targets(offsets[n]);
  std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t a = 0; a < k; ++a)
    {
      const Index j = knn[i * k + a];
      targets[fill[i]++] = j;
      targets[fill[j]++] = Index(i);
    }
  // Sort each row and drop repeated entries, compacting in place.
  std::vector<std::size_t> compact(n + 1, 0);
  std::size_t write = 0;
  for(std::size_t i = 0; i < n; ++i)
  {
    auto first = targets.begin() + std::ptrdiff_t(offsets[i]);
    auto last = targets.begin() + std::ptrdiff_t(offsets[i + 1]);
    std::sort(first, last);
    last = std::unique(first, last);
    compact[i] = write;
    for(auto it = first; it != last; ++it)
      if(*it != Index(i))
        targets[write++] = *it;
  }
  compact[n] = write;
  targets.resize(write);
  targets.shrink_to_fit();
  return Neighborhood_graph(std::move(compact), std::move(targets), std::move(spacing), k);
}

template <typename ConcurrencyTag>
Neighborhood_graph build_neighborhood_graph(const std::vector<Point>& points, std::size_t k,
                                            const Progress& progress = Progress())
{
  check_point_count(points, k);
  std::vector<Neighborhood_graph::Index> knn;
  std::vector<double> spacing;
  k_nearest_neighbors<ConcurrencyTag>(points, k, knn, spacing, progress);
  return symmetrize(knn, std::move(spacing), k);
}

template <typename NamedParameters>
std::size_t number_of_neighbors(const NamedParameters& np)
{
  const int k = CGAL::parameters::choose_parameter(
    CGAL::parameters::get_parameter(np, LCCH_segmentation::internal_np::number_of_neighbors), 16);
  if(k < 3)
    throw Invalid_input_error("number_of_neighbors must be at least 3, got " + std::to_string(k));
  return std::size_t(k);
}

template <typename NamedParameters>
Progress progress_from(const NamedParameters& np)
{
  Progress progress;
  progress.callback = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::callback),
                                                   std::function<bool(double)>());
  return progress;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationStage0

  Builds the symmetric k-nearest-neighbor graph of `points` with CGAL's kd-tree
  (`CGAL::Orthogonal_k_neighbor_search` over indices with `CGAL::Search_traits_adapter`).
  Vertex `i` of the graph is the `i`-th element of the range.

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
          `CGAL::Parallel_if_available_tag` (the default); the graph is the same whatever the tag.
  \tparam PointRange a model of `ConstRange` whose value type is the key type of `point_map`.
  \tparam NamedParameters a sequence of named parameters.

  \param points the input points.
  \param np optional named parameters among the following ones:
  \cgalNamedParamsBegin
    \cgalParamNBegin{point_map}
      \cgalParamDescription{a property map associating points to the elements of `points`}
      \cgalParamType{a model of `ReadablePropertyMap` whose value type is a `Point_3`}
      \cgalParamDefault{`CGAL::Identity_property_map`, or the point map of a `CGAL::Point_set_3`}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_neighbors}
      \cgalParamDescription{the number k of nearest neighbors of each point}
      \cgalParamType{`int`, at least 3}
      \cgalParamDefault{16}
      \cgalParamExtra{built with `CGAL::LCCH_segmentation::parameters::number_of_neighbors()`}
    \cgalParamNEnd
    \cgalParamNBegin{callback}
      \cgalParamDescription{receives the advancement in [0,1]; returning `false` stops the
                            computation, which then returns an empty graph}
      \cgalParamType{`std::function<bool(double)>`}
      \cgalParamDefault{none}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \return the graph, or an empty graph if the callback asked to stop.
  \throws Invalid_input_error if the range is empty, has at most k points, holds a
          non-finite coordinate, or if all its points coincide.
*/
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters>
Neighborhood_graph build_neighborhood_graph(const PointRange& points,
                                            const NamedParameters& np = parameters::default_values())
{
  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  std::vector<internal::Point> copy;
  internal::copy_points(points, NP_helper::get_const_point_map(points, np), copy);
  try
  {
    return internal::build_neighborhood_graph<ConcurrencyTag>(copy, internal::number_of_neighbors(np),
                                                              internal::progress_from(np));
  }
  catch(const internal::Cancelled&)
  {
    return Neighborhood_graph();
  }
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_NEIGHBORHOOD_GRAPH_H
