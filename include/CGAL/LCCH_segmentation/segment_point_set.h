// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The whole method in one call: stages 0 to 5.

#ifndef CGAL_LCCH_SEGMENTATION_SEGMENT_POINT_SET_H
#define CGAL_LCCH_SEGMENTATION_SEGMENT_POINT_SET_H

#include <CGAL/LCCH_segmentation/boundary_graph_cut.h>
#include <CGAL/LCCH_segmentation/concave_splitting.h>
#include <CGAL/LCCH_segmentation/concave_convex_features.h>
#include <CGAL/LCCH_segmentation/estimate_normals.h>
#include <CGAL/LCCH_segmentation/internal/named_parameter.h>
#include <CGAL/LCCH_segmentation/segmentation_options.h>
#include <CGAL/LCCH_segmentation/internal/point_cloud.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/refine_segments.h>
#include <CGAL/LCCH_segmentation/sdf_merging.h>
#include <CGAL/LCCH_segmentation/semantic_clustering.h>
#include <CGAL/LCCH_segmentation/shape_diameter_function.h>
#include <CGAL/LCCH_segmentation/variational_merging.h>

#include <CGAL/Real_timer.h>
#include <CGAL/bounding_box.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/grid_simplify_point_set.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/random_simplify_point_set.h>
#include <CGAL/remove_outliers.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {

/// The default `simplification_size` of `segment_point_set()`: clouds with more distinct points
/// are simplified to this many (`Simplification_method`) before the stages run.
constexpr std::size_t default_simplification_size = 20000;

/*!
  \ingroup PkgLCCHSegmentationPipeline
  What `segment_point_set()` did, stage by stage.
*/
struct Segmentation_report
{
  /// Names of the stages, index = stage number.
  static constexpr std::array<const char*, 6> stage_names = {
    {"neighborhoods_and_normals", "features", "semantic_clustering", "variational_merging", "sdf_merging",
     "graph_cut"}};
  std::array<double, 6> seconds{};          ///< wall time of each stage
  std::array<std::size_t, 6> regions{};     ///< number of regions (segments) after each stage (0 for 0-1)
  std::size_t input_points = 0;             ///< points of the input
  std::size_t distinct_points = 0;          ///< points left after merging exact duplicates
  /// points set apart as stray after the simplification, far from the surface or beyond the reach
  /// of their neighbors (`Segmentation_options::stray_distance`);
  /// each takes the label of its nearest point that is not
  std::size_t stray_points = 0;
  std::size_t working_points = 0;           ///< points the stages ran on (after strays and simplification)
  double simplification_cell_size = 0.;     ///< cell size of the grid simplification, 0 if none or random
  double simplification_seconds = 0.;       ///< wall time of the simplification
  bool normals_estimated = false;           ///< whether normals were estimated
  /// The noise of the working points, measured before any stage uses them: the median, over
  /// every 8th point, of the RMS distance of the point and its neighbors to their least-squares
  /// plane, divided by the mean spacing (`Neighborhood_graph::mean_spacing()`). About 0.9
  /// sigma / spacing for Gaussian noise of standard deviation sigma across the surface, up to
  /// about half a spacing (beyond, the neighbors found are those nearest the plane, and it
  /// falls short); on clean samples of a smooth surface only the small curvature term.
  double noise_level = 0.;
  /// The same reading at the lower quartile of the neighborhoods instead of their median. Noise
  /// raises it with `noise_level`; relief, or the two sides of a thin part at a low density,
  /// raise `noise_level` only.
  double lower_quartile_noise_level = 0.;
  /// Whether the working points were smoothed (`Segmentation_options::smoothing_noise_level`).
  bool smoothed = false;
  /// The passes of smoothing: none unless `lower_quartile_noise_level` exceeded
  /// `Segmentation_options::smoothing_noise_level`, then each while the noise measured on the
  /// points, smoothed or not, exceeded half of it; at most 3.
  std::size_t smoothing_passes = 0;
  /// The same reading as `noise_level` on the points the stages ran on: after the last pass of
  /// smoothing, `noise_level` itself when there was none.
  double smoothed_noise_level = 0.;
  /// The neighbors of the jets the normals were estimated from, 0 when the input had normals:
  /// `Segmentation_options::number_of_normal_neighbors`, widened on a smoothed cloud.
  std::size_t normal_neighbors = 0;
  /// The concave relations a convex border of stage 4 may hold per convex one:
  /// `Sdf_merging_options::maximum_concave_per_convex`, doubled (at most 1) on a smoothed cloud;
  /// 0 when stage 4 did not run.
  double concave_per_convex = 0.;
  std::size_t number_of_segments = 0;       ///< segments of the output
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// Exact duplicates collapse onto one representative (the first in input order): every stage
// works on distinct positions, and duplicates get the label of their representative.
inline std::vector<std::size_t> representatives(const std::vector<Point>& points, std::vector<std::size_t>& kept)
{
  const std::size_t n = points.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return points[a] < points[b]; });
  std::vector<std::size_t> representative(n);
  for(std::size_t a = 0; a < n;)
  {
    std::size_t b = a;
    std::size_t first = order[a];
    while(b < n && points[order[b]] == points[order[a]])
    {
      first = (std::min)(first, order[b]);
      ++b;
    }
    for(std::size_t c = a; c < b; ++c)
      representative[order[c]] = first;
    a = b;
  }
  kept.clear();
  std::vector<std::size_t> kept_index(n, no_region);
  for(std::size_t i = 0; i < n; ++i)
    if(representative[i] == i)
    {
      kept_index[i] = kept.size();
      kept.push_back(i);
    }
  for(std::size_t i = 0; i < n; ++i)
    representative[i] = kept_index[representative[i]];
  return representative;
}

// The grid cell of a point, as CGAL::grid_simplify_point_set() computes it.
struct Grid_cell
{
  std::array<double, 3> key;
  Grid_cell(const Point& p, double epsilon)
    : key{{std::floor(p.x() / epsilon), std::floor(p.y() / epsilon), std::floor(p.z() / epsilon)}}
  {}
  bool operator==(const Grid_cell& o) const { return key == o.key; }
};
struct Grid_cell_hash
{
  std::size_t operator()(const Grid_cell& c) const
  {
    std::size_t h = 0;
    for(double v : c.key)
      h = h * 1000003u ^ std::hash<double>()(v);
    return h;
  }
};

// The number of cells of size `epsilon` that `points` occupy.
inline std::size_t occupied_cells(const std::vector<Point>& points, double epsilon)
{
  std::unordered_set<Grid_cell, Grid_cell_hash> cells;
  cells.reserve(points.size());
  for(const Point& p : points)
    cells.insert(Grid_cell(p, epsilon));
  return cells.size();
}

// Grid simplification of distinct points to at most about `size` of them with
// CGAL::grid_simplify_point_set(): the cell size is the smallest power of 2^(1/8) times the
// bounding-box diagonal whose grid leaves at most `size` occupied cells. Replaces `points` by
// the kept ones (in input order) and returns, for every former point, the index of the kept
// point of its cell; `epsilon` receives the cell size and `kept` the former index of every kept
// point.
inline std::vector<std::size_t> grid_simplify(std::vector<Point>& points, std::size_t size, double& epsilon,
                                              std::vector<std::size_t>& kept)
{
  const std::size_t n = points.size();
  const Bbox_3 box = CGAL::bbox_3(points.begin(), points.end());
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  // Cells counts fall as the cell grows: bisect the exponent e of diagonal * 2^(-e/8).
  // Counting on every 8th point first would bias the count; the full count costs a hash pass.
  int low = 0, high = 8 * 40; // 2^-40 of the diagonal: below any distinct-point spacing
  while(high - low > 1)
  {
    const int middle = (low + high) / 2;
    if(occupied_cells(points, diagonal * std::pow(2., -middle / 8.)) <= size)
      low = middle;
    else
      high = middle;
  }
  epsilon = diagonal * std::pow(2., -low / 8.);
  std::vector<std::size_t> indices(n);
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  const auto first_removed = CGAL::grid_simplify_point_set(
    indices, epsilon, CGAL::parameters::point_map(CGAL::make_property_map(points)));
  kept.assign(indices.begin(), first_removed);
  std::sort(kept.begin(), kept.end());
  std::unordered_map<Grid_cell, std::size_t, Grid_cell_hash> cell_of_kept;
  cell_of_kept.reserve(kept.size());
  for(std::size_t a = 0; a < kept.size(); ++a)
    cell_of_kept.emplace(Grid_cell(points[kept[a]], epsilon), a);
  std::vector<std::size_t> representative(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    const auto it = cell_of_kept.find(Grid_cell(points[i], epsilon));
    CGAL_assertion(it != cell_of_kept.end());
    representative[i] = it->second;
  }
  std::vector<Point> simplified(kept.size());
  for(std::size_t a = 0; a < kept.size(); ++a)
    simplified[a] = points[kept[a]];
  points.swap(simplified);
  return representative;
}

// For every point of `points`, the index in `kept` (sorted indices into `points`) of its
// nearest kept point, by a kd-tree on the kept points; a kept point is its own.
template <typename ConcurrencyTag>
std::vector<std::size_t> nearest_kept(const std::vector<Point>& points, const std::vector<std::size_t>& kept)
{
  std::vector<Point> kept_points(kept.size());
  for(std::size_t a = 0; a < kept.size(); ++a)
    kept_points[a] = points[kept[a]];
  typedef CGAL::Search_traits_3<Kernel> Traits_base;
  typedef CGAL::Search_traits_adapter<std::size_t, Indexed_map<Point>, Traits_base> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  typedef typename Search::Tree Tree;
  const Indexed_map<Point> point_map(kept_points);
  std::vector<std::size_t> ids(kept_points.size());
  std::iota(ids.begin(), ids.end(), std::size_t(0));
  Tree tree(ids.begin(), ids.end(), typename Tree::Splitter(), Traits(point_map));
  tree.build();
  std::vector<std::size_t> representative(points.size()), all(points.size());
  std::iota(all.begin(), all.end(), std::size_t(0));
  CGAL::for_each<ConcurrencyTag>(all, [&](std::size_t i) {
    Search search(tree, points[i], 1, 0., true, typename Search::Distance(point_map));
    representative[i] = search.begin()->first;
    return true;
  });
  return representative;
}

// Random simplification of distinct points to exactly `size` of them (`size < points.size()`)
// with CGAL::random_simplify_point_set(), whose shuffle draws from a default-seeded
// boost::rand48: the same subset on every run, platform and thread count. Replaces `points` by
// the kept ones (in input order) and returns, for every former point, the index of its nearest
// kept point; `kept` receives the former index of every kept point.
template <typename ConcurrencyTag>
std::vector<std::size_t> random_simplify(std::vector<Point>& points, std::size_t size, std::vector<std::size_t>& kept)
{
  const std::size_t n = points.size();
  CGAL_precondition(size > 0 && size < n);
  std::vector<std::size_t> indices(n);
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  // CGAL keeps floor(n * (100 - percentage) / 100) points: aiming at size + 1/2 makes that
  // exactly `size` whatever the rounding.
  const double percentage = 100. - 100. * (double(size) + 0.5) / double(n);
  const auto first_removed = CGAL::random_simplify_point_set(indices, percentage);
  kept.assign(indices.begin(), first_removed);
  std::sort(kept.begin(), kept.end());
  CGAL_postcondition(kept.size() == size);
  std::vector<std::size_t> representative = nearest_kept<ConcurrencyTag>(points, kept);
  std::vector<Point> simplified(kept.size());
  for(std::size_t a = 0; a < kept.size(); ++a)
    simplified[a] = points[kept[a]];
  points.swap(simplified);
  return representative;
}

// The distinct points that are not stray (`Segmentation_options::stray_distance`), in order:
// CGAL::remove_outliers() with CGAL's default cap of 10 % of the points, against `factor` times
// CGAL::compute_average_spacing() with the same k. Stray points far from the surface have their
// neighbors on several parts and would bridge them in the graph.
template <typename ConcurrencyTag>
std::vector<std::size_t> not_stray(const std::vector<Point>& points, std::size_t k, double factor)
{
  std::vector<std::size_t> indices(points.size());
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  const auto point_map = CGAL::make_property_map(points);
  const unsigned int neighbors = static_cast<unsigned int>(k);
  const double spacing =
    CGAL::compute_average_spacing<ConcurrencyTag>(indices, neighbors, CGAL::parameters::point_map(point_map));
  const auto first_stray = CGAL::remove_outliers<ConcurrencyTag>(
    indices, neighbors,
    CGAL::parameters::point_map(point_map).threshold_percent(10.).threshold_distance(factor * spacing));
  indices.erase(first_stray, indices.end());
  std::sort(indices.begin(), indices.end());
  return indices;
}

// The noise of the points of `graph` in spacings, read at the median of the local plane
// residuals (Segmentation_report::noise_level) and at their lower quartile.
struct Noise_readings
{
  double median = 0.;
  double lower_quartile = 0.;
};

// The points the stages run on: the distinct input points (duplicates collapsed), simplified
// when there are more than `simplification_size`, but the stray ones, normalized in position;
// `representative[i]` is the working point of input point `i`; `normals` is empty when the input
// has none. `graph` and `noise`, when there is a graph, are the neighborhood graph of `points`
// and its readings, which the stray test built on the points as they are left: stage 0 takes
// them instead of building them again.
struct Working_cloud
{
  std::vector<Point> points;
  std::vector<Vector> normals;
  std::vector<std::size_t> representative;
  std::optional<Point> viewpoint; // of a scan, in the points' frame
  std::optional<Neighborhood_graph> graph;
  Noise_readings noise;
  double graph_seconds = 0.; // the time `graph` and `noise` took: stage 0's, reported with it
};

inline Noise_readings measured_noise(const Neighborhood_graph& graph)
{
  const double spacing = graph.mean_spacing();
  std::vector<double> residuals = local_plane_residuals(graph.points(), graph);
  if(!(spacing > 0.) || residuals.empty())
    return {};
  const double squared_median = median(residuals);
  const auto quartile = residuals.begin() + std::ptrdiff_t(residuals.size() / 4);
  std::nth_element(residuals.begin(), quartile, residuals.end());
  return {std::sqrt(squared_median) / spacing, std::sqrt(*quartile) / spacing};
}

// The points within reach of their neighbors, in order (`knn`: the k nearest neighbors of each
// point). A point is within reach when its nearest neighbor is no farther than the median, over
// its k neighbors, of the distance from each to its own k-th nearest. A sample of a surface
// almost always is, however uneven the sampling, as its neighbors' neighborhoods cover the
// surface round it. A point beyond that reach lies off the surface, even when
// CGAL::remove_outliers() keeps it for having its k neighbors near enough (a stray point a few
// spacings off a wall, or inside a cup near its rim), and its relations to the surface would
// read as creases.
inline std::vector<std::size_t> within_reach(const std::vector<Point>& points,
                                             const std::vector<Neighborhood_graph::Index>& knn, std::size_t k)
{
  const std::size_t n = points.size();
  std::vector<double> reach(n, 0.), nearest(n, std::numeric_limits<double>::infinity());
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t a = i * k; a < (i + 1) * k; ++a)
      if(knn[a] != i)
      {
        const double d = CGAL::squared_distance(points[i], points[knn[a]]);
        reach[i] = (std::max)(reach[i], d);
        nearest[i] = (std::min)(nearest[i], d);
      }
  std::vector<std::size_t> indices;
  std::vector<double> around;
  for(std::size_t i = 0; i < n; ++i)
  {
    around.clear();
    for(std::size_t a = i * k; a < (i + 1) * k; ++a)
      if(knn[a] != i)
        around.push_back(reach[knn[a]]);
    const auto middle = around.begin() + std::ptrdiff_t(around.size() / 2);
    std::nth_element(around.begin(), middle, around.end());
    if(around.empty() || !(nearest[i] > *middle))
      indices.push_back(i);
  }
  return indices;
}

// Removes from `cloud.points` (and `kept`, the input point of each) the points not in `ok`
// (sorted indices), and makes each one's representative its nearest point in `ok`; returns how
// many were removed. Nothing is removed when k or fewer points would remain.
template <typename ConcurrencyTag>
std::size_t set_apart(Working_cloud& cloud, std::vector<std::size_t>& kept, const std::vector<std::size_t>& ok,
                      std::size_t k)
{
  if(ok.size() == cloud.points.size() || ok.size() <= k)
    return 0;
  const std::vector<std::size_t> nearest = nearest_kept<ConcurrencyTag>(cloud.points, ok);
  for(std::size_t& r : cloud.representative)
    r = nearest[r];
  std::vector<Point> points(ok.size());
  std::vector<std::size_t> kept_ok(ok.size());
  for(std::size_t a = 0; a < ok.size(); ++a)
  {
    points[a] = cloud.points[ok[a]];
    kept_ok[a] = kept[ok[a]];
  }
  const std::size_t removed = cloud.points.size() - ok.size();
  cloud.points.swap(points);
  kept.swap(kept_ok);
  return removed;
}

// Sets apart the stray points of `cloud` (Segmentation_options::stray_distance): those far from
// the surface, then those beyond the reach of their neighbors; returns how many there were.
// Nothing is removed from a cloud of k + 1 points or fewer. The reach is not tested on a cloud
// that stage 0 will smooth (its reading at the lower quartile above `smoothing_level`, see
// smooth_while_noisy()): there noise, not stray sampling, puts a point beyond reach now and then,
// and the jet projections take the stray points near the surface onto it. When the reach test
// leaves every point, its graph is the one stage 0 would build (build_neighborhood_graph() on
// points already in their frame) and goes to `cloud.graph`.
template <typename ConcurrencyTag>
std::size_t set_apart_stray_points(Working_cloud& cloud, std::vector<std::size_t>& kept, std::size_t k, double factor,
                                   const std::optional<double>& smoothing_level)
{
  if(cloud.points.size() <= k + 1)
    return 0;
  const std::size_t stray =
    set_apart<ConcurrencyTag>(cloud, kept, not_stray<ConcurrencyTag>(cloud.points, k, factor), k);
  if(cloud.points.size() <= k + 1)
    return stray;
  CGAL::Real_timer timer;
  timer.start();
  std::vector<Neighborhood_graph::Index> knn;
  std::vector<double> spacing;
  k_nearest_neighbors<ConcurrencyTag>(cloud.points, k, knn, spacing);
  Neighborhood_graph graph = symmetrize(cloud.points, knn, std::move(spacing), k);
  const Noise_readings noise = measured_noise(graph);
  const double graph_seconds = timer.time();
  std::size_t beyond = 0;
  if(!(smoothing_level && noise.lower_quartile > *smoothing_level))
    beyond = set_apart<ConcurrencyTag>(cloud, kept, within_reach(cloud.points, knn, k), k);
  if(beyond == 0 && position_frame(cloud.points).identity)
  {
    cloud.graph = std::move(graph);
    cloud.noise = noise;
    cloud.graph_seconds = graph_seconds;
  }
  return stray + beyond;
}

template <typename ConcurrencyTag>
Working_cloud working_cloud(const std::vector<Point>& all_points, const std::vector<Vector>& all_normals,
                            std::size_t k, std::size_t simplification_size, const Segmentation_options& options,
                            Segmentation_report& report)
{
  Working_cloud cloud;
  std::vector<std::size_t> kept; // kept[a]: the input point of working point a
  cloud.representative = representatives(all_points, kept);
  cloud.points.resize(kept.size());
  for(std::size_t a = 0; a < kept.size(); ++a)
    cloud.points[a] = all_points[kept[a]];
  normalize_positions(cloud.points);
  report.distinct_points = cloud.points.size();
  if(cloud.points.size() < all_points.size() && cloud.points.size() < k + 1)
    throw Invalid_input_error("the input has " + std::to_string(cloud.points.size()) +
                              " distinct points; at least " + std::to_string(k + 1) +
                              " are needed for neighborhoods of k = " + std::to_string(k) + " neighbors");
  // A point's representative becomes its nearest kept point (random) or the kept point of its
  // cell (grid).
  if(simplification_size > 0 && cloud.points.size() > simplification_size)
  {
    CGAL::Real_timer timer;
    timer.start();
    std::vector<std::size_t> kept_cells;
    const std::vector<std::size_t> cell =
      options.simplification_method == Simplification_method::grid
        ? grid_simplify(cloud.points, simplification_size, report.simplification_cell_size, kept_cells)
        : random_simplify<ConcurrencyTag>(cloud.points, simplification_size, kept_cells);
    for(std::size_t& r : cloud.representative)
      r = cell[r];
    for(std::size_t& c : kept_cells)
      c = kept[c];
    kept.swap(kept_cells);
    report.simplification_seconds = timer.time();
  }
  // After the simplification, which keeps the density the stray test is relative to, at a
  // fraction of the cost on large clouds.
  if(options.stray_distance)
    report.stray_points = set_apart_stray_points<ConcurrencyTag>(cloud, kept, k, *options.stray_distance,
                                                                 options.smoothing_noise_level);
  report.working_points = cloud.points.size();
  if(!all_normals.empty())
  {
    cloud.normals.resize(kept.size());
    for(std::size_t a = 0; a < kept.size(); ++a)
      cloud.normals[a] = all_normals[kept[a]];
  }
  return cloud;
}

// What stages 0 to 4 leave for stage 5.
struct Stages_0_to_4
{
  Neighborhood_graph graph;
  std::vector<Vector> normals;
  Concave_convex_features features;
  Regions regions;
  std::vector<double> sdf; // empty unless stage 4 ran
};

// Smooths the points of `graph` when they are noisy: it projects them onto their local jets
// (CGAL::jet_smooth_point_set() with `k_normals` neighbors) and rebuilds the graph on the
// projections when the reading at the lower quartile exceeds `level`, and again while the
// median reading exceeds half of it. Noise moves every point, so it raises the quiet quarter
// of the neighborhoods as well; relief, or both sides of a thin part in one neighborhood where
// the sampling is sparse, raises only some, and smoothing would wear such a shape away. The
// level lies above what clean samples read, so that they are left alone; half of it is what a
// clean sample typically reads, and stopping at the level itself would leave a noisy cloud
// noisier than most clean ones. A pass roughly halves the reading; the bound stops a reading
// that does not fall. Returns the number of passes; `reading` receives the median reading of
// the points left.
template <typename ConcurrencyTag>
std::size_t smooth_while_noisy(Neighborhood_graph& graph, std::size_t k, std::size_t k_normals, double level,
                               const Noise_readings& input, double& reading)
{
  reading = input.median;
  if(!(input.lower_quartile > level))
    return 0;
  const std::size_t maximum_passes = 3;
  const double clean_reading = level / 2.;
  std::size_t passes = 0;
  for(; passes < maximum_passes && reading > clean_reading; ++passes)
  {
    check_point_count(graph.points(), k_normals);
    const std::vector<Point>& before = graph.points();
    std::vector<Point> smoothed = before;
    CGAL::jet_smooth_point_set<ConcurrencyTag>(smoothed, static_cast<unsigned int>(k_normals));
    // A degenerate neighborhood (collinear neighbors) has no jet: such a point stays.
    for(std::size_t i = 0; i < smoothed.size(); ++i)
      if(!(std::isfinite(smoothed[i].x()) && std::isfinite(smoothed[i].y()) && std::isfinite(smoothed[i].z())))
        smoothed[i] = before[i];
    graph = build_neighborhood_graph<ConcurrencyTag>(std::move(smoothed), k);
    reading = measured_noise(graph).median;
  }
  return passes;
}

// The neighbors of the jets the normals are estimated from. Noise sigma tilts a plane fitted
// to k neighbors within a radius rho by about sigma / (rho sqrt(k)), that is sigma / k at a
// given density, where rho^2 grows as k: so on a cloud noisy enough to be smoothed, the
// neighbors grow in proportion to the noise measured before smoothing, from the `k_jets` of a
// cloud at the smoothing level, and the normals tilt no more than there. The smoothing itself
// keeps `k_jets`: wider jets would wear thin parts and creases away. A number the user gives
// is taken as it is, and a level of 0 (smooth any cloud) gives no reference noise to scale
// from.
inline std::size_t widened_normal_neighbors(const Segmentation_options& options, std::size_t k_jets,
                                            const Noise_readings& noise, bool smoothed, std::size_t points)
{
  if(options.number_of_normal_neighbors || !smoothed || !options.smoothing_noise_level ||
     !(*options.smoothing_noise_level > 0.) || points <= k_jets)
    return k_jets;
  const double ratio = noise.median / *options.smoothing_noise_level;
  const double widened = std::round(double(k_jets) * ratio);
  return std::size_t((std::max)(double(k_jets), (std::min)(widened, double(points - 1))));
}

// Stages 0 to min(4, last_stage) on the working cloud, whose graph, if it has one, they take.
// Throws Cancelled when the callback asks to stop.
template <typename ConcurrencyTag>
Stages_0_to_4 run_stages_0_to_4(Working_cloud& cloud, std::size_t k, const Segmentation_options& options,
                                int last_stage, const Progress& progress, Segmentation_report& report)
{
  const std::vector<Point>& pts = cloud.points;
  Stages_0_to_4 r;
  CGAL::Real_timer timer;
  const double reused_seconds = cloud.graph ? cloud.graph_seconds : 0.;
  const auto end_stage = [&](int stage, std::size_t regions, double advancement) {
    report.seconds[std::size_t(stage)] = timer.time() + (stage == 0 ? reused_seconds : 0.);
    report.regions[std::size_t(stage)] = regions;
    if(!progress.report(advancement))
      throw Cancelled();
    timer.reset();
  };
  timer.start();
  Noise_readings noise = cloud.noise;
  if(cloud.graph)
  {
    r.graph = std::move(*cloud.graph);
    cloud.graph.reset();
  }
  else
  {
    r.graph = build_neighborhood_graph<ConcurrencyTag>(pts, k, progress.window(0., 0.1));
    noise = measured_noise(r.graph);
  }
  report.noise_level = noise.median;
  report.lower_quartile_noise_level = noise.lower_quartile;
  report.smoothed_noise_level = noise.median;
  const std::size_t k_jets = number_of_normal_neighbors(options.number_of_normal_neighbors, k);
  if(options.smoothing_noise_level)
    report.smoothing_passes =
      smooth_while_noisy<ConcurrencyTag>(r.graph, k, k_jets, *options.smoothing_noise_level, noise,
                                         report.smoothed_noise_level);
  report.smoothed = report.smoothing_passes > 0;
  r.normals = cloud.normals;
  if(r.normals.empty())
  {
    const std::size_t k_normals = widened_normal_neighbors(options, k_jets, noise, report.smoothed, pts.size());
    check_point_count(pts, k_normals);
    estimate_normals<ConcurrencyTag>(r.graph, k_normals, r.normals, progress.window(0.1, 0.3), cloud.viewpoint);
    report.normals_estimated = true;
    report.normal_neighbors = k_normals;
  }
  end_stage(0, 0, 0.3);
  r.features = compute_features<ConcurrencyTag>(r.graph, r.normals, options.features);
  end_stage(1, 0, 0.35);
  r.regions = semantic_clustering(r.graph, r.features, options.clustering);
  end_stage(2, r.regions.number_of_regions(), 0.4);
  if(last_stage < 3)
    return r;
  variational_merging(r.graph, r.regions, options.variational_merging);
  end_stage(3, r.regions.number_of_regions(), 0.5);
  if(last_stage < 4)
    return r;
  shape_diameter_function<ConcurrencyTag>(r.graph, r.normals, options.sdf, r.sdf, progress.window(0.5, 0.85));
  // The noise that smoothing leaves tilts some relations of a convex crease concave.
  Sdf_merging_options sdf_merging = options.sdf_merging;
  if(report.smoothed)
    sdf_merging.maximum_concave_per_convex = (std::min)(1., 2. * sdf_merging.maximum_concave_per_convex);
  report.concave_per_convex = sdf_merging.maximum_concave_per_convex;
  LCCH_segmentation::merge_regions_by_sdf(r.graph, r.features, r.sdf, r.regions, sdf_merging);
  end_stage(4, r.regions.number_of_regions(), 0.9);
  return r;
}

// Stages 0 to `last_stage` on the working cloud: the segment of every working point. Throws
// Cancelled when the callback asks to stop.
template <typename ConcurrencyTag>
std::vector<std::size_t> run_stages(Working_cloud& cloud, std::size_t k, const Segmentation_options& options,
                                    int last_stage, const Progress& progress, Segmentation_report& report)
{
  Stages_0_to_4 r = run_stages_0_to_4<ConcurrencyTag>(cloud, k, options, last_stage, progress, report);
  if(last_stage < 5)
    return r.regions.region_of_point;
  CGAL::Real_timer timer;
  timer.start();
  // Stage 5 begins with the concave splitting of the part regions.
  LCCH_segmentation::split_at_concave_cuts(r.graph, r.features, r.regions, options.splitting);
  // Stage 4 ran, so every point has its entry in r.sdf.
  std::vector<std::size_t> segment =
    LCCH_segmentation::refine_segments(r.graph, r.features, std::move(r.regions), r.sdf, options);
  report.seconds[5] = timer.time();
  return segment;
}

// The options of `np` at its granularity, checked.
template <typename NamedParameters>
Segmentation_options segmentation_options(const NamedParameters& np)
{
  Segmentation_options options = CGAL_LCCH_GET_PARAMETER(np, segmentation_options, Segmentation_options());
  apply_granularity(options, CGAL_LCCH_GET_PARAMETER(np, granularity, 0.5));
  check_segmentation_options(options);
  return options;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationPipeline

  Segments a point set into parts with the whole method: neighborhoods and normals (stage 0),
  concave-convex features (1), semantic clustering (2), variational merging (3), shape
  diameter function and SDF remerging (4), graph-cut boundaries (5), which begins with the
  concave splitting of `split_at_concave_cuts()` and goes on with `refine_segments()`: the graph
  cut of `boundary_graph_cut()` and the merging of `merge_across_weak_cuts()`, in
  `Graph_cut_options::rounds` rounds (two by default). Every stage is also callable alone (see
  their headers).

  Every input point gets a label `0..K-1`, written to `label_map` in the order of the range;
  exact duplicates get the label of their first occurrence, stray points set apart by
  `Segmentation_options::stray_distance` that of their nearest point that is not stray, and above
  `simplification_size` distinct points every point gets the label of its kept point (its nearest
  one, or its grid cell's, see `Simplification_method`). The result is the same whatever the
  `ConcurrencyTag`.

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
          `CGAL::Parallel_if_available_tag` (the default).
  \tparam PointRange a model of `ConstRange`; the value type of its iterator is the key type of
          `point_map`, `normal_map` and `label_map`.
  \tparam LabelMap a model of `LabelMap`.
  \tparam NamedParameters a sequence of \ref PkgLCCHSegmentationNamedParameters "named parameters".

  \param points the input points.
  \param label_map receives the segment of every point; left untouched when the callback stops
         the computation or an exception is thrown. A map of a CGAL property container
         (`Point_set_3`) that holds fewer values than the input needs, or whose value type
         cannot hold the ids `0..K-1`, is an `Invalid_input_error`, raised before any value is
         written; a map over a plain array or `std::vector` cannot tell its size, so
         \pre a map without `begin()` and `end()` accepts every element of `points` as key.
  \param np named parameters among the following ones:
  \cgalNamedParamsBegin
    \cgalParamNBegin{point_map}
      \cgalParamDescription{a property map associating points to the elements of `points`}
      \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of the
                     iterator of `PointRange` and whose value type is the `Point_3` of a CGAL kernel}
      \cgalParamDefault{`CGAL::Identity_property_map`, or the point map of a `CGAL::Point_set_3`}
    \cgalParamNEnd
    \cgalParamNBegin{normal_map}
      \cgalParamDescription{a property map associating outward normals to the elements of `points`}
      \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of the
                     iterator of `PointRange` and whose value type is the `Vector_3` of a CGAL kernel}
      \cgalParamDefault{the normal map of a `CGAL::Point_set_3` if it has one; otherwise none, and
                        normals are estimated as `estimate_normals()` does}
      \cgalParamExtra{normals need not be unit; a zero normal is an error}
    \cgalParamNEnd
    \cgalParamNBegin{callback}
      \cgalParamDescription{receives the advancement in [0,1]; returning `false` stops the
                            computation cleanly: the function then returns 0}
      \cgalParamType{`std::function<bool(double)>`} \cgalParamDefault{none}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_neighbors}
      \cgalParamDescription{the number k of nearest neighbors of each point in the neighborhood graph}
      \cgalParamType{`int`, at least 3} \cgalParamDefault{16}
      \cgalParamExtra{the settings of stage 5 were chosen at 16, and its scores grow about like
                      \f$\sqrt{k}\f$ (see the manual)}
    \cgalParamNEnd
    \cgalParamNBegin{granularity}
      \cgalParamDescription{how fine the parts are: 0.5 gives `segmentation_options` as they are,
                            lower values coarser parts, higher values finer ones, by moving the
                            settings that decide how far regions merge and split together
                            (`apply_granularity()`)}
      \cgalParamType{`double` in [0, 1]} \cgalParamDefault{0.5}
    \cgalParamNEnd
    \cgalParamNBegin{segmentation_options}
      \cgalParamDescription{the settings of every stage (see `Segmentation_options`)}
      \cgalParamType{`Segmentation_options`}
      \cgalParamDefault{`Segmentation_options()`: the defaults chosen on the Princeton benchmark}
    \cgalParamNEnd
    \cgalParamNBegin{simplification_size}
      \cgalParamDescription{when the input has more distinct points than this, the stages run on a
                            simplification to this many points
                            (`Segmentation_options::simplification_method`), and every input
                            point takes the label of its kept point; 0 never simplifies}
      \cgalParamType{`int`, 0 or at least 2(k+1)}
      \cgalParamDefault{`default_simplification_size` (20000), the density the defaults were
                        chosen at}
    \cgalParamNEnd
    \cgalParamNBegin{last_stage}
      \cgalParamDescription{stop after this stage and write its regions, to look at each stage}
      \cgalParamType{`int` in 2..5} \cgalParamDefault{5: the whole method}
    \cgalParamNEnd
    \cgalParamNBegin{segmentation_report}
      \cgalParamDescription{receives the time and the number of regions of every stage}
      \cgalParamType{`Segmentation_report*`} \cgalParamDefault{`nullptr`: no report}
    \cgalParamNEnd
    \cgalParamNBegin{viewpoint}
      \cgalParamDescription{the position a scan was taken from: estimated normals point toward it
                            (per connected part of the cloud) instead of outward of a closed
                            surface; normals given with the points are taken as they are}
      \cgalParamType{a `Point_3` of any CGAL kernel, with finite coordinates}
      \cgalParamDefault{none: each part's normals point outward by the bending vote of
                        `estimate_normals()`, right for closed surfaces and for one-sided views of solids}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{unused: every stage runs in double precision on a copy of the positions
                            and normals; only the type matters (see \ref PkgLCCHSegmentationNamedParameters)}
      \cgalParamType{a model of `Kernel`}
      \cgalParamDefault{the kernel of the value type of `point_map`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \return the number of segments K, or 0 when the callback stopped the computation. The
          callback is consulted between stages and within the long loops (the kNN search, the
          jet fitting of normals, the SDF rays); calls never overlap, even in parallel, and once
          it has returned false it is not called again.
  \throws Invalid_input_error on bad input (empty range, fewer than k+1 distinct points,
          non-finite coordinates or of magnitude above 1e100, zero or non-finite normals, bad
          parameters, a label map too short or too narrow); see doc/robustness.md.
*/
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename PointRange, typename LabelMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
std::size_t segment_point_set(const PointRange& points, LabelMap label_map,
                              const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  const internal::Progress progress = internal::progress_from(np);
  const int last_stage = CGAL_LCCH_GET_PARAMETER(np, last_stage, 5);
  if(last_stage < 2 || last_stage > 5)
    throw Invalid_input_error("last_stage must be 2, 3, 4 or 5, got " + std::to_string(last_stage));
  const std::size_t k = internal::number_of_neighbors(np);
  const Segmentation_options options = internal::segmentation_options(np);
  const int simplification_size = CGAL_LCCH_GET_PARAMETER(np, simplification_size, int(default_simplification_size));
  if(simplification_size < 0 || (simplification_size > 0 && std::size_t(simplification_size) < 2 * (k + 1)))
    throw Invalid_input_error("simplification_size must be 0 (never) or at least 2(k+1) = " +
                              std::to_string(2 * (k + 1)) + ", got " + std::to_string(simplification_size));
  internal::check_output_map(points, label_map, "label map");

  std::vector<internal::Point> all_points;
  internal::copy_points(points, NP_helper::get_const_point_map(points, np), all_points);
  if(all_points.empty())
    throw Invalid_input_error("the input point set is empty");
  std::vector<internal::Vector> all_normals;
  if(internal::range_has_normals(points, internal::has_parameter<NamedParameters, CGAL::internal_np::normal_t>()))
    internal::copy_normals(points, NP_helper::get_normal_map(points, np), all_normals);
  Segmentation_report report;
  report.input_points = all_points.size();
  // The stages see the points moved into a frame of their own; so does the viewpoint.
  const std::optional<internal::Point> viewpoint = internal::viewpoint(np, internal::position_frame(all_points));
  internal::Working_cloud cloud = internal::working_cloud<ConcurrencyTag>(
    all_points, all_normals, k, std::size_t(simplification_size), options, report);
  cloud.viewpoint = viewpoint;

  std::vector<std::size_t> segment;
  try
  {
    segment = internal::run_stages<ConcurrencyTag>(cloud, k, options, last_stage, progress, report);
  }
  catch(const internal::Cancelled&)
  {
    return 0;
  }
  if(!progress.report(1.))
    return 0;
  const std::size_t K = internal::number_of_ids(segment);
  report.regions[std::size_t(last_stage)] = K;
  report.number_of_segments = K;
  typedef typename boost::property_traits<LabelMap>::value_type Label;
  internal::check_label_range<Label>(K, "label map");
  internal::write_per_point(points, label_map,
                            [&](std::size_t i) { return static_cast<Label>(segment[cloud.representative[i]]); });
  Segmentation_report* out = CGAL_LCCH_GET_PARAMETER(np, segmentation_report, static_cast<Segmentation_report*>(nullptr));
  if(out != nullptr)
    *out = report;
  return K;
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_SEGMENT_POINT_SET_H
