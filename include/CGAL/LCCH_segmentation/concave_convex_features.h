// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 1 of the method: local concave-convex relations between neighbors and the
// local concave-convex histogram (LCCH) of every point.

#ifndef CGAL_LCCH_SEGMENTATION_CONCAVE_CONVEX_FEATURES_H
#define CGAL_LCCH_SEGMENTATION_CONCAVE_CONVEX_FEATURES_H

#include <CGAL/LCCH_segmentation/internal/point_cloud.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/parameters.h>

#include <CGAL/for_each.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {

/*!
  \ingroup PkgLCCHSegmentationStage1
  The five classes of the relation between a point and one of its neighbors.
*/
enum class Relation_class : unsigned char
{
  planar = 0,   ///< \f$|c| <\f$ planar threshold
  weak_convex,  ///< planar threshold \f$\le c <\f$ convex threshold
  convex,       ///< \f$c \ge\f$ convex threshold
  weak_concave, ///< concave threshold \f$< c \le -\f$planar threshold
  concave,      ///< \f$c \le\f$ concave threshold
  undefined     ///< the neighbor coincides with the point: no direction, no relation
};

/// Number of relation classes of a histogram (`undefined` is not counted).
constexpr std::size_t number_of_relation_classes = 5;

/// Name of a relation class: "planar", "weak_convex", ...
inline const char* to_string(Relation_class c)
{
  switch(c)
  {
    case Relation_class::planar: return "planar";
    case Relation_class::weak_convex: return "weak_convex";
    case Relation_class::convex: return "convex";
    case Relation_class::weak_concave: return "weak_concave";
    case Relation_class::concave: return "concave";
    default: return "undefined";
  }
}

/*!
  \ingroup PkgLCCHSegmentationStage1
  The thresholds \f$\beta_{th}\f$ that split relation values into classes; the defaults are
  the paper's {0.05, 0.15, -0.15}.
*/
struct Relation_thresholds
{
  double planar = 0.05;   ///< \f$|c|\f$ below this is planar
  double convex = 0.15;   ///< \f$c\f$ at or above this is convex
  double concave = -0.15; ///< \f$c\f$ at or below this is concave

  /// The class of a relation value.
  Relation_class classify(double c) const
  {
    if(std::isnan(c))
      return Relation_class::undefined;
    if(std::abs(c) < planar)
      return Relation_class::planar;
    if(c > 0.)
      return c >= convex ? Relation_class::convex : Relation_class::weak_convex;
    return c <= concave ? Relation_class::concave : Relation_class::weak_concave;
  }
};

/*!
  \ingroup PkgLCCHSegmentationStage1
  The settings of stage 1.
*/
struct Concave_convex_options
{
  /// The thresholds of the five classes. Default: the paper's {0.05, 0.15, -0.15}.
  Relation_thresholds thresholds;
  /// How relation values are scaled before they are classified. Default
  /// `Relation_normalization::none`, as in the paper.
  Relation_normalization normalization = Relation_normalization::none;
  /// The \f$n_{ref}\f$ of `Relation_normalization::reference_density`, at least 1. Default 5000.
  double reference_number_of_points = 5000.;
};

/*!
  \ingroup PkgLCCHSegmentationStage1

  The result of stage 1 over a `Neighborhood_graph`: the relation value
  \f$c_{ij} = (n_i - n_j) \cdot (c_i - c_j) / |c_i - c_j|\f$ of every graph entry (positive:
  convex connection, negative: concave, near zero: planar), its class, and the local
  concave-convex histogram of every point: the shares of its neighbors in each of the five
  classes, which sum to 1 (to 0 for a point whose neighbors all coincide with it).

  Later stages read it without recomputing neighborhoods: relation values are indexed by the
  entries of the graph (`Neighborhood_graph::entry_begin()`), histograms by point index.
*/
class Concave_convex_features
{
public:
  /// A histogram: the share of each `Relation_class` but `undefined`, in the order of the enum.
  typedef std::array<float, number_of_relation_classes> Histogram;

  Concave_convex_features() = default;

  /// \cond SKIP_IN_MANUAL
  Concave_convex_features(std::vector<float> relations, std::vector<Relation_class> classes,
                          std::vector<Histogram> histograms, const Relation_thresholds& thresholds)
    : m_relations(std::move(relations)), m_classes(std::move(classes)),
      m_histograms(std::move(histograms)), m_thresholds(thresholds)
  {}
  /// \endcond

  /// Number of points.
  std::size_t number_of_points() const { return m_histograms.size(); }
  /// The relation value of a graph entry; NaN for a neighbor that coincides with its point.
  double relation(std::size_t entry) const { return m_relations[entry]; }
  /// The class of a graph entry.
  Relation_class relation_class(std::size_t entry) const { return m_classes[entry]; }
  /// The histogram of point `i`.
  const Histogram& histogram(std::size_t i) const { return m_histograms[i]; }
  /// The share of class `c` among the neighbors of point `i`.
  double share(std::size_t i, Relation_class c) const
  {
    CGAL_precondition(c != Relation_class::undefined);
    return m_histograms[i][std::size_t(c)];
  }
  /// Share of concave and weak concave relations of point `i` (relation values at or below
  /// minus the planar threshold).
  double concave_share(std::size_t i) const
  {
    return m_histograms[i][std::size_t(Relation_class::weak_concave)] +
           m_histograms[i][std::size_t(Relation_class::concave)];
  }
  /// Share of convex and weak convex relations of point `i`.
  double convex_share(std::size_t i) const
  {
    return m_histograms[i][std::size_t(Relation_class::weak_convex)] +
           m_histograms[i][std::size_t(Relation_class::convex)];
  }
  /// The class with the largest share at point `i` (the first one on ties), `undefined` for
  /// a point without relations.
  Relation_class dominant_class(std::size_t i) const
  {
    const Histogram& h = m_histograms[i];
    std::size_t best = 0;
    for(std::size_t c = 1; c < number_of_relation_classes; ++c)
      if(h[c] > h[best])
        best = c;
    return h[best] > 0.f ? Relation_class(best) : Relation_class::undefined;
  }
  /// The thresholds the classes were made with.
  const Relation_thresholds& thresholds() const { return m_thresholds; }

private:
  std::vector<float> m_relations;
  std::vector<Relation_class> m_classes;
  std::vector<Histogram> m_histograms;
  Relation_thresholds m_thresholds;
};

/*!
  \ingroup PkgLCCHSegmentationStage1

  Whether point `i` is a saddle feature point in the sense of the paper's Algorithm 1: its
  concave share (relations at or below minus the planar threshold) is at least
  `minimum_concave_share`, its planar share is below `maximum_planar_share`, and it has convex
  relations. The last condition separates a boundary between parts, where concave relations
  across the crease meet convex ones along each part, from the inside of a cup, which holds
  only concave and planar relations. The defaults are the paper's {0.48, 0.15}.
  \param features the features of stage 1.
  \param i the index of the point.
  \param minimum_concave_share the least share of concave and weak concave relations.
  \param maximum_planar_share the share of planar relations that must not be reached.
  \pre `i < features.number_of_points()`
*/
inline bool is_saddle_feature_point(const Concave_convex_features& features, std::size_t i,
                                    double minimum_concave_share = 0.48,
                                    double maximum_planar_share = 0.15)
{
  return features.concave_share(i) >= minimum_concave_share &&
         features.share(i, Relation_class::planar) < maximum_planar_share &&
         features.convex_share(i) > 0.;
}

/// \cond SKIP_IN_MANUAL
namespace internal {

// The cost of cutting an edge of relation value `relation`, in (0, 1]: exp(-(max(0, -c) / scale)^2),
// 1 across convex and planar relations, near 0 across concave ones (stage 5 and the splitting).
inline double concavity_weight(double relation, double scale)
{
  const double concave = (std::max)(0., -relation);
  const double c = std::isfinite(concave) ? concave / scale : 0.;
  return std::exp(-c * c);
}


// The thresholds must order the classes: 0 < planar <= convex and concave <= -planar.
inline void check_relation_thresholds(const Relation_thresholds& t)
{
  if(!(t.planar > 0.) || !(t.convex >= t.planar) || !(t.concave <= -t.planar) || !std::isfinite(t.convex) ||
     !std::isfinite(t.concave))
    throw Invalid_input_error("relation thresholds must satisfy 0 < planar <= convex and "
                              "concave <= -planar; got planar " + std::to_string(t.planar) +
                              ", convex " + std::to_string(t.convex) + ", concave " +
                              std::to_string(t.concave));
}

inline void check_concave_convex_options(const Concave_convex_options& o)
{
  check_relation_thresholds(o.thresholds);
  if(!(o.reference_number_of_points >= 1.) || !std::isfinite(o.reference_number_of_points))
    throw Invalid_input_error("features.reference_number_of_points must be finite and at least 1, got " +
                              std::to_string(o.reference_number_of_points));
}

template <typename NamedParameters>
Concave_convex_options concave_convex_options(const NamedParameters& np)
{
  const Concave_convex_options o =
    stage_options(np, [](const auto& options) { return options.features; }, Concave_convex_options());
  check_concave_convex_options(o);
  return o;
}

template <typename ConcurrencyTag>
Concave_convex_features compute_features(const Neighborhood_graph& graph, const std::vector<Vector>& normals,
                                         const Concave_convex_options& options)
{
  const std::vector<Point>& points = graph.points();
  const Relation_thresholds& thresholds = options.thresholds;
  const Relation_normalization normalization = options.normalization;
  const double reference_number_of_points = options.reference_number_of_points;
  typedef Concave_convex_features::Histogram Histogram;
  const std::size_t n = points.size();
  CGAL_precondition(graph.number_of_points() == n && normals.size() == n);
  double reference_spacing = graph.mean_spacing();
  if(normalization == Relation_normalization::reference_density)
    reference_spacing *= std::sqrt(double(n) / (std::max)(1., reference_number_of_points));
  std::vector<float> relations(graph.number_of_entries());
  std::vector<Relation_class> classes(graph.number_of_entries());
  std::vector<Histogram> histograms(n);

  std::vector<std::size_t> indices(n);
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  CGAL::for_each<ConcurrencyTag>(indices, [&](std::size_t i) {
    Histogram h;
    h.fill(0.f);
    std::size_t defined = 0;
    for(std::size_t e = graph.entry_begin(i); e < graph.entry_end(i); ++e)
    {
      const std::size_t j = graph.target(e);
      const Vector d = points[i] - points[j];
      const double length = std::sqrt(d.squared_length());
      double c = std::numeric_limits<double>::quiet_NaN();
      if(length > 0.)
      {
        c = ((normals[i] - normals[j]) * d) / length;
        if(normalization != Relation_normalization::none)
          c *= reference_spacing / length;
      }
      const Relation_class cls = thresholds.classify(c);
      relations[e] = float(c);
      classes[e] = cls;
      if(cls != Relation_class::undefined)
      {
        h[std::size_t(cls)] += 1.f;
        ++defined;
      }
    }
    if(defined > 0)
      for(float& share : h)
        share /= float(defined);
    histograms[i] = h;
    return true;
  });
  return Concave_convex_features(std::move(relations), std::move(classes), std::move(histograms),
                                 thresholds);
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationStage1

  Computes stage 1 of the method: the relation value and class of every edge of `graph`
  and the local concave-convex histogram of every point.

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
          `CGAL::Parallel_if_available_tag` (the default); the result does not depend on it.
  \tparam PointRange a model of `ConstRange`; the value type of its iterator is the key type of
          `normal_map`.
  \tparam NamedParameters a sequence of \ref PkgLCCHSegmentationNamedParameters "named parameters".

  \param points the input points, with outward normals (see `estimate_normals()`).
  \param graph the neighborhood graph of `points` (see `build_neighborhood_graph()`), whose
         positions it reads.
  \param np named parameters among the following ones:
  \cgalNamedParamsBegin
    \cgalParamNBegin{normal_map}
      \cgalParamDescription{a property map associating outward normals to the elements of `points`}
      \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of the
                     iterator of `PointRange` and whose value type is the `Vector_3` of a CGAL kernel}
      \cgalParamDefault{the normal map of a `CGAL::Point_set_3`; required for other ranges}
      \cgalParamExtra{normals need not be unit: they are normalized; a zero normal is an error}
    \cgalParamNEnd
    \cgalParamNBegin{segmentation_options}
      \cgalParamDescription{the settings of the stages; this function reads `Segmentation_options::features`}
      \cgalParamType{`Segmentation_options`} \cgalParamDefault{`Segmentation_options()`}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{unused: the features are computed in double precision; only the type
                            matters (see \ref PkgLCCHSegmentationNamedParameters)}
      \cgalParamType{a model of `Kernel`}
      \cgalParamDefault{the kernel of the value type of `point_map`, a named parameter that this
                        function does not otherwise read}
      \cgalParamExtra{over a range whose elements are not CGAL points (indices), give
                      `point_map` or `geom_traits`, or the default does not exist}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \return the relation value and class of every entry of `graph` and the histogram of every point.

  \throws Invalid_input_error if a `CGAL::Point_set_3` has no normal map, a normal is zero or
          not finite, the graph does not have as many points as the range, or a setting of
          `Concave_convex_options` is out of its range (thresholds that do not order the classes,
          a reference number of points below 1).
*/
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters>
Concave_convex_features compute_concave_convex_features(const PointRange& points,
                                                        const Neighborhood_graph& graph,
                                                        const NamedParameters& np = parameters::default_values())
{
  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  CGAL_static_assertion_msg(NP_helper::has_normal_map(),
                            "compute_concave_convex_features() needs a normal_map");
  return internal::compute_features<ConcurrencyTag>(graph, internal::normals_of_graph_points(points, graph, np),
                                                    internal::concave_convex_options(np));
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_CONCAVE_CONVEX_FEATURES_H
