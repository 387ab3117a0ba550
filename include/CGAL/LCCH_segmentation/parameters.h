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
enum segmentation_options_t { segmentation_options };
enum granularity_t { granularity };
enum simplification_size_t { simplification_size };
enum last_stage_t { last_stage };
enum segmentation_report_t { segmentation_report };
enum viewpoint_t { viewpoint };
enum number_of_samples_t { number_of_samples };
enum random_seed_t { random_seed };
enum mesh_refinement_options_t { mesh_refinement_options };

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
                        LP::number_of_neighbors(16), LP::granularity(0.6));
  \endcode
  When a tag appears twice, the later occurrence wins.
  \tparam NP a sequence of named parameters, CGAL's or the package's (the other overload takes
          any number of them).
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

/// \name The package's own named parameters
/// Every function documents those it reads; `segment_point_set()` reads them all but the last
/// three, which are those of `segment_mesh()`.
/// @{

/// Number k of nearest neighbors of each point in the neighborhood graph (default 16).
CGAL_LCCH_ADD_NAMED_PARAMETER(number_of_neighbors)
/// The settings of every stage, a `Segmentation_options` (default: `Segmentation_options()`,
/// the defaults the benchmark chose). Each stage function that takes named parameters reads its
/// own part.
CGAL_LCCH_ADD_NAMED_PARAMETER(segmentation_options)
/// How fine the parts are, in [0, 1]: 0.5 (the default) gives the defaults, lower values coarser
/// parts, higher values finer ones (see `segment_point_set()`).
CGAL_LCCH_ADD_NAMED_PARAMETER(granularity)
/// Clouds with more distinct points are simplified to this many first (see `segment_point_set()`).
CGAL_LCCH_ADD_NAMED_PARAMETER(simplification_size)
/// The last stage `segment_point_set()` runs, 2 to 5 (default 5).
CGAL_LCCH_ADD_NAMED_PARAMETER(last_stage)
/// A `Segmentation_report*` that receives what `segment_point_set()` did (default `nullptr`).
CGAL_LCCH_ADD_NAMED_PARAMETER(segmentation_report)
/// The position a scan was taken from, a `Point_3` of any kernel (or a `std::optional` of one):
/// estimated normals point toward it instead of outward of a closed surface, which a one-sided
/// scan is not (default: none).
CGAL_LCCH_ADD_NAMED_PARAMETER(viewpoint)
/// The number of points `segment_mesh()` samples on the mesh, uniformly by area (default
/// `default_number_of_samples`, 20000).
CGAL_LCCH_ADD_NAMED_PARAMETER(number_of_samples)
/// The seed of the sampling of `segment_mesh()`, an unsigned integer (default
/// `default_random_seed`): the same seed gives the same samples on every platform.
CGAL_LCCH_ADD_NAMED_PARAMETER(random_seed)
/// A `Mesh_refinement_options`: whether and how `segment_mesh()` moves the borders between its
/// faces' segments onto concave mesh edges (default: `Mesh_refinement_options()`, no refinement).
CGAL_LCCH_ADD_NAMED_PARAMETER(mesh_refinement_options)
/// @}

#undef CGAL_LCCH_ADD_NAMED_PARAMETER

} // namespace parameters
} // namespace LCCH_segmentation
} // namespace CGAL

namespace CGAL {
namespace LCCH_segmentation {
namespace internal {

// A stage's settings: the part that `part` (a generic lambda) takes of the
// `segmentation_options` named parameter, or `fallback` when there is none. The lambda is only
// instantiated with the parameter's type, so the stage headers need not see
// `Segmentation_options`, which is made of their option structs.
template <typename Part, typename Options>
Options select_stage_options(const CGAL::internal_np::Param_not_found&, const Part&, const Options& fallback)
{
  return fallback;
}

template <typename Found, typename Part, typename Options>
Options select_stage_options(const Found& found, const Part& part, const Options&)
{
  return part(found);
}

template <typename NamedParameters, typename Part, typename Options>
Options stage_options(const NamedParameters& np, const Part& part, const Options& fallback)
{
  return select_stage_options(CGAL::parameters::get_parameter(np, internal_np::segmentation_options), part, fallback);
}

} // namespace internal
} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_PARAMETERS_H
