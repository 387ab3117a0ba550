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
#include <CGAL/LCCH_segmentation/internal/point_cloud.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/sdf_merging.h>
#include <CGAL/LCCH_segmentation/semantic_clustering.h>
#include <CGAL/LCCH_segmentation/shape_diameter_function.h>
#include <CGAL/LCCH_segmentation/variational_merging.h>

#include <CGAL/Real_timer.h>
#include <CGAL/bounding_box.h>
#include <CGAL/grid_simplify_point_set.h>
#include <CGAL/random_simplify_point_set.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cmath>
#include <functional>
#include <numeric>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

CGAL_LCCH_DEFINE_NAMED_PARAMETER(last_stage)
CGAL_LCCH_DEFINE_NAMED_PARAMETER(segmentation_report)
CGAL_LCCH_DEFINE_NAMED_PARAMETER(simplification_size)
CGAL_LCCH_DEFINE_NAMED_PARAMETER(simplification_method)

namespace CGAL {
namespace LCCH_segmentation {

/// The default `sdf_sample_stride` of `segment_point_set()` (the SDF function's own default is 1).
constexpr std::size_t pipeline_sdf_sample_stride = 4;

/// The default `sdf_number_of_rays` of `segment_point_set()` (the SDF function's own default is 30).
constexpr std::size_t pipeline_sdf_number_of_rays = 10;

/// The default `simplification_size` of `segment_point_set()`: clouds with more distinct points
/// are simplified to this many (`Simplification_method`) before the stages run.
constexpr std::size_t default_simplification_size = 20000;

/*!
  \ingroup PkgLCCHSegmentationPipeline
  How `segment_point_set()` reduces a cloud of more than `simplification_size` distinct points.
*/
enum class Simplification_method
{
  /// Exactly `simplification_size` of the points, a fixed pseudo-random subset
  /// (`CGAL::random_simplify_point_set()`): a random subsample keeps the sampling's statistics,
  /// so an area-uniform cloud stays area-uniform, like the clouds the defaults were tuned on.
  /// Every other point takes the label of its nearest kept point.
  random,
  /// `CGAL::grid_simplify_point_set()` with the smallest cell size of the form diagonal times
  /// \f$2^{-j/8}\f$ that leaves at most `simplification_size` occupied cells: it evens out the
  /// density, but the number of cells a surface occupies per unit area depends on its
  /// orientation to the grid (up to \f$\sqrt 3\f$ times more for a diagonal plane). Every point
  /// takes the label of the point kept in its cell.
  grid
};

/// \cond SKIP_IN_MANUAL
namespace internal {
inline const std::array<std::pair<Simplification_method, const char*>, 2>& simplification_method_names()
{
  static const std::array<std::pair<Simplification_method, const char*>, 2> names = {
      {{Simplification_method::random, "random"}, {Simplification_method::grid, "grid"}}};
  return names;
}
} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationPipeline
  The name of `method`: the enumerator's name, `"random"` or `"grid"`.

  \throws std::invalid_argument if `method` is not one of the enumerators
*/
inline std::string to_string(Simplification_method method)
{
  return internal::enum_to_name(internal::simplification_method_names(), method, "Simplification_method");
}

/*!
  \ingroup PkgLCCHSegmentationPipeline
  The method named `name`, the inverse of `to_string()`; for command lines and configuration
  files.

  \throws std::invalid_argument if `name` names no method; the message quotes `name` and lists
          the valid names
*/
inline Simplification_method simplification_method_from_string(const std::string& name)
{
  return internal::enum_from_name(internal::simplification_method_names(), name, "simplification method");
}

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
  std::size_t working_points = 0;           ///< points the stages ran on (after simplification)
  double simplification_cell_size = 0.;     ///< cell size of the grid simplification, 0 if none or random
  double simplification_seconds = 0.;       ///< wall time of the simplification
  bool normals_estimated = false;           ///< whether normals were estimated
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

// Random simplification of distinct points to exactly `size` of them (`size < points.size()`)
// with CGAL::random_simplify_point_set(), whose shuffle draws from a default-seeded
// boost::rand48: the same subset on every run, platform and thread count. Replaces `points` by
// the kept ones (in input order) and returns, for every former point, the index of its nearest
// kept point (kd-tree); `kept` receives the former index of every kept point.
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
  std::vector<Point> simplified(kept.size());
  for(std::size_t a = 0; a < kept.size(); ++a)
    simplified[a] = points[kept[a]];

  typedef CGAL::Search_traits_3<Kernel> Traits_base;
  typedef CGAL::Search_traits_adapter<std::size_t, Indexed_map<Point>, Traits_base> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  typedef typename Search::Tree Tree;
  const Indexed_map<Point> point_map(simplified);
  std::vector<std::size_t> ids(simplified.size());
  std::iota(ids.begin(), ids.end(), std::size_t(0));
  Tree tree(ids.begin(), ids.end(), typename Tree::Splitter(), Traits(point_map));
  tree.build();
  std::vector<std::size_t> representative(n), all(n);
  std::iota(all.begin(), all.end(), std::size_t(0));
  CGAL::for_each<ConcurrencyTag>(all, [&](std::size_t i) {
    Search search(tree, points[i], 1, 0., true, typename Search::Distance(point_map));
    representative[i] = search.begin()->first;
    return true;
  });
  points.swap(simplified);
  return representative;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationPipeline

  Segments a point set into parts with the whole method: neighborhoods and normals (stage 0),
  concave-convex features (1), semantic clustering (2), variational merging (3), shape
  diameter function and SDF remerging (4), graph-cut boundaries (5), which begins with the
  concave splitting of `split_at_concave_cuts()` and goes on with `refine_segments()`: the graph
  cut of `boundary_graph_cut()` and the merging of `merge_across_weak_cuts()`, in two rounds by
  default (`graph_cut_rounds`), the segments each merging but the last made split again before
  the next round (`split_between_rounds`).
  Every stage is also
  callable alone (see their headers).

  Every input point gets a label `0..K-1`, written to `label_map` in the order of the range;
  exact duplicates get the label of their first occurrence, and above `simplification_size`
  distinct points every point gets the label of its kept point (its nearest one, or its grid cell's,
  see `Simplification_method`). The result is the same whatever the
  `ConcurrencyTag`.

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
          `CGAL::Parallel_if_available_tag` (the default).
  \tparam PointRange a model of `ConstRange` whose value type is the key type of the maps.
  \tparam LabelMap a model of `WritablePropertyMap` with the range's value type as key and an
          integer type as value.
  \tparam NamedParameters a sequence of named parameters.

  \param points the input points.
  \param label_map receives the segment of every point; left untouched when the callback stops
         the computation or an exception is thrown. A map of a CGAL property container
         (`Point_set_3`) that holds fewer values than the input needs, or whose value type
         cannot hold the ids `0..K-1`, is an `Invalid_input_error`, raised before any value is
         written; a map over a plain array or `std::vector` cannot tell its size, so
         \pre a map without `begin()` and `end()` accepts every element of `points` as key.
  \param np named parameters among the following ones, and those of every stage, with the
         same meaning and defaults as where they are documented: stage 0 `number_of_neighbors`,
         `number_of_normal_neighbors` (`build_neighborhood_graph()`, `estimate_normals()`);
         stage 1 `planar_threshold`, `convex_threshold`, `concave_threshold`,
         `relation_normalization`, `reference_number_of_points`
         (`compute_concave_convex_features()`); stage 2 `saddle_concave_share`,
         `saddle_planar_share`, `minimum_boundary_size`, `planar_share`, `maximum_planar_angle`,
         `convex_share`, `maximum_growth_concave_share`, `weak_concave_share`,
         `minimum_region_size` (`semantic_clustering()`); stage 3 `merging_quantile`,
         `merging_error_floor`, `merging_error_ceiling`, `merging_noise_factor`,
         `merging_threshold`, `merging_pair_cost` (`variational_merging()`); stage 4 the `sdf_*`
         parameters of `compute_shape_diameter_function()` and of `Sdf_merging_options`
         (`sdf_number_of_bins` 20, `sdf_histogram_normalization` global, `sdf_range_quantile`
         0.01, `sdf_merging_threshold` 0.14, `sdf_maximum_concave_border_share` 0.5,
         `sdf_minimum_convex_border_share` 0.3, `sdf_minimum_neck` 3,
         `sdf_maximum_convex_thickness_ratio` 1.5, `sdf_minimum_relative_range` 1); stage 5 `graph_cut_band_rings`,
         `graph_cut_smoothness`, `graph_cut_concavity_scale`, `graph_cut_data_cap`,
         `minimum_segment_size`, `graph_cut_sdf_weight`, `graph_cut_sdf_ratio` and
         `graph_cut_rounds` (2: a graph cut and a merging, then a splitting of the merged segments,
         a graph cut and a merging; `refine_segments()`), the fields of `Graph_cut_options` (`boundary_graph_cut()`,
         given the shape diameters of stage 4),
         preceded by the concave splitting's `split_segments`, `split_between_rounds`,
         `split_maximum_normalized_cut`,
         `split_neck_maximum_normalized_cut`, `split_neck_maximum_ratio`,
         `split_protrusion_maximum_normalized_cut`, `split_protrusion_maximum_part_share`,
         `split_protrusion_maximum_root_weight`,
         `split_minimum_part_share` and `split_minimum_convex_share` (`split_at_concave_cuts()`)
         and followed by the merging's `merge_segments`, `merge_minimum_normalized_cut`,
         `merge_minimum_part_normalized_cut`, `merge_maximum_sdf_ratio`, `merge_relaxed_minimum_segments`,
         `merge_relaxed_minimum_normalized_cut`, `merge_like_thickness_ratio`,
         `merge_like_minimum_part_normalized_cut` and `merge_like_minimum_border_weight` (`merge_across_weak_cuts()`,
         given the shape diameters of stage 4).
  \cgalNamedParamsBegin
    \cgalParamNBegin{point_map}
      \cgalParamDescription{a property map associating points to the elements of `points`}
      \cgalParamType{a model of `ReadablePropertyMap` whose value type is a `Point_3`}
      \cgalParamDefault{`CGAL::Identity_property_map`, or the point map of a `CGAL::Point_set_3`}
    \cgalParamNEnd
    \cgalParamNBegin{normal_map}
      \cgalParamDescription{a property map associating outward normals to the elements of `points`}
      \cgalParamType{a model of `ReadablePropertyMap` whose value type is a `Vector_3`}
      \cgalParamDefault{the normal map of a `CGAL::Point_set_3` if it has one; otherwise none, and
                        normals are estimated as `estimate_normals()` does}
      \cgalParamExtra{normals need not be unit; a zero normal is an error}
    \cgalParamNEnd
    \cgalParamNBegin{callback}
      \cgalParamDescription{receives the advancement in [0,1]; returning `false` stops the
                            computation cleanly: the function then returns 0}
      \cgalParamType{`std::function<bool(double)>`} \cgalParamDefault{none}
    \cgalParamNEnd
    \cgalParamNBegin{last_stage}
      \cgalParamDescription{stop after this stage and write its regions, to look at each stage}
      \cgalParamType{`int` in 2..5} \cgalParamDefault{5: the whole method}
    \cgalParamNEnd
    \cgalParamNBegin{segmentation_report}
      \cgalParamDescription{receives the time and the number of regions of every stage}
      \cgalParamType{`Segmentation_report*`} \cgalParamDefault{`nullptr`: no report}
    \cgalParamNEnd
    \cgalParamNBegin{sdf_sample_stride}
      \cgalParamDescription{rays of stage 4 are shot from every s-th distinct point only}
      \cgalParamType{`int`, at least 1}
      \cgalParamDefault{`pipeline_sdf_sample_stride` (4): stage 4 needs region histograms only,
                        not every point's value (the function `compute_shape_diameter_function()`
                        alone defaults to 1)}
    \cgalParamNEnd
    \cgalParamNBegin{sdf_number_of_rays}
      \cgalParamDescription{rays per point in stage 4}
      \cgalParamType{`int`, at least 1}
      \cgalParamDefault{`pipeline_sdf_number_of_rays` (10): the region histograms average many
                        points, so fewer rays per point lose nothing measurable (the function
                        `compute_shape_diameter_function()` alone defaults to 30)}
    \cgalParamNEnd
    \cgalParamNBegin{simplification_size}
      \cgalParamDescription{when the input has more distinct points than this, the stages run on a
                            simplification to this many points (`simplification_method`), and
                            every input point takes the label of its kept point; 0 never
                            simplifies}
      \cgalParamType{`int`, 0 or at least 2(k+1)}
      \cgalParamDefault{`default_simplification_size` (20000), the density the defaults were
                        tuned at on the Princeton benchmark}
    \cgalParamNEnd
    \cgalParamNBegin{simplification_method}
      \cgalParamDescription{how the simplification picks its points: a fixed pseudo-random subset of
                            exactly `simplification_size` points, each other point labelled like
                            its nearest kept point, or `CGAL::grid_simplify_point_set()` with at
                            most that many occupied cells, each point labelled like its cell
                            (see `Simplification_method`)}
      \cgalParamType{`Simplification_method`}
      \cgalParamDefault{`Simplification_method::random`: exactly the size, five times faster than
                        the grid at a million points, and as good on Princeton clouds of 40,000
                        points (1-RI 0.110 against 0.113 over three seeds, within noise)}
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
  Segmentation_report report;
  const int last_stage = CGAL_LCCH_GET_PARAMETER(np, last_stage, 5);
  if(last_stage < 2 || last_stage > 5)
    throw Invalid_input_error("last_stage must be 2, 3, 4 or 5, got " + std::to_string(last_stage));
  const std::size_t k = internal::number_of_neighbors(np);
  internal::check_output_map(points, label_map, "label map");

  // Input.
  std::vector<internal::Point> all_points;
  internal::copy_points(points, NP_helper::get_const_point_map(points, np), all_points);
  report.input_points = all_points.size();
  if(all_points.empty())
    throw Invalid_input_error("the input point set is empty");
  std::vector<internal::Vector> all_normals;
  const bool has_normals =
    internal::range_has_normals(points, internal::has_parameter<NamedParameters, CGAL::internal_np::normal_t>());
  if(has_normals)
    internal::copy_normals(points, NP_helper::get_normal_map(points, np), all_normals);

  const int simplification_size = CGAL_LCCH_GET_PARAMETER(np, simplification_size, int(default_simplification_size));
  if(simplification_size < 0 || (simplification_size > 0 && std::size_t(simplification_size) < 2 * (k + 1)))
    throw Invalid_input_error("simplification_size must be 0 (never) or at least 2(k+1) = " +
                              std::to_string(2 * (k + 1)) + ", got " + std::to_string(simplification_size));
  const Simplification_method simplification_method =
    CGAL_LCCH_GET_PARAMETER(np, simplification_method, Simplification_method::random);
  if(simplification_method != Simplification_method::random && simplification_method != Simplification_method::grid)
    throw Invalid_input_error("simplification_method must be Simplification_method::random or grid, got " +
                              std::to_string(int(simplification_method)));

  std::vector<std::size_t> kept;
  std::vector<std::size_t> representative = internal::representatives(all_points, kept);
  std::vector<internal::Point> pts(kept.size());
  for(std::size_t a = 0; a < kept.size(); ++a)
    pts[a] = all_points[kept[a]];
  internal::normalize_positions(pts);
  report.distinct_points = pts.size();
  if(pts.size() < all_points.size() && pts.size() < k + 1)
    throw Invalid_input_error("the input has " + std::to_string(pts.size()) +
                              " distinct points; at least " + std::to_string(k + 1) +
                              " are needed for neighborhoods of k = " + std::to_string(k) + " neighbors");
  // Simplification: a point's representative is its nearest kept point (random) or the kept
  // point of its cell (grid).
  if(simplification_size > 0 && pts.size() > std::size_t(simplification_size))
  {
    CGAL::Real_timer timer;
    timer.start();
    std::vector<std::size_t> kept_cells;
    const std::vector<std::size_t> cell =
      simplification_method == Simplification_method::grid
        ? internal::grid_simplify(pts, std::size_t(simplification_size), report.simplification_cell_size, kept_cells)
        : internal::random_simplify<ConcurrencyTag>(pts, std::size_t(simplification_size), kept_cells);
    for(std::size_t& r : representative)
      r = cell[r];
    // kept[] maps a working point to an input point (for its normal).
    for(std::size_t& c : kept_cells)
      c = kept[c];
    kept.swap(kept_cells);
    report.simplification_seconds = timer.time();
  }
  report.working_points = pts.size();

  std::vector<std::size_t> segment;
  try
  {
    CGAL::Real_timer timer;
    // Stage 0.
    timer.start();
    const Neighborhood_graph graph =
      internal::build_neighborhood_graph<ConcurrencyTag>(pts, k, progress.window(0., 0.1));
    std::vector<internal::Vector> normals;
    if(has_normals)
    {
      normals.resize(pts.size());
      for(std::size_t a = 0; a < kept.size(); ++a)
        normals[a] = all_normals[kept[a]];
    }
    else
    {
      const std::size_t k_normals = internal::number_of_normal_neighbors(np);
      internal::check_point_count(pts, k_normals);
      internal::estimate_normals<ConcurrencyTag>(pts, graph, k_normals, normals, progress.window(0.1, 0.3));
      report.normals_estimated = true;
    }
    report.seconds[0] = timer.time();
    if(!progress.report(0.3))
      throw internal::Cancelled();

    // Stage 1.
    timer.reset();
    const Concave_convex_features features = internal::compute_features<ConcurrencyTag>(
      pts, normals, graph, internal::relation_thresholds(np), internal::relation_normalization(np),
      internal::reference_number_of_points(np));
    report.seconds[1] = timer.time();
    if(!progress.report(0.35))
      throw internal::Cancelled();

    // Stage 2.
    timer.reset();
    Regions regions = semantic_clustering(graph, features, internal::semantic_clustering_options(np), &normals);
    report.seconds[2] = timer.time();
    report.regions[2] = regions.number_of_regions();
    if(!progress.report(0.4))
      throw internal::Cancelled();

    // Stage 3.
    if(last_stage >= 3)
    {
      timer.reset();
      variational_merging(pts, graph, regions, internal::variational_merging_options(np));
      report.seconds[3] = timer.time();
      report.regions[3] = regions.number_of_regions();
      if(!progress.report(0.5))
        throw internal::Cancelled();
    }

    // Stage 4.
    std::vector<double> sdf;
    if(last_stage >= 4)
    {
      timer.reset();
      // The remerging needs region histograms, not every point's SDF: by default rays are shot
      // from every 4th point (on 16 Princeton models at 20,000 points, 1-RI 0.3416 -> 0.3418
      // and stage 4 from 7.7 s to 1.2 s per model); sdf_sample_stride overrides it.
      Sdf_options sdf_defaults;
      sdf_defaults.sample_stride = pipeline_sdf_sample_stride;
      // and 10 rays instead of 30 (23 models: 1-RI 0.3516 -> 0.3514, stage 4 about 2.3 times faster).
      sdf_defaults.number_of_rays = pipeline_sdf_number_of_rays;
      internal::shape_diameter_function<ConcurrencyTag>(pts, normals, graph, internal::sdf_options_from(np, sdf_defaults),
                                                        sdf, progress.window(0.5, 0.85));
      std::vector<char> mergeable(regions.number_of_regions());
      for(std::size_t r = 0; r < mergeable.size(); ++r)
        mergeable[r] = regions.region_kind[r] != Region_kind::boundary;
      const std::vector<std::size_t> merged = internal::merge_regions_by_sdf(
        regions.region_of_point, regions.number_of_regions(), mergeable, graph, sdf,
        internal::sdf_merging_options_from(np), &features);
      // Kinds follow: a merged region is a boundary only if all its parts were.
      std::vector<Region_kind> kinds(internal::number_of_ids(merged), Region_kind::boundary);
      for(std::size_t i = 0; i < merged.size(); ++i)
      {
        const Region_kind old = regions.region_kind[regions.region_of_point[i]];
        if(kinds[merged[i]] == Region_kind::boundary || old != Region_kind::boundary)
          kinds[merged[i]] = old;
      }
      regions.region_of_point = merged;
      regions.region_kind = kinds;
      report.seconds[4] = timer.time();
      report.regions[4] = regions.number_of_regions();
      if(!progress.report(0.9))
        throw internal::Cancelled();
    }

    // Stage 5.
    if(last_stage >= 5)
    {
      timer.reset();
      // Concave splitting: cuts the region growing could not close.
      const Concave_split_options split_options = internal::concave_split_options(np);
      {
        std::vector<char> frozen(regions.number_of_regions());
        for(std::size_t r = 0; r < frozen.size(); ++r)
          frozen[r] = regions.region_kind[r] == Region_kind::boundary;
        std::vector<std::size_t> split = split_at_concave_cuts(pts, graph, features, regions.region_of_point, frozen,
                                                               split_options);
        regions.region_kind.resize((std::max)(regions.number_of_regions(), internal::number_of_ids(split)),
                                   Region_kind::unclassified);
        for(std::size_t i = 0; i < split.size(); ++i)
          regions.region_kind[split[i]] = regions.region_kind[regions.region_of_point[i]];
        regions.region_of_point.swap(split);
      }
      const std::vector<double>* shape_diameters = sdf.empty() ? nullptr : &sdf;
      segment = refine_segments(pts, graph, features, std::move(regions), internal::graph_cut_options(np),
                                internal::weak_cut_merging_options(np), shape_diameters, split_options);
      report.seconds[5] = timer.time();
    }
    else
      segment = regions.region_of_point;
    if(!progress.report(1.))
      throw internal::Cancelled();
  }
  catch(const internal::Cancelled&)
  {
    return 0;
  }

  const std::size_t K = internal::number_of_ids(segment);
  report.regions[std::size_t(last_stage)] = K;
  report.number_of_segments = K;
  typedef typename boost::property_traits<LabelMap>::value_type Label;
  internal::check_label_range<Label>(K, "label map");
  internal::write_per_point(points, label_map,
                            [&](std::size_t i) { return static_cast<Label>(segment[representative[i]]); });
  Segmentation_report* out = CGAL_LCCH_GET_PARAMETER(np, segmentation_report, static_cast<Segmentation_report*>(nullptr));
  if(out != nullptr)
    *out = report;
  return K;
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_SEGMENT_POINT_SET_H
