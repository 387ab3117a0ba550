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

#include <boost/graph/adjacency_iterator.hpp>
#include <boost/graph/connected_components.hpp>
#include <boost/graph/graph_traits.hpp>
#include <boost/graph/properties.hpp>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/iterator/iterator_facade.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>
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

  The graph is an undirected graph of the Boost Graph Library, without parallel edges or
  loops, so BGL's algorithms (`boost::connected_components()`, `boost::breadth_first_search()`,
  `boost::filtered_graph`, ...) run on it directly. Its free functions (`vertices()`,
  `out_edges()`, `edges()`, `edge()`, `get()`, ...) are in this namespace, found by argument
  lookup:
  - the vertex descriptor is `std::size_t`, the index of the point; `get(boost::vertex_index, g)`
    is the identity;
  - the edge descriptor is `Neighborhood_graph::Edge`: an edge seen from one of its ends, its
    `source`, with the `entry` at which per-entry values are read. `out_edges(i, g)` gives the
    entries of `i` in order; `edges(g)` gives each edge once, from its smaller end. The two
    directions of an edge are different descriptors (different entries) that compare equal;
  - `get(boost::edge_index, g)` numbers the undirected edges `0..number_of_edges()-1`, in the
    order of `edges(g)`; both directions of an edge have the same index. From the end with the
    larger index it costs a binary search in the row of the other end, as does `edge(u, v, g)`.

  \cgalModels `VertexListGraph`, `IncidenceGraph`, `AdjacencyGraph`, `EdgeListGraph`,
  `AdjacencyMatrix`, and `ReadablePropertyGraph` for `boost::vertex_index` and `boost::edge_index`
*/
class Neighborhood_graph
{
public:
  /// Index of a point.
  typedef std::uint32_t Index;
  /// The type of the positions the graph holds.
  typedef CGAL::Simple_cartesian<double>::Point_3 Point_3;
  /// The type of the normals that the stages over the graph take.
  typedef CGAL::Simple_cartesian<double>::Vector_3 Vector_3;
  /// The neighbors of one point.
  typedef CGAL::Iterator_range<const Index*> Neighbor_range;

  /// An edge seen from one of its ends: the edge descriptor of the graph as a BGL graph.
  struct Edge
  {
    Index source = 0;      ///< the end the edge is seen from
    Index target = 0;      ///< the other end
    std::size_t entry = 0; ///< the entry of `target` in the row of `source`

    /// The same undirected edge, seen from either end.
    friend bool operator==(const Edge& a, const Edge& b)
    {
      return (a.source == b.source && a.target == b.target) || (a.source == b.target && a.target == b.source);
    }
    /// Not the same undirected edge.
    friend bool operator!=(const Edge& a, const Edge& b) { return !(a == b); }
    /// Orders edges by their (smaller end, larger end), consistently with `==`.
    friend bool operator<(const Edge& a, const Edge& b)
    {
      return std::make_pair((std::min)(a.source, a.target), (std::max)(a.source, a.target)) <
             std::make_pair((std::min)(b.source, b.target), (std::max)(b.source, b.target));
    }
  };

  /// An empty graph.
  Neighborhood_graph() : m_offsets(1, 0), m_upper_offsets(1, 0), m_k(0) {}

  /// Builds the graph of the positions `points` from compressed rows (used by
  /// `build_neighborhood_graph()`).
  /// \pre `offsets.size() == points.size() + 1 == spacing.size() + 1`, `offsets.front() == 0`,
  ///      `offsets.back() == targets.size()`.
  /// \pre Each row is sorted, without repeats and without its own point, and `j` is in the row
  ///      of `i` exactly when `i` is in the row of `j`.
  Neighborhood_graph(std::vector<Point_3> points, std::vector<std::size_t> offsets, std::vector<Index> targets,
                     std::vector<double> spacing, std::size_t k)
    : m_points(std::move(points)), m_offsets(std::move(offsets)), m_targets(std::move(targets)),
      m_spacing(std::move(spacing)), m_k(k)
  {
    CGAL_precondition(m_offsets.size() == m_spacing.size() + 1 && m_points.size() == m_spacing.size());
    CGAL_precondition(m_offsets.front() == 0 && m_offsets.back() == m_targets.size());
    CGAL_precondition(has_symmetric_sorted_rows());
    // Edges are numbered from their smaller end: the upper part of each row, counted.
    const std::size_t n = number_of_points();
    m_upper_offsets.assign(n + 1, 0);
    for(std::size_t i = 0; i < n; ++i)
    {
      const Neighbor_range row = neighbors(i);
      const Index* upper = std::upper_bound(row.begin(), row.end(), Index(i));
      m_upper_offsets[i + 1] = m_upper_offsets[i] + std::size_t(row.end() - upper);
    }
  }

  /// Number of points (vertices).
  std::size_t number_of_points() const { return m_offsets.size() - 1; }
  /// Number of undirected edges.
  std::size_t number_of_edges() const { return m_targets.size() / 2; }
  /// Number of entries, twice the number of edges: the size of a per-entry array.
  std::size_t number_of_entries() const { return m_targets.size(); }
  /// The `k` the graph was built with.
  std::size_t k() const { return m_k; }

  /// The position of point `i` in the frame the stages work in: the input's, unless the input
  /// lies far from the origin or is of extreme size (see `build_neighborhood_graph()`).
  const Point_3& point(std::size_t i) const { return m_points[i]; }
  /// The positions of all points, indexed like the graph.
  const std::vector<Point_3>& points() const { return m_points; }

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
  /// First entry of point `i` whose neighbor has a larger index than `i`: the entries from it to
  /// `entry_end(i)-1` are the edges of which `i` is the smaller end.
  std::size_t upper_entry_begin(std::size_t i) const
  {
    return m_offsets[i + 1] - (m_upper_offsets[i + 1] - m_upper_offsets[i]);
  }
  /// Index of the undirected edge `e` in `0..number_of_edges()-1`, the same from both ends:
  /// edges are numbered by their smaller end, then by their larger end.
  std::size_t edge_index(const Edge& e) const
  {
    const std::size_t low = (std::min)(e.source, e.target), high = (std::max)(e.source, e.target);
    std::size_t entry = e.entry;
    if(e.source != low)
    {
      const Neighbor_range row = neighbors(low);
      entry = m_offsets[low] + std::size_t(std::lower_bound(row.begin(), row.end(), Index(high)) - row.begin());
    }
    CGAL_assertion(m_targets[entry] == high);
    return m_upper_offsets[low + 1] - (m_offsets[low + 1] - entry);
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
  std::size_t connected_components(std::vector<std::size_t>& component) const;

private:
  bool has_symmetric_sorted_rows() const
  {
    for(std::size_t i = 0; i < number_of_points(); ++i)
    {
      const Neighbor_range row = neighbors(i);
      for(const Index* j = row.begin(); j != row.end(); ++j)
      {
        if(*j == Index(i) || (j != row.begin() && *(j - 1) >= *j) || std::size_t(*j) >= number_of_points())
          return false;
        const Neighbor_range back = neighbors(*j);
        if(!std::binary_search(back.begin(), back.end(), Index(i)))
          return false;
      }
    }
    return true;
  }

  std::vector<Point_3> m_points;
  std::vector<std::size_t> m_offsets;
  std::vector<Index> m_targets;
  // m_upper_offsets[i]: number of edges whose smaller end is below i (the edge index base of i).
  std::vector<std::size_t> m_upper_offsets;
  std::vector<double> m_spacing;
  std::size_t m_k;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The out-edges of a point: its entries, as edges seen from it.
class Neighborhood_graph_out_edge_iterator
  : public boost::iterator_facade<Neighborhood_graph_out_edge_iterator, Neighborhood_graph::Edge,
                                  boost::random_access_traversal_tag, Neighborhood_graph::Edge>
{
public:
  typedef Neighborhood_graph::Index Index;
  Neighborhood_graph_out_edge_iterator() = default;
  // `target` points at the neighbor stored at `entry`.
  Neighborhood_graph_out_edge_iterator(Index source, const Index* target, std::size_t entry)
    : m_source(source), m_target(target), m_entry(entry)
  {}

private:
  friend class boost::iterator_core_access;
  Neighborhood_graph::Edge dereference() const
  {
    Neighborhood_graph::Edge e;
    e.source = m_source;
    e.target = *m_target;
    e.entry = m_entry;
    return e;
  }
  bool equal(const Neighborhood_graph_out_edge_iterator& other) const { return m_entry == other.m_entry; }
  void increment() { advance(1); }
  void decrement() { advance(-1); }
  void advance(std::ptrdiff_t d)
  {
    m_target += d;
    m_entry = std::size_t(std::ptrdiff_t(m_entry) + d);
  }
  std::ptrdiff_t distance_to(const Neighborhood_graph_out_edge_iterator& other) const
  {
    return std::ptrdiff_t(other.m_entry) - std::ptrdiff_t(m_entry);
  }

  Index m_source = 0;
  const Index* m_target = nullptr;
  std::size_t m_entry = 0;
};

// Every undirected edge once, from its smaller end, in the order of the edge index.
class Neighborhood_graph_edge_iterator
  : public boost::iterator_facade<Neighborhood_graph_edge_iterator, Neighborhood_graph::Edge,
                                  boost::forward_traversal_tag, Neighborhood_graph::Edge>
{
public:
  Neighborhood_graph_edge_iterator() = default;
  // The first edge whose smaller end is `source` or after (`source == n`: the end).
  Neighborhood_graph_edge_iterator(const Neighborhood_graph& graph, std::size_t source)
    : m_graph(&graph), m_source(source),
      m_entry(source < graph.number_of_points() ? graph.upper_entry_begin(source) : graph.number_of_entries())
  {
    skip_finished_rows();
  }

private:
  friend class boost::iterator_core_access;
  Neighborhood_graph::Edge dereference() const
  {
    Neighborhood_graph::Edge e;
    e.source = Neighborhood_graph::Index(m_source);
    e.target = m_graph->target(m_entry);
    e.entry = m_entry;
    return e;
  }
  // Entries are unique across rows, and the end is past the last one.
  bool equal(const Neighborhood_graph_edge_iterator& other) const { return m_entry == other.m_entry; }
  void increment()
  {
    ++m_entry;
    skip_finished_rows();
  }
  void skip_finished_rows()
  {
    const std::size_t n = m_graph->number_of_points();
    while(m_source < n && m_entry == m_graph->entry_end(m_source))
    {
      ++m_source;
      m_entry = m_source < n ? m_graph->upper_entry_begin(m_source) : m_graph->number_of_entries();
    }
  }

  const Neighborhood_graph* m_graph = nullptr;
  std::size_t m_source = 0;
  std::size_t m_entry = 0;
};

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationStage0
  The property map of `get(boost::edge_index, graph)`: the index of an undirected edge of a
  `Neighborhood_graph`, see `Neighborhood_graph::edge_index()`.
  \cgalModels `ReadablePropertyMap`
*/
class Neighborhood_graph_edge_index_map
{
public:
  typedef Neighborhood_graph::Edge key_type;           ///< an edge
  typedef std::size_t value_type;                      ///< its index
  typedef std::size_t reference;                       ///< returned by value
  typedef boost::readable_property_map_tag category;   ///< read only

  /// A map that must not be read (default constructible, as property maps are).
  Neighborhood_graph_edge_index_map() = default;
  /// The edge indices of `graph`, which must outlive the map.
  explicit Neighborhood_graph_edge_index_map(const Neighborhood_graph& graph) : m_graph(&graph) {}

  /// The index of `e` in the graph of `map`.
  friend std::size_t get(const Neighborhood_graph_edge_index_map& map, const Neighborhood_graph::Edge& e)
  {
    return map.m_graph->edge_index(e);
  }

private:
  const Neighborhood_graph* m_graph = nullptr;
};

} // namespace LCCH_segmentation
} // namespace CGAL

/// \cond SKIP_IN_MANUAL
namespace boost {

template <>
struct graph_traits<CGAL::LCCH_segmentation::Neighborhood_graph>
{
  struct traversal_category : public virtual boost::vertex_list_graph_tag,
                              public virtual boost::incidence_graph_tag,
                              public virtual boost::adjacency_graph_tag,
                              public virtual boost::edge_list_graph_tag,
                              public virtual boost::adjacency_matrix_tag
  {};
  typedef CGAL::LCCH_segmentation::Neighborhood_graph Graph;
  typedef std::size_t vertex_descriptor;
  typedef Graph::Edge edge_descriptor;
  typedef boost::undirected_tag directed_category;
  typedef boost::disallow_parallel_edge_tag edge_parallel_category;

  typedef boost::counting_iterator<std::size_t> vertex_iterator;
  typedef CGAL::LCCH_segmentation::internal::Neighborhood_graph_out_edge_iterator out_edge_iterator;
  typedef CGAL::LCCH_segmentation::internal::Neighborhood_graph_edge_iterator edge_iterator;
  typedef boost::adjacency_iterator_generator<Graph, vertex_descriptor, out_edge_iterator>::type adjacency_iterator;
  // Undirected: the in-edges would be the out-edges; BGL's own default for a graph without them.
  typedef void in_edge_iterator;

  typedef std::size_t vertices_size_type;
  typedef std::size_t edges_size_type;
  typedef std::size_t degree_size_type;

  static vertex_descriptor null_vertex() { return (std::numeric_limits<std::size_t>::max)(); }
};

template <>
struct property_map<CGAL::LCCH_segmentation::Neighborhood_graph, boost::vertex_index_t>
{
  typedef boost::identity_property_map type;
  typedef boost::identity_property_map const_type;
};

template <>
struct property_map<CGAL::LCCH_segmentation::Neighborhood_graph, boost::edge_index_t>
{
  typedef CGAL::LCCH_segmentation::Neighborhood_graph_edge_index_map type;
  typedef CGAL::LCCH_segmentation::Neighborhood_graph_edge_index_map const_type;
};

} // namespace boost
/// \endcond

namespace CGAL {
namespace LCCH_segmentation {

/// \name BGL functions of `Neighborhood_graph`
/// @{

/// The points `0..n-1`.
inline std::pair<boost::counting_iterator<std::size_t>, boost::counting_iterator<std::size_t> >
vertices(const Neighborhood_graph& g)
{
  return std::make_pair(boost::counting_iterator<std::size_t>(0),
                        boost::counting_iterator<std::size_t>(g.number_of_points()));
}

/// Number of points.
inline std::size_t num_vertices(const Neighborhood_graph& g) { return g.number_of_points(); }

/// The edges of point `v`, seen from `v`, by increasing neighbor index.
inline std::pair<internal::Neighborhood_graph_out_edge_iterator, internal::Neighborhood_graph_out_edge_iterator>
out_edges(std::size_t v, const Neighborhood_graph& g)
{
  typedef internal::Neighborhood_graph_out_edge_iterator Iterator;
  const Neighborhood_graph::Neighbor_range row = g.neighbors(v);
  return std::make_pair(Iterator(Neighborhood_graph::Index(v), row.begin(), g.entry_begin(v)),
                        Iterator(Neighborhood_graph::Index(v), row.end(), g.entry_end(v)));
}

/// Number of neighbors of point `v`.
inline std::size_t out_degree(std::size_t v, const Neighborhood_graph& g) { return g.degree(v); }

/// The end `e` is seen from.
inline std::size_t source(const Neighborhood_graph::Edge& e, const Neighborhood_graph&) { return e.source; }

/// The other end of `e`.
inline std::size_t target(const Neighborhood_graph::Edge& e, const Neighborhood_graph&) { return e.target; }

/// The neighbors of point `v`, by increasing index.
inline std::pair<boost::graph_traits<Neighborhood_graph>::adjacency_iterator,
                 boost::graph_traits<Neighborhood_graph>::adjacency_iterator>
adjacent_vertices(std::size_t v, const Neighborhood_graph& g)
{
  typedef boost::graph_traits<Neighborhood_graph>::adjacency_iterator Iterator;
  const auto edges = out_edges(v, g);
  return std::make_pair(Iterator(edges.first, &g), Iterator(edges.second, &g));
}

/// Every undirected edge once, seen from its smaller end, in the order of the edge index.
inline std::pair<internal::Neighborhood_graph_edge_iterator, internal::Neighborhood_graph_edge_iterator>
edges(const Neighborhood_graph& g)
{
  return std::make_pair(internal::Neighborhood_graph_edge_iterator(g, 0),
                        internal::Neighborhood_graph_edge_iterator(g, g.number_of_points()));
}

/// Number of undirected edges.
inline std::size_t num_edges(const Neighborhood_graph& g) { return g.number_of_edges(); }

/// The edge from `u` to `v`, if they are neighbors (a binary search in the row of `u`).
inline std::pair<Neighborhood_graph::Edge, bool> edge(std::size_t u, std::size_t v, const Neighborhood_graph& g)
{
  const Neighborhood_graph::Neighbor_range row = g.neighbors(u);
  const Neighborhood_graph::Index* it = std::lower_bound(row.begin(), row.end(), Neighborhood_graph::Index(v));
  Neighborhood_graph::Edge e;
  if(it == row.end() || *it != Neighborhood_graph::Index(v))
    return std::make_pair(e, false);
  e.source = Neighborhood_graph::Index(u);
  e.target = Neighborhood_graph::Index(v);
  e.entry = g.entry_begin(u) + std::size_t(it - row.begin());
  return std::make_pair(e, true);
}

/// The identity: a point is its own index.
inline boost::identity_property_map get(boost::vertex_index_t, const Neighborhood_graph&)
{
  return boost::identity_property_map();
}

/// The index of point `v`: `v`.
inline std::size_t get(boost::vertex_index_t, const Neighborhood_graph&, std::size_t v) { return v; }

/// The index of each undirected edge, see `Neighborhood_graph::edge_index()`.
inline Neighborhood_graph_edge_index_map get(boost::edge_index_t, const Neighborhood_graph& g)
{
  return Neighborhood_graph_edge_index_map(g);
}

/// The index of edge `e`.
inline std::size_t get(boost::edge_index_t, const Neighborhood_graph& g, const Neighborhood_graph::Edge& e)
{
  return g.edge_index(e);
}

/// @}

// BGL's depth-first search starts its components from the vertices in increasing order, so
// the ids are in order of the smallest point index of each component.
inline std::size_t Neighborhood_graph::connected_components(std::vector<std::size_t>& component) const
{
  component.assign(number_of_points(), 0);
  return boost::connected_components(*this, boost::make_iterator_property_map(component.begin(),
                                                                              boost::identity_property_map()));
}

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
  const double limit = factor * median(std::move(spacing));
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
inline Neighborhood_graph symmetrize(std::vector<Point> points, const std::vector<Neighborhood_graph::Index>& knn,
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
  return Neighborhood_graph(std::move(points), std::move(compact), std::move(targets), std::move(spacing), k);
}

// An error unless `graph` has `size` points: it must be the graph of the range a stage is given.
inline void check_graph_of_range(const Neighborhood_graph& graph, std::size_t size)
{
  if(graph.number_of_points() != size)
    throw Invalid_input_error("the neighborhood graph has " + std::to_string(graph.number_of_points()) +
                              " points but the range has " + std::to_string(size));
}

// The unit normals of the points of `graph`, from the normal map of `np` (or of a Point_set_3);
// an error when there are none or the range is not the graph's.
template <typename PointRange, typename NamedParameters>
std::vector<Vector> normals_of_graph_points(const PointRange& points, const Neighborhood_graph& graph,
                                            const NamedParameters& np)
{
  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  if(!range_has_normals(points, has_parameter<NamedParameters, CGAL::internal_np::normal_t>()))
    throw Invalid_input_error("the point set has no normals; call estimate_normals() first");
  std::vector<Vector> normals;
  copy_normals(points, NP_helper::get_normal_map(points, np), normals);
  check_graph_of_range(graph, normals.size());
  return normals;
}

// The graph of `points`, which it keeps in the frame of normalize_positions(): whichever way
// the stages are called, they see the same positions.
template <typename ConcurrencyTag>
Neighborhood_graph build_neighborhood_graph(std::vector<Point> points, std::size_t k,
                                            const Progress& progress = Progress())
{
  check_point_count(points, k);
  normalize_positions(points);
  std::vector<Neighborhood_graph::Index> knn;
  std::vector<double> spacing;
  k_nearest_neighbors<ConcurrencyTag>(points, k, knn, spacing, progress);
  return symmetrize(std::move(points), knn, std::move(spacing), k);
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

  The graph keeps the positions (`Neighborhood_graph::points()`), which the later stages read.
  It keeps them as given unless they lie far from the origin (the centre of their bounding box
  farther from it than the box is long) or the box is longer than 1e50 or shorter than 1e-50:
  they are then centred on the origin, or scaled by a power of two, so that the stages keep
  their precision. The segmentation does not depend on either, and `segment_point_set()` works
  in the same frame.

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
          `CGAL::Parallel_if_available_tag` (the default); the graph is the same whatever the tag.
  \tparam PointRange a model of `ConstRange`; the value type of its iterator is the key type of
          `point_map`.
  \tparam NamedParameters a sequence of \ref PkgLCCHSegmentationNamedParameters "named parameters".

  \param points the input points.
  \param np optional named parameters among the following ones:
  \cgalNamedParamsBegin
    \cgalParamNBegin{point_map}
      \cgalParamDescription{a property map associating points to the elements of `points`}
      \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of the
                     iterator of `PointRange` and whose value type is the `Point_3` of a CGAL kernel}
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
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{unused: the graph is computed in double precision on a copy of the
                            positions; only the type matters (see \ref PkgLCCHSegmentationNamedParameters)}
      \cgalParamType{a model of `Kernel`}
      \cgalParamDefault{the kernel of the value type of `point_map`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \return the graph, or an empty graph if the callback asked to stop.
  \throws Invalid_input_error if the range is empty, has at most k points, holds a
          non-finite coordinate or one of magnitude above 1e100, if all its points coincide, or
          if `number_of_neighbors` is below 3.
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
    return internal::build_neighborhood_graph<ConcurrencyTag>(std::move(copy), internal::number_of_neighbors(np),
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
