// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Between stages 4 and 5 (not in the paper): a segment is split where a short cut, mostly
// along concave relations, separates it into two large parts. It completes the boundaries
// that the region growing cannot close: a leg flush with a table's rim, a temple of a pair
// of glasses at its hinge, where only one side of the junction is concave.

#ifndef CGAL_LCCH_SEGMENTATION_CONCAVE_SPLITTING_H
#define CGAL_LCCH_SEGMENTATION_CONCAVE_SPLITTING_H

#include <CGAL/LCCH_segmentation/boundary_graph_cut.h>
#include <CGAL/LCCH_segmentation/concave_convex_features.h>
#include <CGAL/LCCH_segmentation/internal/point_cloud.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/parameters.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {

/*!
  \ingroup PkgLCCHSegmentationStage5
  The parameters of the concave splitting (see `split_at_concave_cuts()`).

  An edge of the kNN graph weighs `w = exp(-(max(0, -c) / concavity_scale)^2)`, `c` its
  relation value: 1 on convex and planar relations, near 0 on concave ones. The *normalized
  cut* of a split of a segment into parts `A` and `B` is `W / vol(A) + W / vol(B)`, `W` the
  summed weight of the edges between the parts and `vol` the summed weight of the edges of a
  part: small for a short cut between large parts, smaller still where the cut runs along
  concave relations. It scales like the sampling spacing, `1 / sqrt(n)` for `n` points on a
  surface, so the threshold applies to `sqrt(n)` times the normalized cut: a measure of the
  cut's length against the parts' extent that does not depend on the density.
*/
struct Concave_split_options
{
  /// Split at all. Default true.
  bool enabled = true;
  /// In `refine_segments()`, split again, before the next round's graph cut, the segments that
  /// a round's merging made (only when `enabled`): a limb merged with a patch of the body round
  /// its root now has that concave root inside it. Default true.
  bool between_rounds = true;
  /// A cut is taken if `sqrt(n)` times its normalized cut is at most this, `n` the number of
  /// points, whatever its shape along the sweep. Default 0.6.
  double maximum_normalized_cut = 0.6;
  /// A longer cut is taken, up to this, where it runs round a clear neck (see
  /// `neck_maximum_ratio`). Default 1.2.
  double neck_maximum_normalized_cut = 1.2;
  /// A cut is a clear neck when its weight `W` is at most this share of the weights of the cuts
  /// further along the sweep on either side: on each side, the median weight of the cuts a
  /// quarter to a half of the smaller part's points away; the smaller of the two medians
  /// counts. A bent tube of uniform thickness has no neck (0.6 to 0.9), a table's legs have
  /// (about 0.2). Default 0.7.
  double neck_maximum_ratio = 0.7;
  /// A cut is also taken if `sqrt(m)` times its normalized cut is at most this, `m` the number
  /// of points of its smaller part: the cut measured against the part it cuts off instead of
  /// the whole shape. For a limb of length `L` and girth `P` cut off at its root it is about
  /// `sqrt(P / L)` whatever the size of the rest, so short limbs of a large shape are cut off,
  /// while halving a body or a bent tube is not. 0 turns the rule off. Default 0.35.
  double protrusion_maximum_normalized_cut = 0.35;
  /// The protrusion rule applies only to a cut whose smaller part holds at most this share of
  /// the segment's points: a limb is clearly smaller than what it is cut from, while a cut near
  /// the middle of a long tube halves it. 0.5 or more: no restriction. Default 0.15.
  double protrusion_maximum_part_share = 0.15;
  /// A cut is taken only if it runs round a neck: the points along it (those with a neighbor
  /// across it) have on average at least this share of convex and weak-convex relations. It
  /// keeps the floor of a cavity (a cup's bottom, bounded by a concave ring inside a concave
  /// wall) in one piece with the walls. Default 0.1.
  double minimum_convex_share = 0.1;
  /// Both parts of a cut hold at least this share of all the points. Default 0.02.
  double minimum_part_share = 0.02;
  /// Scale of the concavity in the edge weight, as in stage 5. Default 0.05.
  double concavity_scale = 0.05;
  /// Weight floor of the eigenproblem (keeps the Laplacian's diagonal away from 0). Default 0.001.
  double weight_floor = 1e-3;
  /// Inverse iterations for the Fiedler vector of a segment. Default 30.
  std::size_t iterations = 30;
};

namespace internal {

// A bound of the splitting or the merging: non-negative, and finite unless `finite` is false
// (where infinity turns a rule off), or an error naming the setting; `note` ends the rule.
inline void check_bound(double value, const char* name, const char* note, bool finite = true)
{
  if(!(value >= 0.) || (finite && !std::isfinite(value)))
    throw Invalid_input_error(std::string(name) + (finite ? " must be finite and non-negative" : " must be non-negative") +
                              note + ", got " + std::to_string(value));
}

inline void check_concave_split_options(const Concave_split_options& o)
{
  check_bound(o.maximum_normalized_cut, "splitting.maximum_normalized_cut", "");
  check_bound(o.neck_maximum_normalized_cut, "splitting.neck_maximum_normalized_cut", "");
  check_bound(o.neck_maximum_ratio, "splitting.neck_maximum_ratio", "");
  check_bound(o.protrusion_maximum_normalized_cut, "splitting.protrusion_maximum_normalized_cut", " (0: off)");
  check_bound(o.protrusion_maximum_part_share, "splitting.protrusion_maximum_part_share", " (0.5 or more: no restriction)");
  if(!(o.minimum_part_share > 0.) || !(o.minimum_part_share < 0.5))
    throw Invalid_input_error("splitting.minimum_part_share must lie in (0, 0.5), got " + std::to_string(o.minimum_part_share));
  if(!(o.minimum_convex_share >= 0.) || !(o.minimum_convex_share <= 1.))
    throw Invalid_input_error("splitting.minimum_convex_share must lie in [0, 1], got " + std::to_string(o.minimum_convex_share));
  if(!(o.concavity_scale > 0.) || !std::isfinite(o.concavity_scale))
    throw Invalid_input_error("splitting.concavity_scale must be finite and positive, got " + std::to_string(o.concavity_scale));
}

// The edge weight of the splitting and of the merging across weak cuts: the concavity weight
// lifted to at least `floor`.
inline double cut_weight(double relation, double concavity_scale, double floor)
{
  return floor + (1. - floor) * concavity_weight(relation, concavity_scale);
}

// The Fiedler vector of the generalized problem L x = lambda D x: inverse iteration on
// (L + delta D), D-orthogonal to the constant vector. `rows` holds, per node, (neighbor, weight)
// pairs of a symmetric weighted graph (L = diag(row sums) - W), `mass` the diagonal of D; `x`
// is the first iterate.
inline std::vector<double> fiedler_vector(const std::vector<std::vector<std::pair<std::size_t, double> > >& rows,
                                          const std::vector<double>& mass, std::vector<double> x,
                                          std::size_t iterations)
{
  const std::size_t m = rows.size();
  std::vector<Eigen::Triplet<double> > triplets;
  double total_mass = 0.;
  for(std::size_t a = 0; a < m; ++a)
  {
    double degree = 0.;
    for(const auto& e : rows[a])
    {
      degree += e.second;
      triplets.emplace_back(int(a), int(e.first), -e.second);
    }
    triplets.emplace_back(int(a), int(a), degree + 1e-7 * mass[a]);
    total_mass += mass[a];
  }
  const Eigen::Index size = static_cast<Eigen::Index>(m);
  Eigen::SparseMatrix<double> A(size, size);
  A.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > solver(A);
  if(solver.info() != Eigen::Success || !(total_mass > 0.))
    return x;
  const auto orthonormalize = [&](std::vector<double>& v) {
    double mean = 0.;
    for(std::size_t a = 0; a < m; ++a)
      mean += mass[a] * v[a];
    mean /= total_mass;
    double norm = 0.;
    for(std::size_t a = 0; a < m; ++a)
    {
      v[a] -= mean;
      norm += mass[a] * v[a] * v[a];
    }
    norm = std::sqrt(norm);
    if(norm > 0.)
      for(double& c : v)
        c /= norm;
  };
  orthonormalize(x);
  Eigen::VectorXd b(size);
  for(std::size_t it = 0; it < iterations; ++it)
  {
    for(std::size_t a = 0; a < m; ++a)
      b[Eigen::Index(a)] = mass[a] * x[a];
    const Eigen::VectorXd y = solver.solve(b);
    if(solver.info() != Eigen::Success || !y.allFinite())
      break;
    std::vector<double> next(y.data(), y.data() + m);
    orthonormalize(next);
    double overlap = 0.;
    for(std::size_t a = 0; a < m; ++a)
      overlap += mass[a] * next[a] * x[a];
    x.swap(next);
    if(std::abs(overlap) > 1. - 1e-8)
      break;
  }
  return x;
}

// How much lighter the cut after the first `prefix` points of a sweep is than the cuts further
// along on either side: `cut_at[prefix]` over the smaller of the median weights of the cuts a
// quarter to a half of the smaller part's points away on each side (`cut_at[p]` the weight
// between the first `p` points of the sweep and the rest). Infinite when the parts are too small
// to tell.
inline double neck_ratio(const std::vector<double>& cut_at, std::size_t prefix)
{
  const std::size_t m = cut_at.size();
  const std::size_t reach = (std::min)(prefix, m - prefix) / 2;
  if(prefix == 0 || prefix >= m || reach < 2)
    return std::numeric_limits<double>::infinity();
  const auto median = [&](std::size_t lo, std::size_t hi) {
    std::vector<double> v(cut_at.begin() + std::ptrdiff_t(lo), cut_at.begin() + std::ptrdiff_t(hi) + 1);
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const double before = median(prefix - reach, prefix - reach / 2);
  const double after = median(prefix + reach / 2, (std::min)(prefix + reach, m - 1));
  const double around = (std::min)(before, after);
  return around > 0. ? cut_at[prefix] / around : std::numeric_limits<double>::infinity();
}

} // namespace internal

/*!
  \ingroup PkgLCCHSegmentationStage5

  Splits segments along short cuts round necks, cheaper where they run along concave relations.
  For each segment (a label of `labels`; labels flagged in `frozen` are left alone), its points
  are grouped into the cells of a grid of 1.5 mean spacings (about five points each), and the
  Fiedler vector of the graph of these cells (weighted by the kNN edges between them, as
  `Concave_split_options` says) is computed by inverse iteration; the sweep over its values gives
  the cut of least normalized cut whose parts both hold at least `minimum_part_share` of the
  points. The cut is taken when `sqrt(n)` times its normalized cut is at most
  `maximum_normalized_cut`, or at most `neck_maximum_normalized_cut` where the cut is a clear
  neck along the sweep (`neck_maximum_ratio`), or when `sqrt(m)` times it is at most
  `protrusion_maximum_normalized_cut`, `m` the points of the smaller part, itself at most
  `protrusion_maximum_part_share` of the segment, and the points along it have at least
  `minimum_convex_share` convex relations; both parts are then looked at again, until no cut is
  taken. The cells only make
  the eigenproblem smaller: a union of cells has the normalized cut of its points.

  Deterministic: the segments are taken in label order, the first iterate is each segment's
  coordinate along its principal axis, ties of the sweep are broken by cell order.

  \return the labels after splitting: old labels keep their numbers, new parts get `K, K+1, ...`
  \param points the points (for the grid and the principal axis)
  \param graph the kNN graph
  \param features the stage-1 features over it
  \param labels one label per point, `0..K-1`
  \param frozen per label, true if it must not be split (may be shorter than `K`, even empty)
  \param options the parameters
*/
inline std::vector<std::size_t> split_at_concave_cuts(const std::vector<internal::Point>& points,
                                                      const Neighborhood_graph& graph,
                                                      const Concave_convex_features& features,
                                                      std::vector<std::size_t> labels,
                                                      const std::vector<char>& frozen,
                                                      const Concave_split_options& options = Concave_split_options())
{
  internal::check_concave_split_options(options);
  const std::size_t n = graph.number_of_points();
  if(!options.enabled || n == 0)
    return labels;
  std::size_t K = internal::number_of_ids(labels);
  const std::size_t minimum_part = (std::max)(std::size_t(2 * (graph.k() + 1)),
                                              std::size_t(std::ceil(options.minimum_part_share * double(n))));
  const double cell_size = 1.5 * graph.mean_spacing();
  // Edge weights, once: the relation value is symmetric, so both entries of an edge agree.
  std::vector<double> weight(graph.number_of_entries());
  for(std::size_t e = 0; e < weight.size(); ++e)
    weight[e] = internal::cut_weight(features.relation(e), options.concavity_scale, options.weight_floor);

  std::vector<std::size_t> queue(K);
  std::iota(queue.begin(), queue.end(), std::size_t(0));
  std::vector<std::size_t> node_of_point(n, std::size_t(-1)), local(n, std::size_t(-1));
  std::vector<std::size_t> mark;
  std::vector<double> accumulated;
  for(std::size_t q = 0; q < queue.size(); ++q)
  {
    const std::size_t label = queue[q];
    if(label < frozen.size() && frozen[label])
      continue;
    std::vector<std::size_t> members;
    for(std::size_t i = 0; i < n; ++i)
      if(labels[i] == label)
        members.push_back(i);
    const std::size_t m = members.size();
    if(m < 2 * minimum_part)
      continue;
    for(std::size_t a = 0; a < m; ++a)
      local[members[a]] = a;
    // The entries of point a that stay in the segment.
    const auto for_each_edge = [&](std::size_t a, const auto& f) {
      const std::size_t i = members[a];
      for(std::size_t e = graph.entry_begin(i); e < graph.entry_end(i); ++e)
      {
        const std::size_t j = graph.target(e);
        if(j != i && labels[j] == label)
          f(local[j], weight[e]);
      }
    };

    // Nodes: the cells of a grid of 1.5 mean spacings (about 5 points each); a node's mass is
    // the summed weight of its points' edges, the weight between nodes that of the edges between
    // them, so the normalized cut of a union of nodes is that of its points.
    std::vector<std::array<long, 3> > cell_of(m);
    for(std::size_t a = 0; a < m; ++a)
    {
      const internal::Point& p = points[members[a]];
      cell_of[a] = {{long(std::floor(p.x() / cell_size)), long(std::floor(p.y() / cell_size)),
                     long(std::floor(p.z() / cell_size))}};
    }
    std::vector<std::size_t> by_cell(m);
    std::iota(by_cell.begin(), by_cell.end(), std::size_t(0));
    std::stable_sort(by_cell.begin(), by_cell.end(),
                     [&](std::size_t a, std::size_t b) { return cell_of[a] < cell_of[b]; });
    std::vector<std::size_t> node_start(1, 0);
    for(std::size_t t = 0; t < m; ++t)
    {
      if(t > 0 && cell_of[by_cell[t]] != cell_of[by_cell[t - 1]])
        node_start.push_back(t);
      node_of_point[by_cell[t]] = node_start.size() - 1;
    }
    const std::size_t M = node_start.size();
    node_start.push_back(m);
    std::vector<std::vector<std::pair<std::size_t, double> > > rows(M);
    std::vector<double> mass(M, 0.);
    std::vector<Eigen::Vector3d> node_centroid(M, Eigen::Vector3d::Zero());
    mark.assign(M, std::size_t(-1));
    accumulated.assign(M, 0.);
    for(std::size_t u = 0; u < M; ++u)
    {
      std::vector<std::size_t> touched;
      for(std::size_t t = node_start[u]; t < node_start[u + 1]; ++t)
      {
        const std::size_t a = by_cell[t];
        const internal::Point& p = points[members[a]];
        node_centroid[u] += Eigen::Vector3d(p.x(), p.y(), p.z());
        for_each_edge(a, [&](std::size_t b, double w) {
          mass[u] += w;
          const std::size_t v = node_of_point[b];
          if(v == u)
            return;
          if(mark[v] != u)
          {
            mark[v] = u;
            accumulated[v] = 0.;
            touched.push_back(v);
          }
          accumulated[v] += w;
        });
      }
      rows[u].reserve(touched.size());
      for(std::size_t v : touched)
        rows[u].emplace_back(v, accumulated[v]);
    }
    // First iterate: the coordinate along the principal axis.
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for(std::size_t u = 0; u < M; ++u)
    {
      centroid += node_centroid[u];
      node_centroid[u] /= double(node_start[u + 1] - node_start[u]);
    }
    centroid /= double(m);
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for(std::size_t u = 0; u < M; ++u)
    {
      const Eigen::Vector3d d = node_centroid[u] - centroid;
      covariance += double(node_start[u + 1] - node_start[u]) * d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
    const Eigen::Vector3d axis = eigen.eigenvectors().col(2);
    std::vector<double> x(M);
    for(std::size_t u = 0; u < M; ++u)
      x[u] = (node_centroid[u] - centroid).dot(axis);
    x = internal::fiedler_vector(rows, mass, std::move(x), options.iterations);

    // Back to the points: each takes its cell's value, smoothed over the point graph (a few
    // Jacobi steps; the weights keep the jumps across concave relations), and the sweep runs over
    // the points, so cuts are not bound to the cells' staircase.
    std::vector<double> degree(m, 0.), y(m), next(m);
    for(std::size_t a = 0; a < m; ++a)
    {
      for_each_edge(a, [&](std::size_t, double w) { degree[a] += w; });
      y[a] = x[node_of_point[a]];
    }
    for(std::size_t step = 0; step < 8; ++step)
    {
      for(std::size_t a = 0; a < m; ++a)
      {
        double sum = 0.;
        for_each_edge(a, [&](std::size_t b, double w) { sum += w * y[b]; });
        next[a] = degree[a] > 0. ? 0.5 * (y[a] + sum / degree[a]) : y[a];
      }
      y.swap(next);
    }
    std::vector<std::size_t> order(m);
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return y[a] < y[b]; });
    double total_mass = 0.;
    for(double v : degree)
      total_mass += v;
    std::vector<char> side(m, 0);
    double cut = 0., mass_a = 0.;
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_prefix = 0;
    std::vector<double> cut_at(m, 0.); // cut_at[p]: W of the first p points against the rest
    for(std::size_t p = 0; p + 1 < m; ++p)
    {
      const std::size_t v = order[p];
      side[v] = 1;
      mass_a += degree[v];
      for_each_edge(v, [&](std::size_t b, double w) {
        cut += side[b] ? -w : w;
      });
      cut_at[p + 1] = cut;
      if(p + 1 < minimum_part || m - p - 1 < minimum_part)
        continue;
      const double ncut = cut / mass_a + cut / (total_mass - mass_a);
      if(ncut < best)
      {
        best = ncut;
        best_prefix = p + 1;
      }
    }
    if(best_prefix == 0)
      continue;
    const double score = best * std::sqrt(double(n));
    const double limb_score = best * std::sqrt(double((std::min)(best_prefix, m - best_prefix)));
    if(!(score <= options.maximum_normalized_cut) &&
       !(score <= options.neck_maximum_normalized_cut &&
         internal::neck_ratio(cut_at, best_prefix) <= options.neck_maximum_ratio) &&
       !(limb_score <= options.protrusion_maximum_normalized_cut &&
         double((std::min)(best_prefix, m - best_prefix)) <= options.protrusion_maximum_part_share * double(m)))
      continue;
    std::fill(side.begin(), side.end(), 0);
    for(std::size_t p = 0; p < best_prefix; ++p)
      side[order[p]] = 1;
    double convex = 0.;
    std::size_t along = 0;
    for(std::size_t a = 0; a < m; ++a)
    {
      bool across = false;
      for_each_edge(a, [&](std::size_t b, double) { across = across || side[b] != side[a]; });
      if(!across)
        continue;
      const std::size_t i = members[a];
      convex += features.share(i, Relation_class::convex) + features.share(i, Relation_class::weak_convex);
      ++along;
    }
    if(!(convex >= options.minimum_convex_share * double(along)))
      continue;
    const std::size_t fresh = K++;
    for(std::size_t a = 0; a < m; ++a)
      if(side[a])
        labels[members[a]] = fresh;
    queue.push_back(label);
    queue.push_back(fresh);
  }
  return labels;
}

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
  /// ratio below 1 holds for no pair. Default 1.2.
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
  differ by at most `like_thickness_ratio` also qualifies when `sqrt(m)` times its normalized
  cut is at least `like_minimum_part_normalized_cut`, `m` the points of the smaller segment.

  Deterministic: ties are broken by the smaller labels.

  \return the labels after merging, contiguous `0..K'-1` in order of first appearance
  \param graph the kNN graph
  \param features the stage-1 features over it
  \param labels one label per point
  \param options the parameters
  \param sdf optional: one shape diameter per point (`no_sdf_value`, or any value that is not
         finite and positive, where there is none), as `shape_diameter_function()` computes it
  \throws Invalid_input_error if `sdf` is given and its size is not the number of points
*/
inline std::vector<std::size_t> merge_across_weak_cuts(const Neighborhood_graph& graph,
                                                       const Concave_convex_features& features,
                                                       std::vector<std::size_t> labels,
                                                       const Weak_cut_merging_options& options = Weak_cut_merging_options(),
                                                       const std::vector<double>* sdf = nullptr)
{
  internal::check_weak_cut_merging_options(options);
  const std::size_t n = graph.number_of_points();
  if(sdf != nullptr && sdf->size() != n)
    throw Invalid_input_error("merge_across_weak_cuts: " + std::to_string(sdf->size()) + " shape diameters for " +
                              std::to_string(n) + " points");
  const std::size_t K = internal::number_of_ids(labels);
  if(!options.enabled || n == 0 || K < 2)
    return internal::relabel_by_first_appearance(labels, K);
  // inside[a]: weight of the entries within a (both directions); cut[a]: per neighbor b, the
  // weight of the entries from a to b.
  struct Border
  {
    std::size_t neighbor;
    double weight;
  };
  std::vector<double> inside(K, 0.);
  std::vector<std::vector<Border> > cut(K);
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t e = graph.entry_begin(i); e < graph.entry_end(i); ++e)
    {
      const std::size_t j = graph.target(e);
      if(j == i)
        continue;
      const double w = internal::cut_weight(features.relation(e), options.concavity_scale, options.weight_floor);
      const std::size_t a = labels[i], b = labels[j];
      if(a == b)
        inside[a] += w;
      else
        cut[a].push_back(Border{b, w});
    }
  // Rows sorted by neighbor with summed weights.
  const auto normalize = [](std::vector<Border>& row) {
    std::sort(row.begin(), row.end(), [](const Border& x, const Border& y) { return x.neighbor < y.neighbor; });
    std::size_t out = 0;
    for(std::size_t t = 0; t < row.size(); ++t)
    {
      if(out > 0 && row[out - 1].neighbor == row[t].neighbor)
        row[out - 1].weight += row[t].weight;
      else
        row[out++] = row[t];
    }
    row.resize(out);
  };
  for(auto& row : cut)
    normalize(row);
  // The weight of the entries between a and b. The graph is symmetric, so the two directions
  // agree up to rounding: average them.
  const auto weight_between = [&](std::size_t a, std::size_t b) {
    double between = 0.;
    for(const auto& e : cut[a])
      if(e.neighbor == b)
        between += 0.5 * e.weight;
    for(const auto& e : cut[b])
      if(e.neighbor == a)
        between += 0.5 * e.weight;
    return between;
  };
  const auto normalized_cut = [&](std::size_t a, std::size_t b) {
    const double w = weight_between(a, b);
    const double va = inside[a] + w, vb = inside[b] + w;
    return va > 0. && vb > 0. ? w / va + w / vb : 0.;
  };
  // How far a value exceeds its bound: merged while at least 1 (a bound of 0 is always
  // exceeded, an infinite one never).
  const auto exceeds = [](double value, double bound) {
    return bound > 0. ? value / bound : std::numeric_limits<double>::infinity();
  };
  // The points of each segment, and for the like-thickness rule the valid shape diameters of
  // each and their median.
  std::vector<double> size(K, 0.);
  for(std::size_t l : labels)
    size[l] += 1.;
  const bool use_sdf = sdf != nullptr && options.like_thickness_ratio >= 1. &&
                       std::isfinite(options.like_minimum_part_normalized_cut);
  std::vector<std::vector<double> > sdf_values(use_sdf ? K : 0);
  std::vector<double> sdf_median(K, 0.);
  if(use_sdf)
  {
    for(std::size_t i = 0; i < n; ++i)
      if(internal::is_shape_diameter((*sdf)[i]))
        sdf_values[labels[i]].push_back((*sdf)[i]);
    for(std::size_t a = 0; a < K; ++a)
      sdf_median[a] = internal::upper_median(sdf_values[a]);
  }
  const auto like_thickness = [&](std::size_t a, std::size_t b) {
    if(!use_sdf || !(sdf_median[a] > 0.) || !(sdf_median[b] > 0.))
      return false;
    const double high = (std::max)(sdf_median[a], sdf_median[b]), low = (std::min)(sdf_median[a], sdf_median[b]);
    return high / low <= options.like_thickness_ratio;
  };
  const double root_n = std::sqrt(double(n));
  const auto priority = [&](std::size_t a, std::size_t b) {
    const double c = normalized_cut(a, b);
    const double whole = exceeds(root_n * c, options.minimum_normalized_cut);
    if(!like_thickness(a, b))
      return whole;
    return (std::max)(whole, exceeds(std::sqrt((std::min)(size[a], size[b])) * c,
                                     options.like_minimum_part_normalized_cut));
  };
  std::vector<std::size_t> parent(K);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  std::vector<char> alive(K, 1);
  for(;;)
  {
    double best = -1.;
    std::size_t best_a = 0, best_b = 0;
    for(std::size_t a = 0; a < K; ++a)
      if(alive[a])
        for(const auto& e : cut[a])
          if(e.neighbor > a)
          {
            const double s = priority(a, e.neighbor);
            if(s > best)
            {
              best = s;
              best_a = a;
              best_b = e.neighbor;
            }
          }
    if(!(best >= 1.))
      break;
    // b into a.
    const std::size_t a = best_a, b = best_b;
    inside[a] += inside[b] + weight_between(a, b) * 2.;
    size[a] += size[b];
    if(use_sdf)
    {
      sdf_values[a].insert(sdf_values[a].end(), sdf_values[b].begin(), sdf_values[b].end());
      std::vector<double>().swap(sdf_values[b]);
      sdf_median[a] = internal::upper_median(sdf_values[a]);
    }
    std::vector<Border> row;
    for(const auto& e : cut[a])
      if(e.neighbor != b)
        row.push_back(e);
    for(const auto& e : cut[b])
      if(e.neighbor != a)
        row.push_back(e);
    normalize(row);
    cut[a] = std::move(row);
    cut[b].clear();
    alive[b] = 0;
    parent[b] = a;
    for(std::size_t c = 0; c < K; ++c)
    {
      if(!alive[c] || c == a)
        continue;
      bool touched = false;
      for(auto& e : cut[c])
        if(e.neighbor == b)
        {
          e.neighbor = a;
          touched = true;
        }
      if(touched)
        normalize(cut[c]);
    }
  }
  for(std::size_t& l : labels)
  {
    std::size_t r = l;
    while(parent[r] != r)
      r = parent[r];
    l = r;
  }
  return internal::relabel_by_first_appearance(labels, K);
}

/*!
  \ingroup PkgLCCHSegmentationStage5

  The graph cut and the merging of stage 5, in `Graph_cut_options::rounds` rounds (the first
  concave splitting, which `segment_point_set()` runs before, is not part of it). Each round is
  `boundary_graph_cut()` followed by `merge_across_weak_cuts()`. The first round's labels are
  `regions`; each later round's labels are the segments of the round before, all of them parts
  (`Region_kind::unclassified`). Those that its merging made (holding more than one label of its
  cut) are first split again by `split_at_concave_cuts()`, unless `split_options.enabled` or
  `split_options.between_rounds` is false: this cuts a limb that the merging joined to its body
  together with a patch round its root. The graph cut then places the borders again with the
  quadric proxies and the median thicknesses of the merged segments, within a band around the
  borders of the round before, and the merging sees those borders.

  \param points the positions (indexed like the graph).
  \param graph the neighborhood graph (stage 0).
  \param features the concave-convex features over `graph` (stage 1).
  \param regions the regions of the first round, with their kinds (as for `boundary_graph_cut()`).
  \param cut_options the parameters of the graph cuts, and the number of rounds.
  \param merge_options the parameters of the merging.
  \param sdf optional: one shape diameter per point (stage 4), for both.
  \param split_options the parameters of the splitting between rounds; the default splits
         (`Concave_split_options::between_rounds`), pass `between_rounds = false` for rounds of
         graph cut and merging alone.
  \pre as for `boundary_graph_cut()`.
  \throws Invalid_input_error if `cut_options.rounds` is 0, or `sdf` is given and its size is not
          the number of points.

  \return the segment of every point, ids `0..K-1`.
*/
inline std::vector<std::size_t> refine_segments(const std::vector<internal::Point>& points,
                                                const Neighborhood_graph& graph,
                                                const Concave_convex_features& features,
                                                Regions regions,
                                                const Graph_cut_options& cut_options = Graph_cut_options(),
                                                const Weak_cut_merging_options& merge_options = Weak_cut_merging_options(),
                                                const std::vector<double>* sdf = nullptr,
                                                const Concave_split_options& split_options = Concave_split_options())
{
  if(cut_options.rounds == 0)
    throw Invalid_input_error("refine_segments: Graph_cut_options::rounds must be at least 1");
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
        segment = split_at_concave_cuts(points, graph, features, std::move(segment), unmerged, split_options);
      }
      const std::size_t count = internal::number_of_ids(segment);
      regions.region_of_point = std::move(segment);
      regions.region_kind.assign(count, Region_kind::unclassified);
    }
    cut = boundary_graph_cut(points, graph, features, regions, cut_options, sdf);
    // Merging across weak cuts: the converse of the splitting, once the borders lie on the creases.
    segment = merge_across_weak_cuts(graph, features, cut, merge_options, sdf);
  }
  return segment;
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_CONCAVE_SPLITTING_H
