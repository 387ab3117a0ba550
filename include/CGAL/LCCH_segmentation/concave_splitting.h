// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 5, before the graph cut (not in the paper): a segment is split where a short cut, mostly
// along concave relations, separates it into two large parts. It completes the boundaries
// that the region growing cannot close: a leg flush with a table's rim, a temple of a pair
// of glasses at its hinge, where only one side of the junction is concave.

#ifndef CGAL_LCCH_SEGMENTATION_CONCAVE_SPLITTING_H
#define CGAL_LCCH_SEGMENTATION_CONCAVE_SPLITTING_H

#include <CGAL/LCCH_segmentation/concave_convex_features.h>
#include <CGAL/LCCH_segmentation/internal/point_cloud.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/parameters.h>
#include <CGAL/LCCH_segmentation/region_growing.h>

#include <CGAL/linear_least_squares_fitting_3.h>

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
  /// The neck rule takes only closed cuts: a cut along which a point lies on the border of the
  /// cloud (on its neighbors' least-squares plane, with all of them on one side of it there: the
  /// rim of a hole, the edge of a scan) is not a neck, since a hole beside it, not the shape,
  /// makes it light. Default true.
  bool closed_necks = true;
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
  const auto median_cut = [&](std::size_t lo, std::size_t hi) {
    return median(std::vector<double>(cut_at.begin() + std::ptrdiff_t(lo), cut_at.begin() + std::ptrdiff_t(hi) + 1));
  };
  const double before = median_cut(prefix - reach, prefix - reach / 2);
  const double after = median_cut(prefix + reach / 2, (std::min)(prefix + reach, m - 1));
  const double around = (std::min)(before, after);
  return around > 0. ? cut_at[prefix] / around : std::numeric_limits<double>::infinity();
}

} // namespace internal

namespace internal {

// One segment of the splitting: its points (`members`, in point order), their local indices
// (`local`, valid for members only) and the kNN entries that stay inside the segment.
struct Split_segment
{
  const Neighborhood_graph& graph;
  const std::vector<std::size_t>& labels;
  const std::vector<double>& weight; // per graph entry
  const std::vector<std::size_t>& members;
  const std::vector<std::size_t>& local;
  std::size_t label;

  std::size_t size() const { return members.size(); }
  // f(b, w) for every entry of local point a to local point b of the segment.
  template <typename F>
  void for_each_edge(std::size_t a, const F& f) const
  {
    const std::size_t i = members[a];
    for(std::size_t e = graph.entry_begin(i); e < graph.entry_end(i); ++e)
    {
      const std::size_t j = graph.target(e);
      if(j != i && labels[j] == label)
        f(local[j], weight[e]);
    }
  }
};

// The cells of a grid of `cell_size` over a segment (about 5 points each): the nodes of the
// eigenproblem. A node's mass is the summed weight of its points' edges, the weight between two
// nodes that of the edges between them, so the normalized cut of a union of nodes is that of
// its points.
struct Split_cells
{
  std::vector<std::size_t> node_of_point;             // per local point
  std::vector<std::vector<std::pair<std::size_t, double> > > rows;
  std::vector<double> mass;
  std::vector<Eigen::Vector3d> centroid;              // per node
  std::vector<std::size_t> count;                     // points per node
};

inline Split_cells split_cells(const std::vector<Point>& points, const Split_segment& segment, double cell_size)
{
  const std::size_t m = segment.size();
  std::vector<std::array<long, 3> > cell_of(m);
  for(std::size_t a = 0; a < m; ++a)
  {
    const Point& p = points[segment.members[a]];
    cell_of[a] = {{long(std::floor(p.x() / cell_size)), long(std::floor(p.y() / cell_size)),
                   long(std::floor(p.z() / cell_size))}};
  }
  std::vector<std::size_t> by_cell(m);
  std::iota(by_cell.begin(), by_cell.end(), std::size_t(0));
  std::stable_sort(by_cell.begin(), by_cell.end(), [&](std::size_t a, std::size_t b) { return cell_of[a] < cell_of[b]; });
  Split_cells cells;
  cells.node_of_point.assign(m, 0);
  std::vector<std::size_t> node_start(1, 0);
  for(std::size_t t = 0; t < m; ++t)
  {
    if(t > 0 && cell_of[by_cell[t]] != cell_of[by_cell[t - 1]])
      node_start.push_back(t);
    cells.node_of_point[by_cell[t]] = node_start.size() - 1;
  }
  const std::size_t M = node_start.size();
  node_start.push_back(m);
  cells.rows.resize(M);
  cells.mass.assign(M, 0.);
  cells.centroid.assign(M, Eigen::Vector3d::Zero());
  cells.count.resize(M);
  std::vector<std::size_t> mark(M, std::size_t(-1));
  std::vector<double> accumulated(M, 0.);
  for(std::size_t u = 0; u < M; ++u)
  {
    cells.count[u] = node_start[u + 1] - node_start[u];
    std::vector<std::size_t> touched;
    for(std::size_t t = node_start[u]; t < node_start[u + 1]; ++t)
    {
      const std::size_t a = by_cell[t];
      const Point& p = points[segment.members[a]];
      cells.centroid[u] += Eigen::Vector3d(p.x(), p.y(), p.z());
      segment.for_each_edge(a, [&](std::size_t b, double w) {
        cells.mass[u] += w;
        const std::size_t v = cells.node_of_point[b];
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
    cells.rows[u].reserve(touched.size());
    for(std::size_t v : touched)
      cells.rows[u].emplace_back(v, accumulated[v]);
  }
  return cells;
}

// The first iterate of the inverse iteration: the coordinate of each node along the segment's
// principal axis. Turns the node sums of `cells.centroid` into means.
inline std::vector<double> principal_axis_coordinates(Split_cells& cells, std::size_t m)
{
  const std::size_t M = cells.rows.size();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for(std::size_t u = 0; u < M; ++u)
  {
    centroid += cells.centroid[u];
    cells.centroid[u] /= double(cells.count[u]);
  }
  centroid /= double(m);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for(std::size_t u = 0; u < M; ++u)
  {
    const Eigen::Vector3d d = cells.centroid[u] - centroid;
    covariance += double(cells.count[u]) * d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  const Eigen::Vector3d axis = eigen.eigenvectors().col(2);
  std::vector<double> x(M);
  for(std::size_t u = 0; u < M; ++u)
    x[u] = (cells.centroid[u] - centroid).dot(axis);
  return x;
}

// The best cut of the sweep over the points ordered by their smoothed Fiedler value.
struct Sweep_cut
{
  std::size_t prefix = 0;                 // the first `prefix` points of `order` against the rest; 0: none
  double normalized_cut = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> order;
  std::vector<double> cut_at;             // cut_at[p]: W of the first p points against the rest
};

// Back to the points: each takes its cell's value, smoothed over the point graph (a few Jacobi
// steps; the weights keep the jumps across concave relations), and the sweep runs over the
// points, so cuts are not bound to the cells' staircase. Both parts hold at least `minimum_part`
// points.
inline Sweep_cut sweep_cut(const Split_segment& segment, const Split_cells& cells, const std::vector<double>& x,
                           std::size_t minimum_part)
{
  const std::size_t m = segment.size();
  std::vector<double> degree(m, 0.), y(m), next(m);
  for(std::size_t a = 0; a < m; ++a)
  {
    segment.for_each_edge(a, [&](std::size_t, double w) { degree[a] += w; });
    y[a] = x[cells.node_of_point[a]];
  }
  for(std::size_t step = 0; step < 8; ++step)
  {
    for(std::size_t a = 0; a < m; ++a)
    {
      double sum = 0.;
      segment.for_each_edge(a, [&](std::size_t b, double w) { sum += w * y[b]; });
      next[a] = degree[a] > 0. ? 0.5 * (y[a] + sum / degree[a]) : y[a];
    }
    y.swap(next);
  }
  Sweep_cut best;
  best.order.resize(m);
  std::iota(best.order.begin(), best.order.end(), std::size_t(0));
  std::stable_sort(best.order.begin(), best.order.end(), [&](std::size_t a, std::size_t b) { return y[a] < y[b]; });
  double total_mass = 0.;
  for(double v : degree)
    total_mass += v;
  std::vector<char> side(m, 0);
  double cut = 0., mass_a = 0.;
  best.cut_at.assign(m, 0.);
  for(std::size_t p = 0; p + 1 < m; ++p)
  {
    const std::size_t v = best.order[p];
    side[v] = 1;
    mass_a += degree[v];
    segment.for_each_edge(v, [&](std::size_t b, double w) { cut += side[b] ? -w : w; });
    best.cut_at[p + 1] = cut;
    if(p + 1 < minimum_part || m - p - 1 < minimum_part)
      continue;
    const double ncut = cut / mass_a + cut / (total_mass - mass_a);
    if(ncut < best.normalized_cut)
    {
      best.normalized_cut = ncut;
      best.prefix = p + 1;
    }
  }
  return best;
}

enum class Cut_bound { none, short_cut, neck };

// Which of the splitting's bounds takes the cut: short against the whole shape of `n` points, or
// short against the limb it cuts off (`short_cut`), or a clear neck (`neck`), or none.
inline Cut_bound cut_bound(const Sweep_cut& cut, std::size_t n, const Concave_split_options& options)
{
  const std::size_t m = cut.order.size();
  const std::size_t smaller = (std::min)(cut.prefix, m - cut.prefix);
  const double score = cut.normalized_cut * std::sqrt(double(n));
  const double limb_score = cut.normalized_cut * std::sqrt(double(smaller));
  if(score <= options.maximum_normalized_cut ||
     (limb_score <= options.protrusion_maximum_normalized_cut &&
      double(smaller) <= options.protrusion_maximum_part_share * double(m)))
    return Cut_bound::short_cut;
  if(score <= options.neck_maximum_normalized_cut && neck_ratio(cut.cut_at, cut.prefix) <= options.neck_maximum_ratio)
    return Cut_bound::neck;
  return Cut_bound::none;
}

// Whether local point `a` lies along the cut given by `side` (1 on one side, 0 on the other):
// it has a neighbor in the segment across it.
inline bool is_along_cut(const Split_segment& segment, const std::vector<char>& side, std::size_t a)
{
  bool across = false;
  segment.for_each_edge(a, [&](std::size_t b, double) { across = across || side[b] != side[a]; });
  return across;
}

// Whether point `i` lies on the border of the cloud: it lies on the least-squares plane of its
// neighbors (CGAL's linear_least_squares_fitting_3), within three times their RMS distance to it,
// and they leave an angular gap of more than a half-turn round it on that plane, so they all lie
// on one side of it. A point floating off the surface (a stray point near it) is no border.
inline bool is_border_point(const Neighborhood_graph& graph, std::size_t i)
{
  const std::vector<Point>& points = graph.points();
  std::vector<Point> around;
  for(std::size_t e = graph.entry_begin(i); e < graph.entry_end(i); ++e)
    if(points[graph.target(e)] != points[i])
      around.push_back(points[graph.target(e)]);
  if(around.size() < 3)
    return true;
  Kernel::Plane_3 plane;
  CGAL::linear_least_squares_fitting_3(around.begin(), around.end(), plane, CGAL::Dimension_tag<0>());
  const Vector u = plane.base1(), v = plane.base2(), w = plane.orthogonal_vector();
  const double lu = std::sqrt(u.squared_length()), lv = std::sqrt(v.squared_length()), lw = std::sqrt(w.squared_length());
  if(!(lu > 0.) || !(lv > 0.) || !(lw > 0.))
    return false;
  const auto height = [&](const Point& q) { return ((q - plane.point()) * w) / lw; };
  double spread = 0., radius = 0.;
  for(const Point& q : around)
  {
    spread += CGAL::square(height(q));
    radius = (std::max)(radius, CGAL::squared_distance(q, points[i]));
  }
  spread = std::sqrt(spread / double(around.size()));
  // The floor, a millionth of the neighborhood's radius, only absorbs rounding on a plane.
  if(std::abs(height(points[i])) > 3. * (std::max)(spread, 1e-6 * std::sqrt(radius)))
    return false;
  std::vector<double> angle;
  for(const Point& q : around)
    angle.push_back(std::atan2(((q - points[i]) * v) / lv, ((q - points[i]) * u) / lu));
  std::sort(angle.begin(), angle.end());
  double gap = angle.front() + 2. * CGAL_PI - angle.back();
  for(std::size_t a = 1; a < angle.size(); ++a)
    gap = (std::max)(gap, angle[a] - angle[a - 1]);
  return gap > CGAL_PI;
}

// Whether a point along the cut (with a neighbor across it, `side` as cut_runs_round_a_neck()
// sets it) lies on the border of the cloud.
inline bool cut_reaches_border(const Split_segment& segment, const std::vector<char>& side)
{
  for(std::size_t a = 0; a < segment.size(); ++a)
    if(is_along_cut(segment, side, a) && is_border_point(segment.graph, segment.members[a]))
      return true;
  return false;
}

// The side of every local point (1: among the first `prefix` of the sweep), and whether the
// points along the cut (those with a neighbor across it) have on average at least
// `minimum_convex_share` convex and weak-convex relations: the cut runs round a neck, not
// round the floor of a cavity.
inline bool cut_runs_round_a_neck(const Split_segment& segment, const Concave_convex_features& features,
                                  const Sweep_cut& cut, double minimum_convex_share, std::vector<char>& side)
{
  const std::size_t m = segment.size();
  side.assign(m, 0);
  for(std::size_t p = 0; p < cut.prefix; ++p)
    side[cut.order[p]] = 1;
  double convex = 0.;
  std::size_t along = 0;
  for(std::size_t a = 0; a < m; ++a)
  {
    if(!is_along_cut(segment, side, a))
      continue;
    const std::size_t i = segment.members[a];
    convex += features.share(i, Relation_class::convex) + features.share(i, Relation_class::weak_convex);
    ++along;
  }
  return convex >= minimum_convex_share * double(along);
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
  `minimum_convex_share` convex relations; a cut the neck rule alone takes must also be closed
  (`closed_necks`: no point along it lies on the border of the cloud). Both parts are then looked
  at again, until no cut is taken. The cells only make
  the eigenproblem smaller: a union of cells has the normalized cut of its points.

  Deterministic: the segments are taken in label order, the first iterate is each segment's
  coordinate along its principal axis, ties of the sweep are broken by cell order.

  \return the labels after splitting: old labels keep their numbers, new parts get `K, K+1, ...`
  \param graph the kNN graph, with the positions (for the grid and the principal axis)
  \param features the stage-1 features over it
  \param labels one label per point, `0..K-1`
  \param frozen per label, true if it must not be split (may be shorter than `K`, even empty)
  \param options the parameters
*/
inline std::vector<std::size_t> split_at_concave_cuts(const Neighborhood_graph& graph,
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
  std::vector<std::size_t> local(n, std::size_t(-1));
  std::vector<char> side;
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
    const internal::Split_segment segment{graph, labels, weight, members, local, label};
    internal::Split_cells cells = internal::split_cells(graph.points(), segment, cell_size);
    const std::vector<double> x =
      internal::fiedler_vector(cells.rows, cells.mass, internal::principal_axis_coordinates(cells, m), options.iterations);
    const internal::Sweep_cut cut = internal::sweep_cut(segment, cells, x, minimum_part);
    const internal::Cut_bound bound =
      cut.prefix == 0 ? internal::Cut_bound::none : internal::cut_bound(cut, n, options);
    if(bound == internal::Cut_bound::none ||
       !internal::cut_runs_round_a_neck(segment, features, cut, options.minimum_convex_share, side) ||
       (bound == internal::Cut_bound::neck && options.closed_necks && internal::cut_reaches_border(segment, side)))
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

  The same on the regions of stages 2 to 4, as `segment_point_set()` begins stage 5: the part
  regions are split, the boundary regions are not, and each new region has the kind of the
  region it was cut from.

  \param graph the kNN graph, with the positions
  \param features the stage-1 features over it
  \param regions the regions, split in place
  \param options the parameters
*/
inline void split_at_concave_cuts(const Neighborhood_graph& graph, const Concave_convex_features& features,
                                  Regions& regions, const Concave_split_options& options = Concave_split_options())
{
  std::vector<char> frozen(regions.number_of_regions());
  for(std::size_t r = 0; r < frozen.size(); ++r)
    frozen[r] = regions.region_kind[r] == Region_kind::boundary;
  std::vector<std::size_t> split = split_at_concave_cuts(graph, features, regions.region_of_point, frozen, options);
  regions.region_kind.resize((std::max)(regions.number_of_regions(), internal::number_of_ids(split)),
                             Region_kind::unclassified);
  for(std::size_t i = 0; i < split.size(); ++i)
    regions.region_kind[split[i]] = regions.region_kind[regions.region_of_point[i]];
  regions.region_of_point.swap(split);
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_CONCAVE_SPLITTING_H
