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

#include <CGAL/boost/graph/alpha_expansion_graphcut.h>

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

// Alpha expansion (Boykov, Veksler and Zabih) of the Potts energy
//   sum_i cost[l_i][i] + sum_(i,j) edge_cost_ij [l_i != l_j],
// as CGAL::alpha_expansion_graphcut() computes it, with one difference: the expansion move of
// label alpha is solved only over the points where alpha is allowed (cost below `forbidden`);
// the others cannot take alpha, so their labels are constants of that move and their edges
// go into the data terms of their neighbors. A label allowed on a few hundred points then
// costs a max-flow over those points, not over the whole band. The max-flow is CGAL's own
// (`Alpha_expansion_boost_adjacency_list_impl`, Boost's boykov_kolmogorov_max_flow()).
// Labels are visited in increasing order, rounds repeat until no move lowers the energy.
inline void restricted_alpha_expansion(const std::vector<std::pair<std::size_t, std::size_t> >& edges,
                                       const std::vector<double>& edge_costs,
                                       const std::vector<std::vector<double> >& cost,
                                       std::vector<std::size_t>& labels, double forbidden)
{
  typedef CGAL::Alpha_expansion_boost_adjacency_list_impl Max_flow;
  const std::size_t N = labels.size(), K = cost.size();
  const std::size_t none = std::size_t(-1);
  const double infinity = (std::numeric_limits<double>::max)();
  std::vector<std::vector<std::size_t> > incident(N);
  for(std::size_t e = 0; e < edges.size(); ++e)
  {
    incident[edges[e].first].push_back(e);
    incident[edges[e].second].push_back(e);
  }
  std::vector<std::vector<std::size_t> > allowed(K);
  for(std::size_t l = 0; l < K; ++l)
    for(std::size_t i = 0; i < N; ++i)
      if(cost[l][i] < forbidden)
        allowed[l].push_back(i);
  std::vector<std::size_t> local(N, none);
  std::vector<Max_flow::Vertex_descriptor> inserted;
  std::vector<std::size_t> move_labels;
  Max_flow flow;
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
      flow.clear_graph();
      inserted.resize(S.size());
      move_labels.resize(S.size());
      double energy = 0.; // of the terms the move can change, at the current labels
      for(std::size_t a = 0; a < S.size(); ++a)
      {
        const std::size_t i = S[a];
        move_labels[a] = labels[i];
        double to_alpha = cost[alpha][i];
        double keep = labels[i] == alpha ? infinity : cost[labels[i]][i];
        energy += cost[labels[i]][i];
        for(std::size_t e : incident[i])
        {
          const std::size_t j = edges[e].first == i ? edges[e].second : edges[e].first;
          if(local[j] != none)
            continue;
          // j keeps its label during this move.
          if(labels[j] != alpha)
            to_alpha += edge_costs[e];
          if(labels[i] != labels[j])
          {
            energy += edge_costs[e];
            if(keep != infinity)
              keep += edge_costs[e];
          }
        }
        inserted[a] = flow.add_vertex();
        flow.add_tweight(inserted[a], to_alpha, keep);
      }
      for(std::size_t a = 0; a < S.size(); ++a)
        for(std::size_t e : incident[S[a]])
        {
          const std::size_t i = edges[e].first, j = edges[e].second;
          if(i != S[a] || local[j] == none)
            continue;
          const double w = edge_costs[e];
          const std::size_t li = labels[i], lj = labels[j];
          Max_flow::Vertex_descriptor vi = inserted[local[i]], vj = inserted[local[j]];
          if(li == lj)
          {
            if(li != alpha)
              flow.add_edge(vi, vj, w, w);
          }
          else
          {
            energy += w;
            Max_flow::Vertex_descriptor between = flow.add_vertex();
            const double wi = li == alpha ? 0. : w, wj = lj == alpha ? 0. : w;
            flow.add_edge(between, vi, wi, wi);
            flow.add_edge(between, vj, wj, wj);
            flow.add_tweight(between, 0., w);
          }
        }
      flow.init_vertices();
      const double cut = flow.max_flow();
      if(energy - cut > tolerance * energy)
      {
        improved = true;
        for(std::size_t a = 0; a < S.size(); ++a)
          flow.update(CGAL::make_property_map(move_labels), inserted, a, a, alpha);
        for(std::size_t a = 0; a < S.size(); ++a)
          labels[S[a]] = move_labels[a];
      }
      for(std::size_t i : S)
        local[i] = none;
    }
  }
}

// Splits every label into its connected components; components smaller than `minimum_size`
// join the neighboring label they share most edges with (repeated until stable), the others
// get ids of their own. Returns contiguous ids in order of first appearance.
inline std::vector<std::size_t> split_disconnected_segments(const Neighborhood_graph& graph,
                                                            std::vector<std::size_t> label,
                                                            std::size_t minimum_size)
{
  const std::size_t n = graph.number_of_points();
  for(int round = 0; round < 8; ++round)
  {
    // Components of equal label.
    std::vector<std::size_t> component(n, no_region);
    std::vector<std::size_t> component_size;
    for(std::size_t s = 0; s < n; ++s)
    {
      if(component[s] != no_region)
        continue;
      const std::size_t id = component_size.size();
      std::vector<std::size_t> stack(1, s);
      component[s] = id;
      std::size_t size = 0;
      while(!stack.empty())
      {
        const std::size_t i = stack.back();
        stack.pop_back();
        ++size;
        for(auto j : graph.neighbors(i))
          if(component[j] == no_region && label[j] == label[i])
          {
            component[j] = id;
            stack.push_back(j);
          }
      }
      component_size.push_back(size);
    }
    // Small components: the most connected neighboring component of another label.
    std::vector<std::vector<std::pair<std::size_t, std::size_t> > > contacts(component_size.size());
    for(std::size_t i = 0; i < n; ++i)
      if(component_size[component[i]] < minimum_size)
        for(auto j : graph.neighbors(i))
          if(component[j] != component[i])
            contacts[component[i]].emplace_back(component[j], 1);
    bool changed = false;
    std::vector<std::size_t> target(component_size.size(), no_region);
    for(std::size_t c = 0; c < component_size.size(); ++c)
    {
      if(component_size[c] >= minimum_size || contacts[c].empty())
        continue;
      auto& row = contacts[c];
      std::sort(row.begin(), row.end());
      std::size_t best = no_region, best_count = 0;
      for(std::size_t a = 0; a < row.size();)
      {
        std::size_t b = a;
        while(b < row.size() && row[b].first == row[a].first)
          ++b;
        // Prefer the larger neighbor on ties, then the smaller id.
        if(b - a > best_count ||
           (b - a == best_count && component_size[row[a].first] > component_size[best]))
        {
          best_count = b - a;
          best = row[a].first;
        }
        a = b;
      }
      target[c] = best;
    }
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
    // Points of a small component not touching the target directly follow their neighbors
    // next round; stop when nothing changes.
    label.swap(new_label);
    if(!changed)
    {
      // Final ids: one per component.
      Regions r;
      r.region_of_point = component;
      r.region_kind.assign(component_size.size(), Region_kind::unclassified);
      compact_regions(r);
      return r.region_of_point;
    }
  }
  // Did not settle (pathological): one id per component of the current labelling.
  std::vector<std::size_t> component(n, no_region);
  std::size_t count = 0;
  for(std::size_t s = 0; s < n; ++s)
  {
    if(component[s] != no_region)
      continue;
    std::vector<std::size_t> stack(1, s);
    component[s] = count;
    while(!stack.empty())
    {
      const std::size_t i = stack.back();
      stack.pop_back();
      for(auto j : graph.neighbors(i))
        if(component[j] == no_region && label[j] == label[i])
        {
          component[j] = count;
          stack.push_back(j);
        }
    }
    ++count;
  }
  return component;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationStage5

  Stage 5 of the method: the final segment of every point.

  The labels are the part regions (every region that is not a boundary region; if there are
  none, all regions). Boundary-region points first take the label of the nearest part region
  along the graph; then the points of a band of `band_rings` rings along every border between
  labels are relabelled by an alpha expansion (`CGAL::alpha_expansion_graphcut()` with its
  Boost backend, each expansion a max-flow) over the symmetric kNN graph restricted to the
  band, with
  - a data term: the squared Sampson distance of the point to the label's `Quadric_proxy`,
    in squared mean spacings, capped at `data_cap`, plus, when `sdf` is given, a thickness term
    (`Graph_cut_options::sdf_weight`) that grows with the ratio of the point's shape diameter to
    the label's; labels absent from the point's 2-ring are forbidden;
  - a smoothness term on each cut edge: `smoothness * exp(-(max(0, -c_ij)/concavity_scale)^2)`,
    cheap across concave edges and dear across convex or planar ones (the minima rule); an
    edge to a point outside the band adds its cost to the data term.

  Afterwards segments split into connected components (small ones join a neighbor, see
  `Graph_cut_options::minimum_segment_size`) and ids are made contiguous `0..K-1`.
  \param points the positions (indexed like the graph), as `CGAL::Simple_cartesian<double>::Point_3`.
  \param graph the neighborhood graph (stage 0).
  \param features the concave-convex features over `graph` (stage 1), for the smoothness term.
  \param regions the regions after stage 4 (or any earlier stage), with their kinds.
  \param options the parameters.
  \param sdf optional: one shape diameter per point (stage 4; `no_sdf_value`, or any value that
         is not finite and positive, where there is none), for the thickness term.
  \pre `points`, `features` and `regions.region_of_point` have `graph.number_of_points()` entries,
       and every point has a region.
  \throws Invalid_input_error if `sdf` is given and its size is not the number of points.

  \return the segment of every point.
*/
inline std::vector<std::size_t> boundary_graph_cut(const std::vector<internal::Point>& points,
                                                   const Neighborhood_graph& graph,
                                                   const Concave_convex_features& features,
                                                   const Regions& regions,
                                                   const Graph_cut_options& options = Graph_cut_options(),
                                                   const std::vector<double>* sdf = nullptr)
{
  const std::size_t n = graph.number_of_points();
  if(sdf != nullptr && sdf->size() != n)
    throw Invalid_input_error("boundary_graph_cut: " + std::to_string(sdf->size()) + " shape diameters for " +
                              std::to_string(n) + " points");
  const std::size_t R = regions.number_of_regions();
  internal::check_graph_cut_options(options);
  const std::size_t minimum_size =
    options.minimum_segment_size ? *options.minimum_segment_size : (std::max)(std::size_t(10), n / 1000);
  // Part labels.
  std::vector<std::size_t> label_of_region(R, no_region);
  std::size_t K = 0;
  bool any_part = false;
  for(std::size_t r = 0; r < R; ++r)
    any_part = any_part || regions.region_kind[r] != Region_kind::boundary;
  for(std::size_t r = 0; r < R; ++r)
    if(!any_part || regions.region_kind[r] != Region_kind::boundary)
      label_of_region[r] = K++;

  // Initial labels: boundary points take the nearest part label along the graph.
  std::vector<std::size_t> label(n, no_region);
  std::vector<std::size_t> frontier;
  for(std::size_t i = 0; i < n; ++i)
  {
    label[i] = label_of_region[regions.region_of_point[i]];
    if(label[i] != no_region)
      frontier.push_back(i);
  }
  while(!frontier.empty())
  {
    std::vector<std::size_t> next;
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

  if(K > 1)
  {
    // The band: boundary points and points within band_rings of a label border.
    std::vector<int> ring(n, -1);
    frontier.clear();
    for(std::size_t i = 0; i < n; ++i)
    {
      bool border = label_of_region[regions.region_of_point[i]] == no_region;
      for(auto j : graph.neighbors(i))
        border = border || label[j] != label[i];
      if(border)
      {
        ring[i] = 0;
        frontier.push_back(i);
      }
    }
    for(int r = 1; r <= int(options.band_rings) && !frontier.empty(); ++r)
    {
      std::vector<std::size_t> next;
      for(std::size_t i : frontier)
        for(auto j : graph.neighbors(i))
          if(ring[j] < 0)
          {
            ring[j] = r;
            next.push_back(j);
          }
      frontier.swap(next);
    }
    std::vector<std::size_t> band, band_index(n, no_region);
    for(std::size_t i = 0; i < n; ++i)
      if(ring[i] >= 0)
      {
        band_index[i] = band.size();
        band.push_back(i);
      }

    // Proxies of the labels, fitted on their points outside the band (all of them if few).
    std::vector<std::vector<std::size_t> > members(K), core(K);
    for(std::size_t i = 0; i < n; ++i)
    {
      members[label[i]].push_back(i);
      if(ring[i] < 0)
        core[label[i]].push_back(i);
    }
    std::vector<Quadric_proxy> proxy(K);
    for(std::size_t l = 0; l < K; ++l)
      if(!members[l].empty())
        proxy[l].fit(points, core[l].size() >= 20 ? core[l] : members[l]);

    // The thickness term: a band point's log shape diameter is the mean over itself and its
    // neighbors that have one (stage 4 shoots rays from every 4th point by default); a label's
    // is the median over its core points (over all its points if fewer than 10 of those have one).
    const bool use_sdf = sdf != nullptr && options.sdf_weight > 0.;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<double> point_log_sdf(use_sdf ? n : 0, nan), label_log_sdf(K, nan);
    if(use_sdf)
    {
      std::vector<double> log_sdf(n, nan); // NaN where there is no shape diameter
      for(std::size_t i = 0; i < n; ++i)
        if(internal::is_shape_diameter((*sdf)[i]))
          log_sdf[i] = std::log((*sdf)[i]);
      for(std::size_t i : band) // only band points have a data term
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
          point_log_sdf[i] = sum / count;
      }
      for(std::size_t l = 0; l < K; ++l)
      {
        std::vector<double> values;
        for(const std::vector<std::size_t>* points_of_label : {&core[l], &members[l]})
        {
          values.clear();
          for(std::size_t i : *points_of_label)
            if(std::isfinite(log_sdf[i]))
              values.push_back(log_sdf[i]);
          if(values.size() >= 10)
            break;
        }
        if(!values.empty())
          label_log_sdf[l] = internal::upper_median(values);
      }
    }
    const double log_sdf_ratio = std::log(options.sdf_ratio);
    const auto thickness_cost = [&](std::size_t l, std::size_t i) {
      if(!use_sdf || !std::isfinite(point_log_sdf[i]) || !std::isfinite(label_log_sdf[l]))
        return 0.;
      const double d = (point_log_sdf[i] - label_log_sdf[l]) / log_sdf_ratio;
      return options.sdf_weight * (std::min)(d * d, 1.);
    };

    const double unit = (std::max)(graph.mean_spacing() * graph.mean_spacing(), 1e-300);
    const double forbidden = 1e6;
    const auto edge_cost = [&](std::size_t entry) {
      return options.smoothness * internal::concavity_weight(features.relation(entry), options.concavity_scale);
    };

    std::vector<std::vector<double> > cost(K, std::vector<double>(band.size(), forbidden));
    std::vector<std::pair<std::size_t, std::size_t> > edges;
    std::vector<double> edge_costs;
    std::vector<std::size_t> band_labels(band.size());
    std::vector<char> allowed(K, 0);
    for(std::size_t b = 0; b < band.size(); ++b)
    {
      const std::size_t i = band[b];
      band_labels[b] = label[i];
      // Allowed labels: those of the 2-ring.
      std::vector<std::size_t> near(1, label[i]);
      for(auto j : graph.neighbors(i))
      {
        near.push_back(label[j]);
        for(auto k : graph.neighbors(j))
          near.push_back(label[k]);
      }
      std::sort(near.begin(), near.end());
      near.erase(std::unique(near.begin(), near.end()), near.end());
      for(std::size_t l : near)
        cost[l][b] = (std::min)(proxy[l].squared_distance(points[i]) / unit, options.data_cap) + thickness_cost(l, i);
      for(std::size_t e = graph.entry_begin(i); e < graph.entry_end(i); ++e)
      {
        const std::size_t j = graph.target(e);
        const double w = edge_cost(e);
        if(band_index[j] != no_region)
        {
          if(i < j)
          {
            edges.emplace_back(b, band_index[j]);
            edge_costs.push_back(w);
          }
        }
        else
          for(std::size_t l : near)
            if(l != label[j])
              cost[l][b] += w;
      }
    }
    // The energy is a sum over the connected components of the band (edges leaving the band
    // are in the data term): each component is optimized alone, over the labels allowed on
    // it, usually two or three, instead of one expansion per label of the shape over the
    // whole band.
    std::vector<std::vector<std::size_t> > band_neighbors(band.size());
    for(std::size_t e = 0; e < edges.size(); ++e)
    {
      band_neighbors[edges[e].first].push_back(e);
      band_neighbors[edges[e].second].push_back(e);
    }
    std::vector<std::size_t> component(band.size(), no_region), local(band.size(), no_region);
    std::vector<std::size_t> local_label(K, no_region);
    for(std::size_t s = 0; s < band.size(); ++s)
    {
      if(component[s] != no_region)
        continue;
      // The component of s, its edges (each once) and its labels.
      std::vector<std::size_t> nodes(1, s), component_edges;
      component[s] = s;
      for(std::size_t q = 0; q < nodes.size(); ++q)
        for(std::size_t e : band_neighbors[nodes[q]])
        {
          const std::size_t t = edges[e].first == nodes[q] ? edges[e].second : edges[e].first;
          if(component[t] == no_region)
          {
            component[t] = s;
            nodes.push_back(t);
          }
          if(edges[e].first == nodes[q])
            component_edges.push_back(e);
        }
      std::sort(nodes.begin(), nodes.end());
      std::sort(component_edges.begin(), component_edges.end());
      std::vector<std::size_t> labels_here;
      for(std::size_t b : nodes)
        for(std::size_t l = 0; l < K; ++l)
          if(cost[l][b] < forbidden && local_label[l] == no_region)
          {
            local_label[l] = labels_here.size();
            labels_here.push_back(l);
          }
      if(labels_here.size() > 1)
      {
        for(std::size_t a = 0; a < nodes.size(); ++a)
          local[nodes[a]] = a;
        std::vector<std::pair<std::size_t, std::size_t> > local_edges;
        std::vector<double> local_edge_costs;
        for(std::size_t e : component_edges)
        {
          local_edges.emplace_back(local[edges[e].first], local[edges[e].second]);
          local_edge_costs.push_back(edge_costs[e]);
        }
        std::vector<std::vector<double> > local_cost(labels_here.size(), std::vector<double>(nodes.size()));
        std::vector<std::size_t> local_labels(nodes.size());
        for(std::size_t a = 0; a < nodes.size(); ++a)
        {
          for(std::size_t m = 0; m < labels_here.size(); ++m)
            local_cost[m][a] = cost[labels_here[m]][nodes[a]];
          local_labels[a] = local_label[band_labels[nodes[a]]];
        }
        internal::restricted_alpha_expansion(local_edges, local_edge_costs, local_cost, local_labels, forbidden);
        for(std::size_t a = 0; a < nodes.size(); ++a)
          label[band[nodes[a]]] = labels_here[local_labels[a]];
      }
      for(std::size_t l : labels_here)
        local_label[l] = no_region;
    }
  }
  return internal::split_disconnected_segments(graph, label, minimum_size);
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_BOUNDARY_GRAPH_CUT_H
