// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The region-growing engine of stage 2 and the regions it produces. The engine knows nothing
// of region kinds: it asks a small `RegionKind` object where to seed and whether a neighbor
// may join (see semantic_clustering.h for the kinds of the method).

#ifndef CGAL_LCCH_SEGMENTATION_REGION_GROWING_H
#define CGAL_LCCH_SEGMENTATION_REGION_GROWING_H

#include <CGAL/LCCH_segmentation/neighborhood_graph.h>

#include <boost/graph/connected_components.hpp>
#include <boost/graph/filtered_graph.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {

/*!
  \ingroup PkgLCCHSegmentationStage2
  The kind of a region of the semantic clustering.
*/
enum class Region_kind : unsigned char
{
  boundary,     ///< saddle region between parts (Algorithm 1 of the paper)
  planar,       ///< grown through planar relations
  convex,       ///< grown through convex and weak convex relations
  weak_concave, ///< grown through weak concave relations
  unclassified  ///< a connected set of points that no grown region reached
};

/// Name of a region kind: "boundary", "planar", ...
inline const char* to_string(Region_kind kind)
{
  switch(kind)
  {
    case Region_kind::boundary: return "boundary";
    case Region_kind::planar: return "planar";
    case Region_kind::convex: return "convex";
    case Region_kind::weak_concave: return "weak_concave";
    default: return "unclassified";
  }
}

/// Region id of a point that belongs to no region yet.
constexpr std::size_t no_region = (std::numeric_limits<std::size_t>::max)();

/*!
  \ingroup PkgLCCHSegmentationStage2
  A partition of the points into regions: the region id of every point (`0..R-1`, or
  `no_region` while a stage is still assigning) and the kind of every region.
*/
struct Regions
{
  std::vector<std::size_t> region_of_point; ///< region id per point
  std::vector<Region_kind> region_kind;     ///< kind per region

  /// Number of regions.
  std::size_t number_of_regions() const { return region_kind.size(); }
  /// Number of points in each region.
  std::vector<std::size_t> region_sizes() const
  {
    std::vector<std::size_t> sizes(number_of_regions(), 0);
    for(std::size_t r : region_of_point)
      if(r != no_region)
        ++sizes[r];
    return sizes;
  }
};

/*!
  \ingroup PkgLCCHSegmentationStage2
  The default border statistics of `Region_adjacency_graph`: the number of graph entries from the
  points of one region to the points of the other.
*/
struct Border_entry_count
{
  std::size_t entries = 0; ///< entries from this side of the border to the other

  /// Counts one more entry, from point `point` (entry `entry` of the graph).
  void add(std::size_t /* point */, std::size_t /* entry */) { ++entries; }
  /// Takes in the entries of another side when regions merge.
  void absorb(const Border_entry_count& other) { entries += other.entries; }
};

/*!
  \ingroup PkgLCCHSegmentationStage2
  The region adjacency graph: regions `a != b` are adjacent when a graph edge joins a point of
  `a` to a point of `b`. Every side of a border carries statistics of the graph entries from its
  region's points across the border, and the graph stays up to date as regions merge. Stages 2
  to 5 keep their borders in it, each with the statistics it needs.

  \tparam Border the statistics of one side of a border: default constructible (no entries),
          with `absorb(const Border&)` that takes in the statistics of another side of the same
          region when regions merge. `Border_entry_count` counts the entries.
*/
template <typename Border = Border_entry_count>
class Region_adjacency_graph
{
public:
  /// A neighbor region, and the statistics of the entries from this region's points to it.
  struct Neighbor
  {
    std::size_t region; ///< the neighbor region
    Border border;      ///< this region's side of the border
  };

  Region_adjacency_graph() = default;

  /// Builds the adjacency of the regions `region_of_point` (ids below `number_of_regions`, or
  /// `no_region` for points left out) over the entries of `graph`, with `add_entry(border,
  /// point, entry)` called for every entry from a point of a region to a point of another one,
  /// by increasing point and entry, on the border side of the point's region.
  template <typename AddEntry>
  Region_adjacency_graph(const Neighborhood_graph& graph, const std::vector<std::size_t>& region_of_point,
                         std::size_t number_of_regions, const AddEntry& add_entry)
    : m_rows(number_of_regions)
  {
    CGAL_precondition(region_of_point.size() == graph.number_of_points());
    struct Crossing
    {
      std::size_t from, to, point, entry;
      bool operator<(const Crossing& c) const
      {
        return std::tie(from, to, point, entry) < std::tie(c.from, c.to, c.point, c.entry);
      }
    };
    std::vector<Crossing> crossings;
    for(std::size_t i = 0; i < graph.number_of_points(); ++i)
    {
      const std::size_t a = region_of_point[i];
      if(a == no_region)
        continue;
      for(std::size_t e = graph.entry_begin(i); e < graph.entry_end(i); ++e)
      {
        const std::size_t b = region_of_point[graph.target(e)];
        if(b != no_region && b != a)
          crossings.push_back(Crossing{a, b, i, e});
      }
    }
    // Sorted by (region, neighbor), each side of a border sees its entries in graph order.
    std::sort(crossings.begin(), crossings.end());
    for(const Crossing& c : crossings)
    {
      std::vector<Neighbor>& row = m_rows[c.from];
      if(row.empty() || row.back().region != c.to)
        row.push_back(Neighbor{c.to, Border()});
      add_entry(row.back().border, c.point, c.entry);
    }
  }

  /// Builds the adjacency with `Border::add(point, entry)` for every entry across a border.
  Region_adjacency_graph(const Neighborhood_graph& graph, const std::vector<std::size_t>& region_of_point,
                         std::size_t number_of_regions)
    : Region_adjacency_graph(graph, region_of_point, number_of_regions,
                             [](Border& border, std::size_t point, std::size_t entry) { border.add(point, entry); })
  {}

  /// Number of regions, merged ones included.
  std::size_t number_of_regions() const { return m_rows.size(); }
  /// The neighbors of region `r`, by increasing region id; none once `r` merged into another.
  const std::vector<Neighbor>& neighbors(std::size_t r) const { return m_rows[r]; }
  /// Region `a`'s side of its border with `b`, or `nullptr` if they are not adjacent.
  const Border* border(std::size_t a, std::size_t b) const
  {
    const auto it = find(m_rows[a], b);
    return it != m_rows[a].end() && it->region == b ? &it->border : nullptr;
  }
  /// Number of kNN edges between regions `a` and `b` (0 if they are not adjacent); the graph is
  /// symmetric, so either side counts them all. Only with `Border_entry_count`.
  std::size_t edges_between(std::size_t a, std::size_t b) const
  {
    const Border* side = border(a, b);
    return side != nullptr ? side->entries : 0;
  }
  /// Number of adjacent region pairs.
  std::size_t number_of_adjacencies() const
  {
    std::size_t count = 0;
    for(const auto& row : m_rows)
      count += row.size();
    return count / 2;
  }

  /// Region `b` goes into region `a`: their common border disappears, and each border of `b`
  /// joins `a`'s border with the same neighbor, on both sides.
  void merge(std::size_t a, std::size_t b)
  {
    CGAL_precondition(a != b);
    std::vector<Neighbor> row_b;
    row_b.swap(m_rows[b]);
    erase(m_rows[a], b);
    for(Neighbor& nb : row_b)
    {
      if(nb.region == a)
        continue;
      side(m_rows[a], nb.region).absorb(nb.border);
      std::vector<Neighbor>& row_x = m_rows[nb.region];
      const auto from = find(row_x, b);
      CGAL_assertion(from != row_x.end() && from->region == b); // the graph is symmetric
      const Border moved = std::move(from->border);
      row_x.erase(from);
      side(row_x, a).absorb(moved);
    }
  }

private:
  typedef typename std::vector<Neighbor>::iterator Row_iterator;
  typedef typename std::vector<Neighbor>::const_iterator Row_const_iterator;

  static Row_const_iterator find(const std::vector<Neighbor>& row, std::size_t r)
  {
    return std::lower_bound(row.begin(), row.end(), r, [](const Neighbor& nb, std::size_t x) { return nb.region < x; });
  }
  static Row_iterator find(std::vector<Neighbor>& row, std::size_t r)
  {
    return std::lower_bound(row.begin(), row.end(), r, [](const Neighbor& nb, std::size_t x) { return nb.region < x; });
  }
  static void erase(std::vector<Neighbor>& row, std::size_t r)
  {
    const auto it = find(row, r);
    if(it != row.end() && it->region == r)
      row.erase(it);
  }
  // The side toward `r` in `row`, inserted empty if `r` is not there yet.
  static Border& side(std::vector<Neighbor>& row, std::size_t r)
  {
    auto it = find(row, r);
    if(it == row.end() || it->region != r)
      it = row.insert(it, Neighbor{r, Border()});
    return it->border;
  }

  std::vector<std::vector<Neighbor> > m_rows;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// Renumbers region ids by first appearance in point order and drops empty regions.
inline void compact_regions(Regions& regions)
{
  std::vector<std::size_t> new_id(regions.number_of_regions(), no_region);
  std::vector<Region_kind> kinds;
  for(std::size_t& r : regions.region_of_point)
  {
    if(r == no_region)
      continue;
    if(new_id[r] == no_region)
    {
      new_id[r] = kinds.size();
      kinds.push_back(regions.region_kind[r]);
    }
    r = new_id[r];
  }
  regions.region_kind.swap(kinds);
}

// The points without a region, as the vertex filter of a `boost::filtered_graph`.
struct Is_unassigned
{
  Is_unassigned() = default;
  explicit Is_unassigned(const std::vector<std::size_t>& region_of_point) : m_region_of_point(&region_of_point) {}
  bool operator()(std::size_t i) const { return (*m_region_of_point)[i] == no_region; }

  const std::vector<std::size_t>* m_region_of_point = nullptr;
};

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationStage2

  The region-growing engine. Seeds are the unassigned points for which `kind.is_seed(i)`
  holds, taken in decreasing order of `kind.seed_priority(i)` (ties by index, so the result is
  deterministic). From a seed `s`, a region grows breadth-first through graph entries `e` from
  a region point `i` to an unassigned neighbor `j` with `kind.may_join(s, i, j, e)`. A region with
  fewer than `kind.minimum_region_size()` points is dissolved: its points become unassigned
  again, and for the rest of this call they neither seed a region nor join one.

  \tparam RegionKind a model of the `RegionKind` concept: `is_seed(i)`, `seed_priority(i)`,
          `may_join(seed, i, j, entry)`, `minimum_region_size()` and `kind()`.

  \param graph the neighborhood graph.
  \param kind the region kind.
  \param regions the partition so far; new regions are appended, only `no_region` points change.
  \pre `regions.region_of_point.size() == graph.number_of_points()`
  \return the number of regions added.
*/
template <typename RegionKind>
std::size_t grow_regions(const Neighborhood_graph& graph, const RegionKind& kind, Regions& regions)
{
  const std::size_t n = graph.number_of_points();
  CGAL_precondition(regions.region_of_point.size() == n);
  std::vector<std::pair<double, std::size_t> > seeds;
  for(std::size_t i = 0; i < n; ++i)
    if(regions.region_of_point[i] == no_region && kind.is_seed(i))
      seeds.emplace_back(-kind.seed_priority(i), i);
  std::sort(seeds.begin(), seeds.end());

  std::size_t added = 0;
  std::vector<std::size_t> members;
  std::vector<char> tried(n, 0);
  for(const auto& seed : seeds)
  {
    const std::size_t s = seed.second;
    if(regions.region_of_point[s] != no_region || tried[s])
      continue;
    const std::size_t id = regions.number_of_regions();
    members.assign(1, s);
    regions.region_of_point[s] = id;
    for(std::size_t head = 0; head < members.size(); ++head)
    {
      const std::size_t i = members[head];
      for(std::size_t e = graph.entry_begin(i); e < graph.entry_end(i); ++e)
      {
        const std::size_t j = graph.target(e);
        if(regions.region_of_point[j] == no_region && !tried[j] && kind.may_join(s, i, j, e))
        {
          regions.region_of_point[j] = id;
          members.push_back(j);
        }
      }
    }
    if(members.size() < kind.minimum_region_size())
    {
      for(std::size_t i : members)
      {
        regions.region_of_point[i] = no_region;
        tried[i] = 1;
      }
      continue;
    }
    regions.region_kind.push_back(kind.kind());
    ++added;
  }
  return added;
}

/*!
  \ingroup PkgLCCHSegmentationStage2

  Regional competition: every unassigned point takes the region most frequent among its
  assigned neighbors (ties to the smallest id). All points of a round decide from the state
  of the previous round, so the result does not depend on the order of the points; rounds
  repeat until no point changes. Each connected set of points that no region reaches becomes
  a region of kind `Region_kind::unclassified`, numbered after the existing regions in order of
  its smallest point. Afterwards every point has a region.
  \param graph the neighborhood graph.
  \param regions the partition so far, completed in place.
  \pre `regions.region_of_point.size() == graph.number_of_points()`

  \return the number of rounds.
*/
inline std::size_t compete_for_unassigned_points(const Neighborhood_graph& graph, Regions& regions)
{
  const std::size_t n = graph.number_of_points();
  std::vector<std::size_t>& label = regions.region_of_point;
  std::vector<std::size_t> pending;
  for(std::size_t i = 0; i < n; ++i)
    if(label[i] == no_region)
      pending.push_back(i);

  std::size_t rounds = 0;
  std::vector<std::pair<std::size_t, std::size_t> > decided;
  std::vector<std::size_t> candidates;
  while(!pending.empty())
  {
    ++rounds;
    decided.clear();
    std::vector<std::size_t> still;
    for(std::size_t i : pending)
    {
      candidates.clear();
      for(auto j : graph.neighbors(i))
        if(label[j] != no_region)
          candidates.push_back(label[j]);
      if(candidates.empty())
      {
        still.push_back(i);
        continue;
      }
      std::sort(candidates.begin(), candidates.end());
      std::size_t best = candidates.front(), best_count = 0;
      for(std::size_t a = 0; a < candidates.size();)
      {
        std::size_t b = a;
        while(b < candidates.size() && candidates[b] == candidates[a])
          ++b;
        if(b - a > best_count)
        {
          best_count = b - a;
          best = candidates[a];
        }
        a = b;
      }
      decided.emplace_back(i, best);
    }
    if(decided.empty())
      break;
    for(const auto& d : decided)
      label[d.first] = d.second;
    pending.swap(still);
  }

  // What no region reached: one region per connected component, in order of its smallest point.
  if(pending.empty())
    return rounds;
  const boost::filtered_graph<Neighborhood_graph, boost::keep_all, internal::Is_unassigned> unreached(
    graph, boost::keep_all(), internal::Is_unassigned(label));
  std::vector<std::size_t> component(n, 0);
  const std::size_t first = regions.number_of_regions();
  const std::size_t count = boost::connected_components(
    unreached, boost::make_iterator_property_map(component.begin(), get(boost::vertex_index, graph)));
  for(std::size_t i : pending)
    label[i] = first + component[i];
  regions.region_kind.insert(regions.region_kind.end(), count, Region_kind::unclassified);
  return rounds;
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_REGION_GROWING_H
