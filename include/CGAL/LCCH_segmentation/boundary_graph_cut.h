// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 5 of the method: boundary optimization by an alpha-expansion graph cut over the
// kNN graph, restricted to a band along region borders.

#ifndef CGAL_LCCH_SEGMENTATION_BOUNDARY_GRAPH_CUT_H
#define CGAL_LCCH_SEGMENTATION_BOUNDARY_GRAPH_CUT_H

#include <CGAL/LCCH_segmentation/concave_convex_features.h>
#include <CGAL/LCCH_segmentation/internal/point_cloud.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/parameters.h>
#include <CGAL/LCCH_segmentation/quadric_proxy.h>
#include <CGAL/LCCH_segmentation/region_growing.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#include <boost/pending/disjoint_sets.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {

/*!
  \ingroup PkgLCCHSegmentationStage5
  The parameters of the graph-cut boundary optimization (stage 5).
*/
struct Graph_cut_options
{
  /// Points within this many graph rings of a border between part regions (and every point
  /// of a boundary region) are relabelled; the others keep their region. Default 3.
  std::size_t band_rings = 3;
  /// Weight of the smoothness term against the data term. Default 3.
  double smoothness = 3.;
  /// Concavity scale: an edge with relation value c costs
  /// smoothness * exp(-(max(0, -c) / concavity_scale)^2) when cut, so cuts along concave
  /// creases are cheap and cuts across convex or planar surface dear (the minima rule).
  /// Default 0.05.
  double concavity_scale = 0.05;
  /// The data term of a point for a label is its squared Sampson distance to the label's
  /// quadric proxy in units of the squared mean spacing, capped at this value. Default 4.
  double data_cap = 4.;
  /// Connected pieces of a segment smaller than this many points are given to the neighboring
  /// segment they share most edges with; larger pieces become segments of their own. Default:
  /// none given, max(10, n / 1000) for n points.
  std::optional<std::size_t> minimum_segment_size;
  /// When shape diameters are given, the data term of a point for a label also holds
  /// `sdf_weight * min(1, (ln(s / m) / ln(sdf_ratio))^2)`, where s is the point's shape
  /// diameter (the geometric mean over the point and its graph neighbors that have one) and m
  /// the label's (the median over its points outside the band): a point whose thickness is
  /// `sdf_ratio` times the label's, or more, or less, pays `sdf_weight`. Where a limb meets a
  /// body without a concave crease (a shoulder, a hip, a finger's back), the quadric proxies
  /// and the smoothness hold the border nowhere in particular; the thickness holds it where
  /// the limb ends. 0: no thickness term. Default 3.
  double sdf_weight = 3.;
  /// The thickness ratio at which a point pays the whole `sdf_weight`; greater than 1.
  /// Default 2: a limb is usually at least half as thick as what it grows from.
  double sdf_ratio = 2.;
  /// Rounds of graph cut and merging in `refine_segments()` (stage 5 of `segment_point_set()`;
  /// `boundary_graph_cut()` itself cuts once), at least 1. After the first round's merging, a
  /// second round cuts again with the merged segments as labels, so the borders are placed with
  /// the proxies and median thicknesses of the final parts, and merges again across the borders
  /// it finds. Default 2.
  std::size_t rounds = 2;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

inline void check_graph_cut_options(const Graph_cut_options& o)
{
  if(!(o.smoothness >= 0.) || !std::isfinite(o.smoothness))
    throw Invalid_input_error("graph_cut.smoothness must be finite and non-negative, got " + std::to_string(o.smoothness));
  if(!(o.concavity_scale > 0.) || !std::isfinite(o.concavity_scale))
    throw Invalid_input_error("graph_cut.concavity_scale must be finite and positive, got " +
                              std::to_string(o.concavity_scale));
  if(!(o.data_cap > 0.) || !std::isfinite(o.data_cap))
    throw Invalid_input_error("graph_cut.data_cap must be finite and positive, got " + std::to_string(o.data_cap));
  if(!(o.sdf_weight >= 0.) || !std::isfinite(o.sdf_weight))
    throw Invalid_input_error("graph_cut.sdf_weight must be finite and non-negative, got " + std::to_string(o.sdf_weight));
  if(!(o.sdf_ratio > 1.) || !std::isfinite(o.sdf_ratio))
    throw Invalid_input_error("graph_cut.sdf_ratio must be finite and greater than 1, got " + std::to_string(o.sdf_ratio));
  if(o.rounds < 1)
    throw Invalid_input_error("graph_cut.rounds must be at least 1");
}

// The connected components of the graph over `0..n-1` whose edges `for_each_edge(link)` passes
// to `link(i, j)`: `component[i]` is numbered 0, 1, ... in order of the smallest vertex of each
// component, so the ids do not depend on the order of the edges. Returns their number.
template <typename EdgeEnumerator>
std::size_t number_components(std::size_t n, const EdgeEnumerator& for_each_edge, std::vector<std::size_t>& component)
{
  typedef boost::iterator_property_map<std::vector<std::size_t>::iterator, boost::identity_property_map> Map;
  std::vector<std::size_t> rank(n), parent(n);
  boost::disjoint_sets<Map, Map> sets(Map(rank.begin()), Map(parent.begin()));
  for(std::size_t i = 0; i < n; ++i)
    sets.make_set(i);
  for_each_edge([&](std::size_t i, std::size_t j) { sets.union_set(i, j); });
  std::vector<std::size_t> number_of_root(n, no_region);
  component.resize(n);
  std::size_t count = 0;
  for(std::size_t i = 0; i < n; ++i)
  {
    std::size_t& number = number_of_root[sets.find_set(i)];
    if(number == no_region)
      number = count++;
    component[i] = number;
  }
  return count;
}

// The components of equal label of the neighborhood graph, numbered as by number_components().
inline std::size_t label_components(const Neighborhood_graph& graph, const std::vector<std::size_t>& label,
                                    std::vector<std::size_t>& component)
{
  const std::size_t n = graph.number_of_points();
  return number_components(
    n,
    [&](const auto& link) {
      for(std::size_t i = 0; i < n; ++i)
        for(auto j : graph.neighbors(i))
          if(label[i] == label[j])
            link(i, j);
    },
    component);
}

// The flow network of one expansion move for Boost's boykov_kolmogorov_max_flow(): the source,
// the sink, a vertex per point and per edge between points of different labels. A vertex left
// in the sink's search tree by the max-flow is on the cut's alpha side.
class Expansion_move_graph
{
  typedef boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS> Traits;
  typedef boost::adjacency_list<
    boost::vecS, boost::vecS, boost::directedS,
    boost::property<boost::vertex_color_t, boost::default_color_type,
                    boost::property<boost::vertex_distance_t, double,
                                    boost::property<boost::vertex_predecessor_t, Traits::edge_descriptor> > >,
    boost::property<boost::edge_capacity_t, double,
                    boost::property<boost::edge_residual_capacity_t, double,
                                    boost::property<boost::edge_reverse_t, Traits::edge_descriptor> > > >
    Graph;

public:
  typedef Traits::vertex_descriptor Vertex;

  void clear()
  {
    m_graph.clear();
    m_source = boost::add_vertex(m_graph);
    m_sink = boost::add_vertex(m_graph);
  }

  Vertex add_vertex() { return boost::add_vertex(m_graph); }

  // `to_alpha` is paid when v takes alpha, `keep` when it keeps its label.
  void add_terminal_edges(Vertex v, double to_alpha, double keep)
  {
    add_edge(m_source, v, to_alpha, 0.);
    add_edge(v, m_sink, keep, 0.);
  }

  // An arc u -> v and its reverse arc, which the max-flow needs for the residual graph.
  void add_edge(Vertex u, Vertex v, double capacity, double reverse_capacity)
  {
    const Traits::edge_descriptor forward = boost::add_edge(u, v, m_graph).first;
    const Traits::edge_descriptor backward = boost::add_edge(v, u, m_graph).first;
    boost::put(boost::edge_reverse, m_graph, forward, backward);
    boost::put(boost::edge_reverse, m_graph, backward, forward);
    boost::put(boost::edge_capacity, m_graph, forward, capacity);
    boost::put(boost::edge_capacity, m_graph, backward, reverse_capacity);
  }

  double max_flow() { return boost::boykov_kolmogorov_max_flow(m_graph, m_source, m_sink); }

  bool takes_alpha(Vertex v) const
  {
    return boost::get(boost::vertex_color, m_graph, v) == boost::color_traits<boost::default_color_type>::white();
  }

private:
  Graph m_graph;
  Vertex m_source = 0, m_sink = 0;
};

// An alpha-expansion problem over points `0..N-1`: `cost[l][i]` is the data term of label l at
// point i, and `edge_costs[e]` is paid when the endpoints of `edges[e]` have different labels.
struct Potts_energy
{
  const std::vector<std::pair<std::size_t, std::size_t> >& edges;
  const std::vector<double>& edge_costs;
  const std::vector<std::vector<double> >& cost;
  std::vector<std::vector<std::size_t> > incident; // the edges of each point

  Potts_energy(const std::vector<std::pair<std::size_t, std::size_t> >& edges, const std::vector<double>& edge_costs,
               const std::vector<std::vector<double> >& cost, std::size_t N)
    : edges(edges), edge_costs(edge_costs), cost(cost), incident(N)
  {
    for(std::size_t e = 0; e < edges.size(); ++e)
    {
      incident[edges[e].first].push_back(e);
      incident[edges[e].second].push_back(e);
    }
  }
};

// Builds into `flow` the expansion move of `alpha` over the points `S` (`local[i]` is the
// position of i in S, `no_region` outside it; `inserted[a]` receives the vertex of `S[a]`), the
// construction of Boykov, Veksler and Zabih (2001), section 4, as CGAL's alpha expansion builds
// it. Returns the energy of the terms the move can change, at the current labels.
inline double build_expansion_move(const Potts_energy& energy, const std::vector<std::size_t>& labels,
                                   const std::vector<std::size_t>& S, const std::vector<std::size_t>& local,
                                   std::size_t alpha, Expansion_move_graph& flow,
                                   std::vector<Expansion_move_graph::Vertex>& inserted)
{
  const std::vector<std::pair<std::size_t, std::size_t> >& edges = energy.edges;
  const std::vector<double>& edge_costs = energy.edge_costs;
  const double infinity = (std::numeric_limits<double>::max)();
  flow.clear();
  inserted.resize(S.size());
  double current = 0.;
  for(std::size_t a = 0; a < S.size(); ++a)
  {
    const std::size_t i = S[a];
    double to_alpha = energy.cost[alpha][i];
    double keep = labels[i] == alpha ? infinity : energy.cost[labels[i]][i];
    current += energy.cost[labels[i]][i];
    for(std::size_t e : energy.incident[i])
    {
      const std::size_t j = edges[e].first == i ? edges[e].second : edges[e].first;
      if(local[j] != no_region)
        continue;
      // j keeps its label during this move.
      if(labels[j] != alpha)
        to_alpha += edge_costs[e];
      if(labels[i] != labels[j])
      {
        current += edge_costs[e];
        if(keep != infinity)
          keep += edge_costs[e];
      }
    }
    inserted[a] = flow.add_vertex();
    flow.add_terminal_edges(inserted[a], to_alpha, keep);
  }
  for(std::size_t a = 0; a < S.size(); ++a)
    for(std::size_t e : energy.incident[S[a]])
    {
      const std::size_t i = edges[e].first, j = edges[e].second;
      if(i != S[a] || local[j] == no_region)
        continue;
      const double w = edge_costs[e];
      const std::size_t li = labels[i], lj = labels[j];
      const Expansion_move_graph::Vertex vi = inserted[local[i]], vj = inserted[local[j]];
      if(li == lj)
      {
        if(li != alpha)
          flow.add_edge(vi, vj, w, w);
      }
      else
      {
        current += w;
        const Expansion_move_graph::Vertex between = flow.add_vertex();
        const double wi = li == alpha ? 0. : w, wj = lj == alpha ? 0. : w;
        flow.add_edge(between, vi, wi, wi);
        flow.add_edge(between, vj, wj, wj);
        flow.add_terminal_edges(between, 0., w);
      }
    }
  return current;
}

// Alpha expansion (Boykov, Veksler and Zabih) of the Potts energy
//   sum_i cost[l_i][i] + sum_(i,j) edge_cost_ij [l_i != l_j],
// as CGAL::alpha_expansion_graphcut() computes it, with one difference: the expansion move of
// label alpha is solved only over the points where alpha is allowed (cost below `forbidden`);
// the others cannot take alpha, so their labels are constants of that move and their edges
// go into the data terms of their neighbors. A label allowed on a few hundred points then
// costs a max-flow over those points, not over the whole band. Each move is a max-flow of
// Boost's boykov_kolmogorov_max_flow(), the algorithm CGAL's Boost backend runs.
// Labels are visited in increasing order, rounds repeat until no move lowers the energy.
inline void restricted_alpha_expansion(const std::vector<std::pair<std::size_t, std::size_t> >& edges,
                                       const std::vector<double>& edge_costs,
                                       const std::vector<std::vector<double> >& cost,
                                       std::vector<std::size_t>& labels, double forbidden)
{
  const std::size_t N = labels.size(), K = cost.size();
  const Potts_energy energy(edges, edge_costs, cost, N);
  std::vector<std::vector<std::size_t> > allowed(K);
  for(std::size_t l = 0; l < K; ++l)
    for(std::size_t i = 0; i < N; ++i)
      if(cost[l][i] < forbidden)
        allowed[l].push_back(i);
  std::vector<std::size_t> local(N, no_region);
  std::vector<Expansion_move_graph::Vertex> inserted;
  Expansion_move_graph flow;
  const double tolerance = 1e-10;
  for(bool improved = true; improved;)
  {
    improved = false;
    for(std::size_t alpha = 0; alpha < K; ++alpha)
    {
      const std::vector<std::size_t>& S = allowed[alpha];
      bool all_alpha = true;
      for(std::size_t i : S)
        all_alpha = all_alpha && labels[i] == alpha;
      if(S.empty() || all_alpha)
        continue;
      for(std::size_t a = 0; a < S.size(); ++a)
        local[S[a]] = a;
      const double current = build_expansion_move(energy, labels, S, local, alpha, flow, inserted);
      const double cut = flow.max_flow();
      // The cut is the energy after the move; a move that saves only rounding errors is none.
      if(current - cut > tolerance * current)
      {
        improved = true;
        for(std::size_t a = 0; a < S.size(); ++a)
          if(flow.takes_alpha(inserted[a]))
            labels[S[a]] = alpha;
      }
      for(std::size_t i : S)
        local[i] = no_region;
    }
  }
}

// Moves the points of components (of equal label) smaller than `minimum_size` into the
// neighboring component they share most edges with, where they touch it. Returns whether a
// label changed.
inline bool give_small_components_away(const Neighborhood_graph& graph, const std::vector<std::size_t>& component,
                                       std::size_t count, std::size_t minimum_size, std::vector<std::size_t>& label)
{
  const std::size_t n = graph.number_of_points();
  std::vector<std::size_t> component_size(count, 0);
  for(std::size_t i = 0; i < n; ++i)
    ++component_size[component[i]];
  std::vector<std::vector<std::size_t> > contacts(count);
  for(std::size_t i = 0; i < n; ++i)
    if(component_size[component[i]] < minimum_size)
      for(auto j : graph.neighbors(i))
        if(component[j] != component[i])
          contacts[component[i]].push_back(component[j]);
  std::vector<std::size_t> target(count, no_region);
  for(std::size_t c = 0; c < count; ++c)
  {
    std::vector<std::size_t>& row = contacts[c];
    if(component_size[c] >= minimum_size || row.empty())
      continue;
    std::sort(row.begin(), row.end());
    std::size_t best = no_region, best_count = 0;
    for(std::size_t a = 0; a < row.size();)
    {
      std::size_t b = a;
      while(b < row.size() && row[b] == row[a])
        ++b;
      // Prefer the larger neighbor on ties, then the smaller id.
      if(b - a > best_count || (b - a == best_count && component_size[row[a]] > component_size[best]))
      {
        best_count = b - a;
        best = row[a];
      }
      a = b;
    }
    target[c] = best;
  }
  bool changed = false;
  std::vector<std::size_t> new_label = label;
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t t = target[component[i]];
    if(t == no_region)
      continue;
    // The label of any point of the target component.
    for(auto j : graph.neighbors(i))
      if(component[j] == t)
      {
        new_label[i] = label[j];
        changed = true;
        break;
      }
  }
  label.swap(new_label);
  return changed;
}

// Splits every label into its connected components; components smaller than `minimum_size`
// join the neighboring label they share most edges with (repeated until stable), the others
// get ids of their own. Returns contiguous ids in order of first appearance.
inline std::vector<std::size_t> split_disconnected_segments(const Neighborhood_graph& graph,
                                                            std::vector<std::size_t> label,
                                                            std::size_t minimum_size)
{
  std::vector<std::size_t> component;
  // Points of a small component not touching the target directly follow their neighbors next
  // round; a pathological labelling that does not settle keeps its last components.
  for(int round = 0; round < 8; ++round)
  {
    const std::size_t count = label_components(graph, label, component);
    if(!give_small_components_away(graph, component, count, minimum_size, label))
      return component;
  }
  label_components(graph, label, component);
  return component;
}

// The labels of the cut are the part regions, or all regions if there is no part region:
// `label_of_region[r]` is r's label, `no_region` for a boundary region. Returns their number.
inline std::size_t part_labels(const Regions& regions, std::vector<std::size_t>& label_of_region)
{
  const std::size_t R = regions.number_of_regions();
  bool any_part = false;
  for(std::size_t r = 0; r < R; ++r)
    any_part = any_part || regions.region_kind[r] != Region_kind::boundary;
  label_of_region.assign(R, no_region);
  std::size_t K = 0;
  for(std::size_t r = 0; r < R; ++r)
    if(!any_part || regions.region_kind[r] != Region_kind::boundary)
      label_of_region[r] = K++;
  return K;
}

// The labels before the cut: a part point has its region's label, a boundary point takes the
// label of the nearest part point along the graph, label 0 where none is connected.
inline std::vector<std::size_t> initial_labels(const Neighborhood_graph& graph, const Regions& regions,
                                               const std::vector<std::size_t>& label_of_region)
{
  const std::size_t n = graph.number_of_points();
  std::vector<std::size_t> label(n, no_region);
  std::vector<std::size_t> frontier, next;
  for(std::size_t i = 0; i < n; ++i)
  {
    label[i] = label_of_region[regions.region_of_point[i]];
    if(label[i] != no_region)
      frontier.push_back(i);
  }
  while(!frontier.empty())
  {
    next.clear();
    for(std::size_t i : frontier)
      for(auto j : graph.neighbors(i))
        if(label[j] == no_region)
        {
          label[j] = label[i];
          next.push_back(j);
        }
    frontier.swap(next);
  }
  for(std::size_t& l : label) // a component made only of boundary points
    if(l == no_region)
      l = 0;
  return label;
}

// The points the cut relabels: boundary points and points within `rings` graph rings of a
// border between labels.
struct Band
{
  std::vector<int> ring;               // of every point; -1 outside the band
  std::vector<std::size_t> points;     // by increasing index
  std::vector<std::size_t> index;      // of every point in `points`; no_region outside the band
};

inline Band border_band(const Neighborhood_graph& graph, const Regions& regions,
                        const std::vector<std::size_t>& label_of_region, const std::vector<std::size_t>& label,
                        std::size_t rings)
{
  const std::size_t n = graph.number_of_points();
  Band band;
  band.ring.assign(n, -1);
  std::vector<std::size_t> frontier, next;
  for(std::size_t i = 0; i < n; ++i)
  {
    bool border = label_of_region[regions.region_of_point[i]] == no_region;
    for(auto j : graph.neighbors(i))
      border = border || label[j] != label[i];
    if(border)
    {
      band.ring[i] = 0;
      frontier.push_back(i);
    }
  }
  for(int r = 1; r <= int(rings) && !frontier.empty(); ++r)
  {
    next.clear();
    for(std::size_t i : frontier)
      for(auto j : graph.neighbors(i))
        if(band.ring[j] < 0)
        {
          band.ring[j] = r;
          next.push_back(j);
        }
    frontier.swap(next);
  }
  band.index.assign(n, no_region);
  for(std::size_t i = 0; i < n; ++i)
    if(band.ring[i] >= 0)
    {
      band.index[i] = band.points.size();
      band.points.push_back(i);
    }
  return band;
}

// The points of every label (`members`) and those of them outside the band (`core`), where a
// label's proxy and thickness are measured.
struct Label_points
{
  std::vector<std::vector<std::size_t> > members, core;

  Label_points(const std::vector<std::size_t>& label, const Band& band, std::size_t K) : members(K), core(K)
  {
    for(std::size_t i = 0; i < label.size(); ++i)
    {
      members[label[i]].push_back(i);
      if(band.ring[i] < 0)
        core[label[i]].push_back(i);
    }
  }
};

// The proxy of every label, fitted on its core points (all its points if few).
inline std::vector<Quadric_proxy> label_proxies(const std::vector<Point>& points, const Label_points& of_label)
{
  std::vector<Quadric_proxy> proxy(of_label.members.size());
  for(std::size_t l = 0; l < proxy.size(); ++l)
    if(!of_label.members[l].empty())
      proxy[l].fit(points, of_label.core[l].size() >= 20 ? of_label.core[l] : of_label.members[l]);
  return proxy;
}

// The thickness term of the data term (`Graph_cut_options::sdf_weight`): a band point's log
// shape diameter is the mean over itself and its neighbors that have one (stage 4 shoots rays
// from every 4th point by default); a label's is the median over its core points (over all its
// points if fewer than 10 of those have one). Zero without shape diameters.
class Thickness_term
{
public:
  Thickness_term(const Neighborhood_graph& graph, const std::vector<double>* sdf, const Band& band,
                 const Label_points& of_label, const Graph_cut_options& options)
    : m_use(sdf != nullptr && options.sdf_weight > 0.), m_weight(options.sdf_weight),
      m_log_ratio(std::log(options.sdf_ratio))
  {
    if(!m_use)
      return;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::size_t n = graph.number_of_points();
    std::vector<double> log_sdf(n, nan); // NaN where there is no shape diameter
    for(std::size_t i = 0; i < n; ++i)
      if(is_shape_diameter((*sdf)[i]))
        log_sdf[i] = std::log((*sdf)[i]);
    m_point_log_sdf.assign(n, nan);
    for(std::size_t i : band.points) // only band points have a data term
    {
      double sum = 0.;
      int count = 0;
      const auto add = [&](std::size_t j) {
        if(std::isfinite(log_sdf[j]))
        {
          sum += log_sdf[j];
          ++count;
        }
      };
      add(i);
      for(auto j : graph.neighbors(i))
        add(j);
      if(count > 0)
        m_point_log_sdf[i] = sum / count;
    }
    m_label_log_sdf.assign(of_label.members.size(), nan);
    std::vector<double> values;
    for(std::size_t l = 0; l < m_label_log_sdf.size(); ++l)
    {
      for(const std::vector<std::size_t>* points_of_label : {&of_label.core[l], &of_label.members[l]})
      {
        values.clear();
        for(std::size_t i : *points_of_label)
          if(std::isfinite(log_sdf[i]))
            values.push_back(log_sdf[i]);
        if(values.size() >= 10)
          break;
      }
      if(!values.empty())
        m_label_log_sdf[l] = median(values);
    }
  }

  // Of label l at point i.
  double operator()(std::size_t l, std::size_t i) const
  {
    if(!m_use || !std::isfinite(m_point_log_sdf[i]) || !std::isfinite(m_label_log_sdf[l]))
      return 0.;
    const double d = (m_point_log_sdf[i] - m_label_log_sdf[l]) / m_log_ratio;
    return m_weight * (std::min)(d * d, 1.);
  }

private:
  bool m_use;
  double m_weight, m_log_ratio;
  std::vector<double> m_point_log_sdf, m_label_log_sdf;
};

// The energy of the cut over the band, indexed by band position: the data term of every label
// (`forbidden` for a label absent from the point's 2-ring; an edge leaving the band adds its
// cost where the label differs from the outside point's) and the edges inside the band, each
// once, with their smoothness costs.
struct Band_energy
{
  std::vector<std::vector<double> > cost;
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  std::vector<double> edge_costs;
};

inline Band_energy band_energy(const std::vector<Point>& points, const Neighborhood_graph& graph,
                               const Concave_convex_features& features, const Graph_cut_options& options,
                               const std::vector<std::size_t>& label, const Band& band, std::size_t K,
                               const std::vector<Quadric_proxy>& proxy, const Thickness_term& thickness_cost,
                               double forbidden)
{
  const double unit = (std::max)(graph.mean_spacing() * graph.mean_spacing(), 1e-300);
  Band_energy energy;
  energy.cost.assign(K, std::vector<double>(band.points.size(), forbidden));
  std::vector<std::size_t> near;
  for(std::size_t b = 0; b < band.points.size(); ++b)
  {
    const std::size_t i = band.points[b];
    // Allowed labels: those of the 2-ring.
    near.assign(1, label[i]);
    for(auto j : graph.neighbors(i))
    {
      near.push_back(label[j]);
      for(auto k : graph.neighbors(j))
        near.push_back(label[k]);
    }
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    for(std::size_t l : near)
      energy.cost[l][b] =
        (std::min)(proxy[l].squared_distance(points[i]) / unit, options.data_cap) + thickness_cost(l, i);
    for(std::size_t e = graph.entry_begin(i); e < graph.entry_end(i); ++e)
    {
      const std::size_t j = graph.target(e);
      const double w = options.smoothness * concavity_weight(features.relation(e), options.concavity_scale);
      if(band.index[j] != no_region)
      {
        if(i < j)
        {
          energy.edges.emplace_back(b, band.index[j]);
          energy.edge_costs.push_back(w);
        }
      }
      else
        for(std::size_t l : near)
          if(l != label[j])
            energy.cost[l][b] += w;
    }
  }
  return energy;
}

// The energy is a sum over the connected components of the band (edges leaving the band are in
// the data term): each component is optimized alone, in order of its first point, over the
// labels allowed on it, usually two or three, instead of one expansion per label of the shape
// over the whole band. Writes the new labels of the band points into `label`.
inline void expand_per_band_component(const Band& band, const Band_energy& energy, double forbidden,
                                      std::vector<std::size_t>& label)
{
  const std::size_t B = band.points.size(), K = energy.cost.size();
  std::vector<std::size_t> component;
  const std::size_t count = number_components(
    B,
    [&](const auto& link) {
      for(const std::pair<std::size_t, std::size_t>& edge : energy.edges)
        link(edge.first, edge.second);
    },
    component);
  // The points and the edges of every component, by increasing index.
  std::vector<std::vector<std::size_t> > nodes(count), component_edges(count);
  for(std::size_t b = 0; b < B; ++b)
    nodes[component[b]].push_back(b);
  for(std::size_t e = 0; e < energy.edges.size(); ++e)
    component_edges[component[energy.edges[e].first]].push_back(e);

  std::vector<std::size_t> local(B, no_region), local_label(K, no_region), labels_here;
  for(std::size_t c = 0; c < count; ++c)
  {
    labels_here.clear();
    for(std::size_t b : nodes[c])
      for(std::size_t l = 0; l < K; ++l)
        if(energy.cost[l][b] < forbidden && local_label[l] == no_region)
        {
          local_label[l] = labels_here.size();
          labels_here.push_back(l);
        }
    if(labels_here.size() > 1)
    {
      for(std::size_t a = 0; a < nodes[c].size(); ++a)
        local[nodes[c][a]] = a;
      std::vector<std::pair<std::size_t, std::size_t> > local_edges;
      std::vector<double> local_edge_costs;
      for(std::size_t e : component_edges[c])
      {
        local_edges.emplace_back(local[energy.edges[e].first], local[energy.edges[e].second]);
        local_edge_costs.push_back(energy.edge_costs[e]);
      }
      std::vector<std::vector<double> > local_cost(labels_here.size(), std::vector<double>(nodes[c].size()));
      std::vector<std::size_t> local_labels(nodes[c].size());
      for(std::size_t a = 0; a < nodes[c].size(); ++a)
      {
        for(std::size_t m = 0; m < labels_here.size(); ++m)
          local_cost[m][a] = energy.cost[labels_here[m]][nodes[c][a]];
        local_labels[a] = local_label[label[band.points[nodes[c][a]]]];
      }
      restricted_alpha_expansion(local_edges, local_edge_costs, local_cost, local_labels, forbidden);
      for(std::size_t a = 0; a < nodes[c].size(); ++a)
        label[band.points[nodes[c][a]]] = labels_here[local_labels[a]];
    }
    for(std::size_t l : labels_here)
      local_label[l] = no_region;
  }
}

// boundary_graph_cut(), with or without shape diameters (`sdf` may be null).
inline std::vector<std::size_t> boundary_graph_cut(const Neighborhood_graph& graph,
                                                   const Concave_convex_features& features,
                                                   const Regions& regions, const Graph_cut_options& options,
                                                   const std::vector<double>* sdf)
{
  const std::vector<Point>& points = graph.points();
  const std::size_t n = graph.number_of_points();
  if(sdf != nullptr && sdf->size() != n)
    throw Invalid_input_error("boundary_graph_cut: " + std::to_string(sdf->size()) + " shape diameters for " +
                              std::to_string(n) + " points");
  internal::check_graph_cut_options(options);
  const std::size_t minimum_size =
    options.minimum_segment_size ? *options.minimum_segment_size : (std::max)(std::size_t(10), n / 1000);

  std::vector<std::size_t> label_of_region;
  const std::size_t K = internal::part_labels(regions, label_of_region);
  std::vector<std::size_t> label = internal::initial_labels(graph, regions, label_of_region);
  if(K > 1)
  {
    const internal::Band band = internal::border_band(graph, regions, label_of_region, label, options.band_rings);
    const internal::Label_points of_label(label, band, K);
    const std::vector<Quadric_proxy> proxy = internal::label_proxies(points, of_label);
    const internal::Thickness_term thickness(graph, sdf, band, of_label, options);
    const double forbidden = 1e6; // above any energy a move can save
    const internal::Band_energy energy =
      internal::band_energy(points, graph, features, options, label, band, K, proxy, thickness, forbidden);
    internal::expand_per_band_component(band, energy, forbidden, label);
  }
  return internal::split_disconnected_segments(graph, label, minimum_size);
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationStage5

  Stage 5 of the method: the final segment of every point.

  The labels are the part regions (every region that is not a boundary region; if there are
  none, all regions). Boundary-region points first take the label of the nearest part region
  along the graph; then the points of a band of `band_rings` rings along every border between
  labels are relabelled by an alpha expansion (the moves of `CGAL::alpha_expansion_graphcut()`,
  each a max-flow of Boost's `boykov_kolmogorov_max_flow()`) over the symmetric kNN graph
  restricted to the band, with
  - a data term: the squared Sampson distance of the point to the label's `Quadric_proxy`,
    in squared mean spacings, capped at `data_cap`, plus, when `sdf` is given, a thickness term
    (`Graph_cut_options::sdf_weight`) that grows with the ratio of the point's shape diameter to
    the label's; labels absent from the point's 2-ring are forbidden;
  - a smoothness term on each cut edge: `smoothness * exp(-(max(0, -c_ij)/concavity_scale)^2)`,
    cheap across concave edges and dear across convex or planar ones (the minima rule); an
    edge to a point outside the band adds its cost to the data term.

  Afterwards segments split into connected components (small ones join a neighbor, see
  `Graph_cut_options::minimum_segment_size`) and ids are made contiguous `0..K-1`.
  \param graph the neighborhood graph (stage 0), with the positions.
  \param features the concave-convex features over `graph` (stage 1), for the smoothness term.
  \param regions the regions after stage 4 (or any earlier stage), with their kinds.
  \param sdf one shape diameter per point (stage 4; `no_sdf_value`, or any value that is not
         finite and positive, where there is none), for the thickness term.
  \param options the parameters.
  \pre `features` and `regions.region_of_point` have `graph.number_of_points()` entries, and
       every point has a region.
  \throws Invalid_input_error if the size of `sdf` is not the number of points.

  \return the segment of every point.
*/
inline std::vector<std::size_t> boundary_graph_cut(const Neighborhood_graph& graph,
                                                   const Concave_convex_features& features,
                                                   const Regions& regions, const std::vector<double>& sdf,
                                                   const Graph_cut_options& options = Graph_cut_options())
{
  return internal::boundary_graph_cut(graph, features, regions, options, &sdf);
}

/*!
  \ingroup PkgLCCHSegmentationStage5
  The same without shape diameters: the data term has no thickness term.
*/
inline std::vector<std::size_t> boundary_graph_cut(const Neighborhood_graph& graph,
                                                   const Concave_convex_features& features,
                                                   const Regions& regions,
                                                   const Graph_cut_options& options = Graph_cut_options())
{
  return internal::boundary_graph_cut(graph, features, regions, options, nullptr);
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_BOUNDARY_GRAPH_CUT_H
