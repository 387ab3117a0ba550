// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters of the package, the exception it throws on bad user data,
// and the helper that joins CGAL's named parameters with the package's own.

#ifndef CGAL_LCCH_SEGMENTATION_PARAMETERS_H
#define CGAL_LCCH_SEGMENTATION_PARAMETERS_H

#include <CGAL/LCCH_segmentation/internal/enum_names.h>
#include <CGAL/Named_function_parameters.h>

#include <array>
#include <stdexcept>
#include <string>
#include <utility>

namespace CGAL {
namespace LCCH_segmentation {

/*!
  \ingroup PkgLCCHSegmentationUtilities

  Exception thrown by every function of the package when the user's data cannot be
  processed: an empty point set, too few points, a non-finite coordinate, a zero normal,
  an unreadable file, an output map shorter than the input. `what()` names the problem and,
  where there is one, the index of the offending point.

  Programming errors (violated documented preconditions) are checked with `CGAL_precondition`.
*/
class Invalid_input_error : public std::invalid_argument
{
public:
  /// An error whose message is `"LCCH_segmentation: "` followed by `what`.
  explicit Invalid_input_error(const std::string& what)
    : std::invalid_argument("LCCH_segmentation: " + what)
  {}
};

/*!
  \ingroup PkgLCCHSegmentationStage1
  How the relation values \f$c_{ij}\f$ of stage 1 are scaled before they are classified.
*/
enum class Relation_normalization
{
  /// \f$c_{ij} = (n_i - n_j) \cdot d_{ij}\f$ as in the paper: it grows with the distance between
  /// neighbors, so with the sampling density relative to curvature.
  none,
  /// \f$c_{ij}\f$ multiplied by \f$\bar h / |c_i - c_j|\f$, with \f$\bar h\f$ the mean neighbor
  /// spacing of the whole cloud: every neighbor is measured as if it were at the mean spacing,
  /// so far and near neighbors of one point are compared on the same footing.
  mean_spacing,
  /// \f$c_{ij}\f$ multiplied by \f$h_{ref} / |c_i - c_j|\f$, with \f$h_{ref} = \bar h \sqrt{n / n_{ref}}\f$
  /// the mean spacing the same surface would have with \f$n_{ref}\f$ points
  /// (`reference_number_of_points`): the relation values, hence the classes, no longer depend
  /// on how densely the shape is sampled; they are those of a sampling of \f$n_{ref}\f$ points.
  reference_density
};

/// \cond SKIP_IN_MANUAL
namespace internal {
inline const std::array<std::pair<Relation_normalization, const char*>, 3>& relation_normalization_names()
{
  static const std::array<std::pair<Relation_normalization, const char*>, 3> names = {
      {{Relation_normalization::none, "none"},
       {Relation_normalization::mean_spacing, "mean_spacing"},
       {Relation_normalization::reference_density, "reference_density"}}};
  return names;
}
} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationStage1
  The name of `normalization`: the enumerator's name, e.g. `"mean_spacing"`.

  \throws std::invalid_argument if `normalization` is not one of the enumerators
*/
inline std::string to_string(Relation_normalization normalization)
{
  return internal::enum_to_name(internal::relation_normalization_names(), normalization,
                                "Relation_normalization");
}

/*!
  \ingroup PkgLCCHSegmentationStage1
  The normalization named `name`, the inverse of `to_string()`; for command lines and
  configuration files.

  \throws std::invalid_argument if `name` names no normalization; the message quotes `name` and
          lists the valid names
*/
inline Relation_normalization relation_normalization_from_string(const std::string& name)
{
  return internal::enum_from_name(internal::relation_normalization_names(), name, "relation normalization");
}

namespace internal_np {

// Own tags (CGAL's named-parameter lookup accepts any tag type).
enum number_of_neighbors_t { number_of_neighbors };
enum number_of_normal_neighbors_t { number_of_normal_neighbors };
enum planar_threshold_t { planar_threshold };
enum convex_threshold_t { convex_threshold };
enum concave_threshold_t { concave_threshold };
enum relation_normalization_t { relation_normalization };
enum reference_number_of_points_t { reference_number_of_points };

} // namespace internal_np

namespace parameters {

// CGAL's own named parameters and helpers, reachable from this namespace too.
using CGAL::parameters::Default_named_parameters;
using CGAL::parameters::default_values;
using CGAL::parameters::point_map;
using CGAL::parameters::normal_map;
using CGAL::parameters::geom_traits;
using CGAL::parameters::callback;

/// \cond SKIP_IN_MANUAL
namespace internal {

// Appends the chain `b` on top of the chain `a`.
template <typename NPA, typename T, typename Tag>
CGAL::Named_function_parameters<T, Tag, NPA>
append(const NPA& a, const CGAL::Named_function_parameters<T, Tag, CGAL::internal_np::No_property>& b)
{
  return CGAL::Named_function_parameters<T, Tag, NPA>(b.v, a);
}

template <typename NPA>
NPA append(const NPA& a,
           const CGAL::Named_function_parameters<bool, CGAL::internal_np::all_default_t,
                                                 CGAL::internal_np::No_property>&)
{
  return a;
}

template <typename NPA, typename T, typename Tag, typename Base>
auto append(const NPA& a, const CGAL::Named_function_parameters<T, Tag, Base>& b)
{
  auto inner = append(a, static_cast<const Base&>(b));
  return CGAL::Named_function_parameters<T, Tag, decltype(inner)>(b.v, inner);
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationNamedParameters

  Joins named-parameter chains into one. CGAL 5.5 offers no member functions for the tags
  of an external package, so the package's own parameters are built with the free functions
  of this namespace and joined with CGAL's own (`point_map`, `normal_map`, `callback`, ...):
  \code
  namespace LP = CGAL::LCCH_segmentation::parameters;
  auto np = LP::combine(CGAL::parameters::point_map(pm).normal_map(nm),
                        LP::number_of_neighbors(16), LP::planar_threshold(0.05));
  \endcode
  When a tag appears twice, the later occurrence wins.
  \tparam NP a named-parameter chain (the other overload takes any number of chains).
  \param np the chain (with several: the chains, in order).
  \return one chain holding the parameters of all.
*/
template <typename NP>
NP combine(const NP& np)
{
  return np;
}

/// \cond SKIP_IN_MANUAL
template <typename NP1, typename NP2, typename... NPs>
auto combine(const NP1& np1, const NP2& np2, const NPs&... nps)
{
  return combine(internal::append(np1, np2), nps...);
}
/// \endcond

#define CGAL_LCCH_ADD_NAMED_PARAMETER(NAME)                                                  \
  template <typename T>                                                                      \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t> NAME(const T& value)             \
  {                                                                                          \
    return CGAL::Named_function_parameters<T, internal_np::NAME##_t>(value);                 \
  }

/// \name Stage 0: neighborhoods and normals
/// @{

/// Number k of nearest neighbors of each point in the neighborhood graph (default 16).
CGAL_LCCH_ADD_NAMED_PARAMETER(number_of_neighbors)
/// Number of neighbors for jet fitting and orientation of normals (default: `number_of_neighbors`).
CGAL_LCCH_ADD_NAMED_PARAMETER(number_of_normal_neighbors)
/// @}

/// \name Stage 1: relation classes
/// @{

/// \f$|c_{ij}|\f$ below this is a planar relation (default 0.05).
CGAL_LCCH_ADD_NAMED_PARAMETER(planar_threshold)
/// \f$c_{ij}\f$ at or above this is a convex relation, between planar and this a weak convex one (default 0.15).
CGAL_LCCH_ADD_NAMED_PARAMETER(convex_threshold)
/// \f$c_{ij}\f$ at or below this is a concave relation, between this and minus the planar threshold a weak concave one (default -0.15).
CGAL_LCCH_ADD_NAMED_PARAMETER(concave_threshold)
/// A `Relation_normalization` (default `Relation_normalization::none`).
CGAL_LCCH_ADD_NAMED_PARAMETER(relation_normalization)
/// The \f$n_{ref}\f$ of `Relation_normalization::reference_density` (default 5000).
CGAL_LCCH_ADD_NAMED_PARAMETER(reference_number_of_points)
/// @}

#undef CGAL_LCCH_ADD_NAMED_PARAMETER

} // namespace parameters
} // namespace LCCH_segmentation
} // namespace CGAL

// =============================================================================================
// Stage 4: shape diameter function and SDF remerging
// (shape_diameter_function.h, sdf_merging.h; the enums they take are defined there)
// =============================================================================================

namespace CGAL {
namespace LCCH_segmentation {
namespace internal_np {

enum sdf_cone_angle_t { sdf_cone_angle };
enum sdf_number_of_rays_t { sdf_number_of_rays };
enum sdf_weighting_t { sdf_weighting };
enum sdf_order_relation_ratio_t { sdf_order_relation_ratio };
enum sdf_disc_radius_factor_t { sdf_disc_radius_factor };
enum sdf_outlier_factor_t { sdf_outlier_factor };
enum sdf_minimum_valid_ray_share_t { sdf_minimum_valid_ray_share };
enum sdf_keep_opposite_neighbors_t { sdf_keep_opposite_neighbors };
enum sdf_sample_stride_t { sdf_sample_stride };
enum sdf_number_of_bins_t { sdf_number_of_bins };
enum sdf_histogram_normalization_t { sdf_histogram_normalization };
enum sdf_range_quantile_t { sdf_range_quantile };
enum sdf_merging_threshold_t { sdf_merging_threshold };
enum sdf_maximum_concave_border_share_t { sdf_maximum_concave_border_share };
enum sdf_minimum_relative_range_t { sdf_minimum_relative_range };
enum sdf_minimum_convex_border_share_t { sdf_minimum_convex_border_share };
enum sdf_minimum_neck_t { sdf_minimum_neck };
enum sdf_maximum_convex_thickness_ratio_t { sdf_maximum_convex_thickness_ratio };

} // namespace internal_np

namespace parameters {

#define CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER(NAME)                                           \
  template <typename T>                                                                      \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t> NAME(const T& value)             \
  {                                                                                          \
    return CGAL::Named_function_parameters<T, internal_np::NAME##_t>(value);                 \
  }

/// \name Stage 4: shape diameter function
/// @{

/// Full apex angle of the cone of rays, in radians (default \f$2\pi/18\f$).
CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER(sdf_cone_angle)
/// Number of rays per point (default 30).
CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER(sdf_number_of_rays)
/// A `Sdf_weighting` (default `Sdf_weighting::order_relation`).
CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER(sdf_weighting)
/// Order-relation ratio \f$\gamma\f$ between the weights of consecutive ranked rays (default 1.2).
CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER(sdf_order_relation_ratio)
/// Disc (splat) radius in multiples of the point's spacing (default 1).
CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER(sdf_disc_radius_factor)
/// Ray lengths farther than this many MAD from their median are dropped (default 3).
CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER(sdf_outlier_factor)
/// Share of valid rays below which a point gets `no_sdf_value` (default 0.25).
CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER(sdf_minimum_valid_ray_share)
/// Whether rays may hit the discs of opposite-facing neighbors (default `true`).
CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER(sdf_keep_opposite_neighbors)
/// Compute the SDF of every s-th point only (default 1: every point).
CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER(sdf_sample_stride)
/// @}

/// \name Stage 4: SDF remerging
/// @{

/// Number of bins of the SDF histogram of a region (default 20).
CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER(sdf_number_of_bins)
/// A `Sdf_histogram_normalization` (default `Sdf_histogram_normalization::global`).
CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER(sdf_histogram_normalization)
/// Share of the SDF values ignored at each end when the histogram range is taken (default 0.01).
CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER(sdf_range_quantile)
/// Adjacent regions merge while the earth mover's distance of their histograms is below this (default 0.14).
CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER(sdf_merging_threshold)
/// Concave share of a common border from which two regions never merge by SDF (default 0.5; above 1: off).
CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER(sdf_maximum_concave_border_share)
/// Smallest width of the SDF histogram range, relative to the median SDF (default 1).
CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER(sdf_minimum_relative_range)
/// Convex share of a common border from which two regions merge whatever their SDF (default 0.3; above 1: off).
CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER(sdf_minimum_convex_border_share)
/// Smallest neck of a pair merged by its SDF, border points over the square root of the smaller region's points (default 3; 0: off).
CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER(sdf_minimum_neck)
/// Ratio of median SDFs above which a pair merged along a convex border needs the neck `sdf_minimum_neck` too (default 1.5; infinity: off).
CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER(sdf_maximum_convex_thickness_ratio)
/// @}

#undef CGAL_LCCH_ADD_STAGE4_NAMED_PARAMETER

} // namespace parameters
} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_PARAMETERS_H
