// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The settings of every stage in one struct, and their names: one list for the programs'
// command lines, the benchmark runner's keys and configuration files.

#ifndef CGAL_LCCH_SEGMENTATION_SEGMENTATION_OPTIONS_H
#define CGAL_LCCH_SEGMENTATION_SEGMENTATION_OPTIONS_H

#include <CGAL/LCCH_segmentation/boundary_graph_cut.h>
#include <CGAL/LCCH_segmentation/concave_convex_features.h>
#include <CGAL/LCCH_segmentation/concave_splitting.h>
#include <CGAL/LCCH_segmentation/estimate_normals.h>
#include <CGAL/LCCH_segmentation/internal/enum_names.h>
#include <CGAL/LCCH_segmentation/parameters.h>
#include <CGAL/LCCH_segmentation/sdf_merging.h>
#include <CGAL/LCCH_segmentation/semantic_clustering.h>
#include <CGAL/LCCH_segmentation/shape_diameter_function.h>
#include <CGAL/LCCH_segmentation/variational_merging.h>
#include <CGAL/LCCH_segmentation/weak_cut_merging.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {

/*!
  \ingroup PkgLCCHSegmentationPipeline
  How `segment_point_set()` reduces a cloud of more than `simplification_size` distinct points.
*/
enum class Simplification_method
{
  /// Exactly `simplification_size` of the points, a fixed pseudo-random subset
  /// (`CGAL::random_simplify_point_set()`): a random subsample keeps the sampling's statistics,
  /// so an area-uniform cloud stays area-uniform, like the clouds the defaults were chosen on.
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

  The settings of every stage of the method, one member per stage. The defaults are those
  chosen on the Princeton benchmark (see the manual's parameter study); `segment_point_set()`
  takes them through the named parameter `segmentation_options`, and so do the stage functions
  that take named parameters, each reading its own member (see
  \ref PkgLCCHSegmentationNamedParameters); the others take their member as an option struct.
  `granularity` moves a few of them together.

  Every setting has a name, `"member.field"` (`"graph_cut.smoothness"`), or `"field"` for the
  pipeline's own (`"simplification_method"`): `option_names()` lists them, `set_option()` sets
  one from text, as the programs' `--option name=value` do.
*/
struct Segmentation_options
{
  /// The neighbors of the jet fitting of normals and of the smoothing (stage 0); the normals
  /// are oriented along the neighborhood graph of `number_of_neighbors`. Default: none given,
  /// `number_of_neighbors`, at least 6; on a cloud that is smoothed (see
  /// `smoothing_noise_level`), the normals' jets then take that times
  /// `noise_level / smoothing_noise_level` neighbors (`Segmentation_report::noise_level`,
  /// measured before smoothing): the tilt noise gives a fitted plane falls as its neighbors,
  /// so the normals of a noisy cloud tilt no more than those of one at the level, and noise
  /// does not read as relief. A number given is used as it is.
  std::optional<std::size_t> number_of_normal_neighbors;
  /// When the noise measured in the quietest quarter of the neighborhoods
  /// (`Segmentation_report::lower_quartile_noise_level`) exceeds this, stage 0 projects the
  /// working points onto their local jets (`CGAL::jet_smooth_point_set()`, with the jet
  /// neighbors), and projects the projections again while the median noise measured on them
  /// (`Segmentation_report::noise_level`) exceeds half of it, what clean samples typically
  /// read, at most three passes
  /// (`Segmentation_report::smoothing_passes`); every stage runs on the last projections, and
  /// the labels go to the input points as they are. Default 0.1: Gaussian noise of about an
  /// eighth of the spacing reads that, and clean samples of the Princeton meshes, even sampled
  /// 10:1 unevenly, read below it; none: never.
  std::optional<double> smoothing_noise_level = 0.1;
  /// Points whose RMS distance to their `number_of_neighbors` nearest neighbors exceeds this
  /// many average spacings (`CGAL::compute_average_spacing()` with the same k), among the
  /// distinct points left by the simplification, are stray: `CGAL::remove_outliers()` sets them
  /// apart, at most 10 % of the points (CGAL's default), before any stage, and each takes the
  /// label of its nearest point that is not stray. Default 5: every point of clean or noisy samples of the Princeton meshes stays below
  /// 4.4, and only a few on isolated slivers of unevenly dense, holed or one-sided ones exceed
  /// it; none: every point is kept. The points left are then tested for stray points near the
  /// surface, which the distance misses: a point whose nearest neighbor is farther than the
  /// median, over its k neighbors, of their distance to their own k-th nearest lies beyond the
  /// reach of the surface's neighborhoods, and is set apart the same way, except on a cloud that
  /// stage 0 smooths (`smoothing_noise_level`), where noise puts points there now and then (this
  /// test has no setting; it is off when this is none).
  std::optional<double> stray_distance = 5.;
  /// Stage 1.
  Concave_convex_options features;
  /// Stage 2.
  Semantic_clustering_options clustering;
  /// Stage 3.
  Variational_merging_options variational_merging;
  /// Stage 4, the shape diameters.
  Sdf_options sdf;
  /// Stage 4, the remerging.
  Sdf_merging_options sdf_merging;
  /// Stage 5, the concave splitting.
  Concave_split_options splitting;
  /// Stage 5, the merging across weak cuts.
  Weak_cut_merging_options weak_cut_merging;
  /// Stage 5, the graph cut and its rounds.
  Graph_cut_options graph_cut;
  /// How clouds above `simplification_size` points are simplified. Default
  /// `Simplification_method::random`.
  Simplification_method simplification_method = Simplification_method::random;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// Text to values, each naming the setting in its error.
inline Invalid_input_error bad_option_value(const std::string& name, const std::string& value, const char* expected)
{
  return Invalid_input_error("option " + name + " expects " + expected + ", got '" + value + "'");
}

inline void parse_option_value(const std::string& name, const std::string& text, double& value)
{
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if(text.empty() || end != text.c_str() + text.size() || std::isnan(v))
    throw bad_option_value(name, text, "a number (inf for infinity)");
  value = v;
}

inline void parse_option_value(const std::string& name, const std::string& text, std::size_t& value)
{
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if(text.empty() || text[0] == '-' || text[0] == '+' || end != text.c_str() + text.size() || errno == ERANGE)
    throw bad_option_value(name, text, "a non-negative integer");
  value = std::size_t(v);
}

inline void parse_option_value(const std::string& name, const std::string& text, bool& value)
{
  if(text == "true" || text == "1")
    value = true;
  else if(text == "false" || text == "0")
    value = false;
  else
    throw bad_option_value(name, text, "true or false");
}

template <typename T>
void parse_option_value(const std::string& name, const std::string& text, std::optional<T>& value)
{
  if(text == "none")
  {
    value.reset();
    return;
  }
  T v{};
  parse_option_value(name, text, v);
  value = v;
}

template <typename Enum, typename Names>
void parse_enum_option(const std::string& name, const std::string& text, Enum& value, const Names& names)
{
  try
  {
    value = enum_from_name(names, text, "name");
  }
  catch(const std::invalid_argument& e)
  {
    throw Invalid_input_error("option " + name + ": " + e.what());
  }
}

inline void parse_option_value(const std::string& name, const std::string& text, Relation_normalization& value)
{
  parse_enum_option(name, text, value, relation_normalization_names());
}
inline void parse_option_value(const std::string& name, const std::string& text, Sdf_weighting& value)
{
  parse_enum_option(name, text, value, sdf_weighting_names());
}
inline void parse_option_value(const std::string& name, const std::string& text, Sdf_histogram_normalization& value)
{
  parse_enum_option(name, text, value, sdf_histogram_normalization_names());
}
inline void parse_option_value(const std::string& name, const std::string& text, Merging_pair_cost& value)
{
  parse_enum_option(name, text, value, merging_pair_cost_names());
}
inline void parse_option_value(const std::string& name, const std::string& text, Simplification_method& value)
{
  parse_enum_option(name, text, value, simplification_method_names());
}

// Values to text, which parse back to the same value.
inline std::string format_option_value(double v)
{
  if(std::isinf(v))
    return v > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}
inline std::string format_option_value(std::size_t v) { return std::to_string(v); }
inline std::string format_option_value(bool v) { return v ? "true" : "false"; }
template <typename T>
std::string format_option_value(const std::optional<T>& v)
{
  return v ? format_option_value(*v) : std::string("none");
}
inline std::string format_option_value(Relation_normalization v) { return to_string(v); }
inline std::string format_option_value(Sdf_weighting v) { return to_string(v); }
inline std::string format_option_value(Sdf_histogram_normalization v) { return to_string(v); }
inline std::string format_option_value(Merging_pair_cost v) { return to_string(v); }
inline std::string format_option_value(Simplification_method v) { return to_string(v); }

// One named setting: how to set it from text and how to print it.
struct Option_entry
{
  const char* name;
  std::function<void(Segmentation_options&, const std::string&)> set;
  std::function<std::string(const Segmentation_options&)> get;
};

// `field` is a lambda from the options to the setting (a reference).
template <typename Field>
Option_entry option_entry(const char* name, Field field)
{
  return Option_entry{name,
                      [name, field](Segmentation_options& o, const std::string& text) {
                        parse_option_value(name, text, field(o));
                      },
                      [field](const Segmentation_options& o) {
                        return format_option_value(field(const_cast<Segmentation_options&>(o)));
                      }};
}

#define CGAL_LCCH_OPTION(NAME, MEMBER)                                                               \
  option_entry(NAME, [](Segmentation_options& o) -> auto& { return o.MEMBER; })

// Every setting of Segmentation_options, in the order of the stages.
inline const std::vector<Option_entry>& option_entries()
{
  static const std::vector<Option_entry> entries = {
    CGAL_LCCH_OPTION("number_of_normal_neighbors", number_of_normal_neighbors),
    CGAL_LCCH_OPTION("smoothing_noise_level", smoothing_noise_level),
    CGAL_LCCH_OPTION("stray_distance", stray_distance),
    CGAL_LCCH_OPTION("simplification_method", simplification_method),
    CGAL_LCCH_OPTION("features.planar_threshold", features.thresholds.planar),
    CGAL_LCCH_OPTION("features.convex_threshold", features.thresholds.convex),
    CGAL_LCCH_OPTION("features.concave_threshold", features.thresholds.concave),
    CGAL_LCCH_OPTION("features.normalization", features.normalization),
    CGAL_LCCH_OPTION("features.reference_number_of_points", features.reference_number_of_points),
    CGAL_LCCH_OPTION("clustering.saddle_concave_share", clustering.saddle_concave_share),
    CGAL_LCCH_OPTION("clustering.saddle_planar_share", clustering.saddle_planar_share),
    CGAL_LCCH_OPTION("clustering.minimum_boundary_size", clustering.minimum_boundary_size),
    CGAL_LCCH_OPTION("clustering.planar_share", clustering.planar_share),
    CGAL_LCCH_OPTION("clustering.maximum_growth_concave_share", clustering.maximum_growth_concave_share),
    CGAL_LCCH_OPTION("clustering.convex_share", clustering.convex_share),
    CGAL_LCCH_OPTION("clustering.weak_concave_share", clustering.weak_concave_share),
    CGAL_LCCH_OPTION("clustering.minimum_region_size", clustering.minimum_region_size),
    CGAL_LCCH_OPTION("variational_merging.quantile", variational_merging.quantile),
    CGAL_LCCH_OPTION("variational_merging.error_floor", variational_merging.error_floor),
    CGAL_LCCH_OPTION("variational_merging.error_ceiling", variational_merging.error_ceiling),
    CGAL_LCCH_OPTION("variational_merging.threshold", variational_merging.threshold),
    CGAL_LCCH_OPTION("variational_merging.pair_cost", variational_merging.pair_cost),
    CGAL_LCCH_OPTION("sdf.cone_angle", sdf.cone_angle),
    CGAL_LCCH_OPTION("sdf.number_of_rays", sdf.number_of_rays),
    CGAL_LCCH_OPTION("sdf.weighting", sdf.weighting),
    CGAL_LCCH_OPTION("sdf.gamma", sdf.gamma),
    CGAL_LCCH_OPTION("sdf.disc_radius_factor", sdf.disc_radius_factor),
    CGAL_LCCH_OPTION("sdf.outlier_factor", sdf.outlier_factor),
    CGAL_LCCH_OPTION("sdf.minimum_valid_ray_share", sdf.minimum_valid_ray_share),
    CGAL_LCCH_OPTION("sdf.keep_opposite_neighbors", sdf.keep_opposite_neighbors),
    CGAL_LCCH_OPTION("sdf.sample_stride", sdf.sample_stride),
    CGAL_LCCH_OPTION("sdf_merging.number_of_bins", sdf_merging.number_of_bins),
    CGAL_LCCH_OPTION("sdf_merging.normalization", sdf_merging.normalization),
    CGAL_LCCH_OPTION("sdf_merging.range_quantile", sdf_merging.range_quantile),
    CGAL_LCCH_OPTION("sdf_merging.threshold", sdf_merging.threshold),
    CGAL_LCCH_OPTION("sdf_merging.maximum_concave_border_share", sdf_merging.maximum_concave_border_share),
    CGAL_LCCH_OPTION("sdf_merging.minimum_convex_border_share", sdf_merging.minimum_convex_border_share),
    CGAL_LCCH_OPTION("sdf_merging.maximum_concave_per_convex", sdf_merging.maximum_concave_per_convex),
    CGAL_LCCH_OPTION("sdf_merging.maximum_convex_thickness_ratio", sdf_merging.maximum_convex_thickness_ratio),
    CGAL_LCCH_OPTION("sdf_merging.minimum_neck", sdf_merging.minimum_neck),
    CGAL_LCCH_OPTION("splitting.enabled", splitting.enabled),
    CGAL_LCCH_OPTION("splitting.between_rounds", splitting.between_rounds),
    CGAL_LCCH_OPTION("splitting.maximum_normalized_cut", splitting.maximum_normalized_cut),
    CGAL_LCCH_OPTION("splitting.neck_maximum_normalized_cut", splitting.neck_maximum_normalized_cut),
    CGAL_LCCH_OPTION("splitting.neck_maximum_ratio", splitting.neck_maximum_ratio),
    CGAL_LCCH_OPTION("splitting.protrusion_maximum_normalized_cut", splitting.protrusion_maximum_normalized_cut),
    CGAL_LCCH_OPTION("splitting.protrusion_maximum_part_share", splitting.protrusion_maximum_part_share),
    CGAL_LCCH_OPTION("splitting.minimum_convex_share", splitting.minimum_convex_share),
    CGAL_LCCH_OPTION("splitting.closed_necks", splitting.closed_necks),
    CGAL_LCCH_OPTION("splitting.minimum_part_share", splitting.minimum_part_share),
    CGAL_LCCH_OPTION("splitting.concavity_scale", splitting.concavity_scale),
    CGAL_LCCH_OPTION("splitting.weight_floor", splitting.weight_floor),
    CGAL_LCCH_OPTION("splitting.iterations", splitting.iterations),
    CGAL_LCCH_OPTION("weak_cut_merging.enabled", weak_cut_merging.enabled),
    CGAL_LCCH_OPTION("weak_cut_merging.minimum_normalized_cut", weak_cut_merging.minimum_normalized_cut),
    CGAL_LCCH_OPTION("weak_cut_merging.concavity_scale", weak_cut_merging.concavity_scale),
    CGAL_LCCH_OPTION("weak_cut_merging.weight_floor", weak_cut_merging.weight_floor),
    CGAL_LCCH_OPTION("weak_cut_merging.like_thickness_ratio", weak_cut_merging.like_thickness_ratio),
    CGAL_LCCH_OPTION("weak_cut_merging.like_minimum_part_normalized_cut", weak_cut_merging.like_minimum_part_normalized_cut),
    CGAL_LCCH_OPTION("graph_cut.band_rings", graph_cut.band_rings),
    CGAL_LCCH_OPTION("graph_cut.smoothness", graph_cut.smoothness),
    CGAL_LCCH_OPTION("graph_cut.concavity_scale", graph_cut.concavity_scale),
    CGAL_LCCH_OPTION("graph_cut.data_cap", graph_cut.data_cap),
    CGAL_LCCH_OPTION("graph_cut.minimum_segment_size", graph_cut.minimum_segment_size),
    CGAL_LCCH_OPTION("graph_cut.sdf_weight", graph_cut.sdf_weight),
    CGAL_LCCH_OPTION("graph_cut.sdf_ratio", graph_cut.sdf_ratio),
    CGAL_LCCH_OPTION("graph_cut.rounds", graph_cut.rounds)};
  return entries;
}

#undef CGAL_LCCH_OPTION

inline const Option_entry& option_entry_named(const std::string& name)
{
  for(const Option_entry& e : option_entries())
    if(name == e.name)
      return e;
  throw Invalid_input_error("unknown option '" + name + "' (option_names() lists them)");
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationPipeline

  Moves the settings that decide how far regions merge and split, together, to the
  granularity `granularity` in [0, 1]: 0.5 leaves `options` as they are, lower values give
  coarser parts, higher values finer ones. With \f$f = 4^{2g - 1}\f$ (from 1/4 at 0 to 4 at
  1), the bounds of the concave splitting and of the merging across weak cuts are multiplied by
  \f$f\f$ (more cuts are cheap enough to split, fewer borders weak enough to merge), and the
  threshold of the SDF remerging is divided by \f$f\f$.

  \throws Invalid_input_error if `granularity` is not in [0, 1].
*/
inline void apply_granularity(Segmentation_options& options, double granularity)
{
  if(!(granularity >= 0. && granularity <= 1.))
    throw Invalid_input_error("granularity must lie in [0, 1], got " + std::to_string(granularity));
  if(granularity == 0.5)
    return;
  const double f = std::pow(4., 2. * granularity - 1.);
  options.sdf_merging.threshold = (std::min)(1., options.sdf_merging.threshold / f);
  options.splitting.maximum_normalized_cut *= f;
  options.splitting.neck_maximum_normalized_cut *= f;
  options.splitting.protrusion_maximum_normalized_cut *= f;
  options.weak_cut_merging.minimum_normalized_cut *= f;
  options.weak_cut_merging.like_minimum_part_normalized_cut *= f;
}

/// \cond SKIP_IN_MANUAL
namespace internal {

// Every stage's check, with the messages that name the setting.
inline void check_segmentation_options(const Segmentation_options& o)
{
  number_of_normal_neighbors(o.number_of_normal_neighbors, 6);
  if(o.stray_distance && !(*o.stray_distance > 0. && std::isfinite(*o.stray_distance)))
    throw Invalid_input_error("stray_distance must be finite and positive (none: keep every point), got " +
                              std::to_string(*o.stray_distance));
  if(o.smoothing_noise_level && !(*o.smoothing_noise_level >= 0. && std::isfinite(*o.smoothing_noise_level)))
    throw Invalid_input_error("smoothing_noise_level must be finite and non-negative (none: never), got " +
                              std::to_string(*o.smoothing_noise_level));
  check_concave_convex_options(o.features);
  check_semantic_clustering_options(o.clustering);
  check_variational_merging_options(o.variational_merging);
  check_sdf_options(o.sdf);
  check_sdf_merging_options(o.sdf_merging);
  check_concave_split_options(o.splitting);
  check_weak_cut_merging_options(o.weak_cut_merging);
  check_graph_cut_options(o.graph_cut);
  if(o.simplification_method != Simplification_method::random && o.simplification_method != Simplification_method::grid)
    throw Invalid_input_error("simplification_method must be Simplification_method::random or grid, got " +
                              std::to_string(int(o.simplification_method)));
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationPipeline
  The names of every setting of `Segmentation_options`, in the order of the stages: the
  pipeline's own (`"number_of_normal_neighbors"`, `"simplification_method"`), then
  `"features.planar_threshold"`, ..., `"graph_cut.rounds"`.
*/
inline std::vector<std::string> option_names()
{
  std::vector<std::string> names;
  for(const auto& e : internal::option_entries())
    names.push_back(e.name);
  return names;
}

/*!
  \ingroup PkgLCCHSegmentationPipeline
  Sets the setting `name` of `options` from text: a number (`inf` for infinity), a
  non-negative integer, `true` or `false`, an enumerator's name (as `to_string()` gives it),
  or `none` for a setting that may be left unset.
  \throws Invalid_input_error if `name` names no setting or `value` is not of its type; the
          message names the setting. Ranges are checked when the options are used.
*/
inline void set_option(Segmentation_options& options, const std::string& name, const std::string& value)
{
  internal::option_entry_named(name).set(options, value);
}

/*!
  \ingroup PkgLCCHSegmentationPipeline
  The setting `name` of `options` as text, in the form `set_option()` reads.
  \throws Invalid_input_error if `name` names no setting.
*/
inline std::string option_value(const Segmentation_options& options, const std::string& name)
{
  return internal::option_entry_named(name).get(options);
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_SEGMENTATION_OPTIONS_H
