// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Between stages 4 and 5 (not in the paper): a segment is split where a short cut, mostly
// along concave relations, separates it into two large parts. It completes the boundaries
// that the region growing cannot close: a leg flush with a table's rim, a temple of a pair
// of glasses at its hinge, where only one side of the junction is concave.

#ifndef CGAL_LCCH_SEGMENTATION_CONCAVE_SPLITTING_H
#define CGAL_LCCH_SEGMENTATION_CONCAVE_SPLITTING_H

#include <CGAL/LCCH_segmentation/concave_convex_features.h>
#include <CGAL/LCCH_segmentation/internal/named_parameter.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/parameters.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

// Named parameters of the splitting (`segment_point_set()` reads them into `Concave_split_options`).
CGAL_LCCH_DEFINE_NAMED_PARAMETER(split_segments)
CGAL_LCCH_DEFINE_NAMED_PARAMETER(split_maximum_normalized_cut)
CGAL_LCCH_DEFINE_NAMED_PARAMETER(split_minimum_part_share)
CGAL_LCCH_DEFINE_NAMED_PARAMETER(split_minimum_convex_share)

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
  /// Split at all (the pipeline's named parameter `split_segments`).
  bool enabled = true;
  /// A cut is taken only if `sqrt(n)` times its normalized cut is at most this, `n` the number
  /// of points. Default 0.85.
  double maximum_normalized_cut = 0.85;
  /// A cut is taken only if it runs round a neck: the points along it (those with a neighbor
  /// across it) have on average at least this share of convex and weak-convex relations. It
  /// keeps the floor of a cavity (a cup's bottom, bounded by a concave ring inside a concave
  /// wall) in one piece with the walls. Default 0.15.
  double minimum_convex_share = 0.15;
  /// Both parts of a cut hold at least this share of all the points. Default 0.02.
  double minimum_part_share = 0.02;
  /// Scale of the concavity in the edge weight, as in stage 5. Default 0.05.
  double concavity_scale = 0.05;
  /// Weight floor of the eigenproblem (keeps the Laplacian's diagonal away from 0).
  double weight_floor = 1e-3;
  /// Inverse iterations for the Fiedler vector of a segment.
  std::size_t iterations = 30;
};

namespace internal {

// The Fiedler vector of the generalized problem L x = lambda D x on one segment's subgraph:
// inverse iteration on (L + delta D), D-orthogonal to the constant vector. `rows` holds, per
// local node, (neighbor, weight) pairs; `start` is the first iterate.
inline std::vector<double> fiedler_vector(const std::vector<std::vector<std::pair<std::size_t, double> > >& rows,
                                          std::vector<double> x, std::size_t iterations)
{
  const std::size_t m = rows.size();
  std::vector<double> degree(m, 0.);
  std::vector<Eigen::Triplet<double> > triplets;
  for(std::size_t a = 0; a < m; ++a)
    for(const auto& e : rows[a])
    {
      degree[a] += e.second;
      triplets.emplace_back(int(a), int(e.first), -e.second);
    }
  double mean_degree = 0.;
  for(double d : degree)
    mean_degree += d;
  mean_degree /= double(m);
  const double delta = 1e-7;
  for(std::size_t a = 0; a < m; ++a)
    triplets.emplace_back(int(a), int(a), degree[a] * (1. + delta) + 1e-12 * mean_degree);
  const Eigen::Index size = static_cast<Eigen::Index>(m);
  Eigen::SparseMatrix<double> A(size, size);
  A.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > solver(A);
  if(solver.info() != Eigen::Success)
    return x;
  double volume = 0.;
  for(double d : degree)
    volume += d;
  const auto orthonormalize = [&](std::vector<double>& v) {
    double mean = 0.;
    for(std::size_t a = 0; a < m; ++a)
      mean += degree[a] * v[a];
    mean /= volume;
    double norm = 0.;
    for(std::size_t a = 0; a < m; ++a)
    {
      v[a] -= mean;
      norm += degree[a] * v[a] * v[a];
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
      b[int(a)] = degree[a] * x[a];
    const Eigen::VectorXd y = solver.solve(b);
    if(solver.info() != Eigen::Success || !y.allFinite())
      break;
    std::vector<double> next(y.data(), y.data() + m);
    orthonormalize(next);
    double overlap = 0.;
    for(std::size_t a = 0; a < m; ++a)
      overlap += degree[a] * next[a] * x[a];
    x.swap(next);
    if(std::abs(overlap) > 1. - 1e-10)
      break;
  }
  return x;
}

} // namespace internal

/*!
  \ingroup PkgLCCHSegmentationStage5

  Splits segments along short, mostly concave cuts. For each segment (a label of `labels`;
  labels flagged in `frozen` are left alone), the Fiedler vector of its subgraph of the kNN
  graph, weighted as `Concave_split_options` says, is computed by inverse iteration; the sweep
  over its values gives the cut of least normalized cut whose parts both hold at least
  `minimum_part_share` of the points. The cut is taken when its mean weight and its normalized
  cut are below their maxima; both parts are then split again, until no cut is taken.

  Deterministic: the segments are taken in label order, the first iterate is each segment's
  coordinate along its principal axis, ties of the sweep are broken by point index.

  \return the labels after splitting: old labels keep their numbers, new parts get `K, K+1, ...`
  \param graph the kNN graph, \param features the stage-1 features over it,
  \param labels one label per point, \param frozen per label, true if it must not be split
  (may be empty), \param points the points (for the principal axis).
*/
inline std::vector<std::size_t> split_at_concave_cuts(const std::vector<internal::Point>& points,
                                                      const Neighborhood_graph& graph,
                                                      const Concave_convex_features& features,
                                                      std::vector<std::size_t> labels,
                                                      const std::vector<char>& frozen,
                                                      const Concave_split_options& options = Concave_split_options())
{
  const std::size_t n = graph.number_of_points();
  if(!options.enabled || n == 0)
    return labels;
  std::size_t K = 0;
  for(std::size_t l : labels)
    K = (std::max)(K, l + 1);
  const std::size_t minimum_part = (std::max)(std::size_t(2 * (graph.k() + 1)),
                                              std::size_t(std::ceil(options.minimum_part_share * double(n))));
  const auto edge_weight = [&](std::size_t entry) {
    const double concave = (std::max)(0., -double(features.relation(entry)));
    const double c = std::isfinite(concave) ? concave / options.concavity_scale : 0.;
    return std::exp(-c * c);
  };

  std::vector<std::size_t> queue(K);
  std::iota(queue.begin(), queue.end(), std::size_t(0));
  std::vector<std::size_t> local(n, std::size_t(-1));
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
    // Symmetric weights: each direction of an edge brings half of its weight.
    std::vector<std::vector<std::pair<std::size_t, double> > > rows(m);
    for(std::size_t a = 0; a < m; ++a)
    {
      const std::size_t i = members[a];
      for(std::size_t e = graph.entry_begin(i); e < graph.entry_end(i); ++e)
      {
        const std::size_t j = graph.target(e);
        if(j == i || labels[j] != label)
          continue;
        const double w = options.weight_floor + (1. - options.weight_floor) * edge_weight(e);
        rows[a].emplace_back(local[j], 0.5 * w);
        rows[local[j]].emplace_back(a, 0.5 * w);
      }
    }
    // Merge duplicate (neighbor) entries of a row.
    for(auto& row : rows)
    {
      std::sort(row.begin(), row.end());
      std::size_t out = 0;
      for(std::size_t t = 0; t < row.size(); ++t)
        if(out > 0 && row[out - 1].first == row[t].first)
          row[out - 1].second += row[t].second;
        else
          row[out++] = row[t];
      row.resize(out);
    }
    // First iterate: the coordinate along the principal axis.
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for(std::size_t i : members)
      centroid += Eigen::Vector3d(points[i].x(), points[i].y(), points[i].z());
    centroid /= double(m);
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for(std::size_t i : members)
    {
      const Eigen::Vector3d d = Eigen::Vector3d(points[i].x(), points[i].y(), points[i].z()) - centroid;
      covariance += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
    const Eigen::Vector3d axis = eigen.eigenvectors().col(2);
    std::vector<double> x(m);
    for(std::size_t a = 0; a < m; ++a)
      x[a] = (Eigen::Vector3d(points[members[a]].x(), points[members[a]].y(), points[members[a]].z()) - centroid).dot(axis);
    x = internal::fiedler_vector(rows, std::move(x), options.iterations);

    // Sweep.
    std::vector<std::size_t> order(m);
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
    double total_volume = 0.;
    std::vector<double> degree(m, 0.);
    for(std::size_t a = 0; a < m; ++a)
    {
      for(const auto& e : rows[a])
        degree[a] += e.second;
      total_volume += degree[a];
    }
    std::vector<char> in_a(m, 0);
    double cut = 0., volume_a = 0.;
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_prefix = 0;
    for(std::size_t p = 0; p + 1 < m; ++p)
    {
      const std::size_t v = order[p];
      in_a[v] = 1;
      volume_a += degree[v];
      for(std::size_t t = 0; t < rows[v].size(); ++t)
      {
        if(in_a[rows[v][t].first])
          cut -= rows[v][t].second;
        else
          cut += rows[v][t].second;
      }
      if(p + 1 < minimum_part || m - p - 1 < minimum_part)
        continue;
      const double volume_b = total_volume - volume_a;
      const double ncut = cut / volume_a + cut / volume_b;
      if(ncut < best)
      {
        best = ncut;
        best_prefix = p + 1;
      }
    }
    if(best_prefix == 0)
      continue;
    if(!(best * std::sqrt(double(n)) <= options.maximum_normalized_cut))
      continue;
    std::vector<char> side(m, 0);
    for(std::size_t p = 0; p < best_prefix; ++p)
      side[order[p]] = 1;
    double convex = 0.;
    std::size_t along = 0;
    for(std::size_t a = 0; a < m; ++a)
    {
      bool across = false;
      for(const auto& e : rows[a])
        across = across || side[e.first] != side[a];
      if(!across)
        continue;
      const std::size_t i = members[a];
      convex += features.share(i, Relation_class::convex) + features.share(i, Relation_class::weak_convex);
      ++along;
    }
    if(!(convex >= options.minimum_convex_share * double(along)))
      continue;
    const std::size_t fresh = K++;
    for(std::size_t p = 0; p < best_prefix; ++p)
      labels[members[order[p]]] = fresh;
    queue.push_back(label);
    queue.push_back(fresh);
  }
  return labels;
}

/// \cond SKIP_IN_MANUAL
namespace internal {

// The named parameters of the splitting over the defaults.
template <typename NamedParameters>
Concave_split_options concave_split_options(const NamedParameters& np)
{
  Concave_split_options o;
  o.enabled = CGAL_LCCH_GET_PARAMETER(np, split_segments, o.enabled);
  o.maximum_normalized_cut = CGAL_LCCH_GET_PARAMETER(np, split_maximum_normalized_cut, o.maximum_normalized_cut);
  if(!(o.maximum_normalized_cut >= 0.) || !std::isfinite(o.maximum_normalized_cut))
    throw Invalid_input_error("split_maximum_normalized_cut must be finite and non-negative, got " +
                              std::to_string(o.maximum_normalized_cut));
  o.minimum_part_share = CGAL_LCCH_GET_PARAMETER(np, split_minimum_part_share, o.minimum_part_share);
  if(!(o.minimum_part_share > 0.) || !(o.minimum_part_share < 0.5))
    throw Invalid_input_error("split_minimum_part_share must lie in (0, 0.5), got " + std::to_string(o.minimum_part_share));
  o.minimum_convex_share = CGAL_LCCH_GET_PARAMETER(np, split_minimum_convex_share, o.minimum_convex_share);
  if(!(o.minimum_convex_share >= 0.) || !(o.minimum_convex_share <= 1.))
    throw Invalid_input_error("split_minimum_convex_share must lie in [0, 1], got " + std::to_string(o.minimum_convex_share));
  return o;
}

} // namespace internal
/// \endcond

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_CONCAVE_SPLITTING_H
