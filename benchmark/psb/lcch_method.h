// Princeton Segmentation Benchmark runner: our method, "lcch", the package's whole pipeline
// (CGAL::LCCH_segmentation::segment_point_set) with its defaults, or with --param key=value
// overrides of the parameters listed in `known_keys` below.
#ifndef LCCH_PSB_LCCH_METHOD_H
#define LCCH_PSB_LCCH_METHOD_H

#include "psb/methods.h"

#include <CGAL/LCCH_segmentation/segment_point_set.h>

#include <CGAL/Simple_cartesian.h>

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace psb {

// Read-only maps from an index to the point or normal of a vector of (point, normal) pairs.
template <typename Pwn>
struct Lcch_point_map {
  typedef std::size_t key_type;
  typedef typename Pwn::first_type value_type;
  typedef const value_type& reference;
  typedef boost::readable_property_map_tag category;
  const std::vector<Pwn>* data;
  friend reference get(const Lcch_point_map& m, std::size_t i) { return (*m.data)[i].first; }
};
template <typename Pwn>
struct Lcch_normal_map {
  typedef std::size_t key_type;
  typedef typename Pwn::second_type value_type;
  typedef const value_type& reference;
  typedef boost::readable_property_map_tag category;
  const std::vector<Pwn>* data;
  friend reference get(const Lcch_normal_map& m, std::size_t i) { return (*m.data)[i].second; }
};

/// True while "lcch" is a placeholder (the runner warns when it runs it).
constexpr bool lcch_method_is_placeholder = false;

struct Lcch_method : Point_method {
  std::vector<int> segment(const Point_list& points, const Point_list* normals, const Method_parameters& params,
                           Stage_times& times) override {
    namespace LS = CGAL::LCCH_segmentation;
    namespace LP = CGAL::LCCH_segmentation::parameters;
    typedef CGAL::Simple_cartesian<double> K;
    typedef std::pair<K::Point_3, K::Vector_3> Pwn;

    const std::vector<std::string> known_keys = {
      "number_of_neighbors", "planar_threshold", "convex_threshold", "concave_threshold",
      "relation_normalization", "reference_number_of_points", "saddle_concave_share", "saddle_planar_share", "planar_share", "maximum_planar_angle", "convex_share", "maximum_growth_concave_share",
      "weak_concave_share", "merging_error_floor", "merging_error_ceiling", "merging_noise_factor",
      "sdf_merging_threshold", "sdf_maximum_concave_border_share", "sdf_minimum_convex_border_share", "sdf_minimum_neck", "sdf_maximum_convex_thickness_ratio", "sdf_number_of_rays", "sdf_sample_stride",
      "graph_cut_band_rings", "graph_cut_smoothness", "graph_cut_concavity_scale", "graph_cut_data_cap", "minimum_segment_size", "graph_cut_sdf_weight", "graph_cut_sdf_ratio", "graph_cut_rounds",
      "split_segments", "split_between_rounds", "split_maximum_normalized_cut", "split_minimum_part_share", "split_minimum_convex_share",
      "split_neck_maximum_normalized_cut", "split_neck_maximum_ratio", "split_protrusion_maximum_normalized_cut",
      "split_protrusion_maximum_part_share",
      "split_protrusion_maximum_root_weight", "merge_segments", "merge_minimum_normalized_cut",
      "merge_minimum_part_normalized_cut", "merge_maximum_sdf_ratio", "merge_relaxed_minimum_segments",
      "merge_relaxed_minimum_normalized_cut", "merge_like_thickness_ratio", "merge_like_minimum_part_normalized_cut",
      "merge_like_minimum_border_weight", "simplification_size", "simplification_method",
      "last_stage"};
    for (const auto& kv : params) {
      bool known = false;
      for (const auto& key : known_keys) known = known || key == kv.first;
      if (!known) throw std::invalid_argument("lcch: unknown parameter '" + kv.first + "'");
    }
    // Defaults come from the package's own option structs, so they cannot drift.
    const LS::Relation_thresholds relation;
    const LS::Semantic_clustering_options clustering;
    const LS::Variational_merging_options merging;
    const LS::Sdf_merging_options sdf_merging;
    const LS::Graph_cut_options graph_cut;
    const LS::Concave_split_options split;
    const LS::Weak_cut_merging_options weak_merge;
    const auto number = [&](const std::string& key, double fallback) {
      auto it = params.find(key);
      if (it == params.end()) return fallback;
      char* end = nullptr;
      const double v = std::strtod(it->second.c_str(), &end);
      if (end == it->second.c_str() || *end != '\0')
        throw std::invalid_argument("lcch: parameter " + key + " expects a number, got '" + it->second + "'");
      return v;
    };
    // The enum options by name, through the package's own parsers (their errors list the names).
    const auto option = [&](const std::string& key, auto from_string, auto fallback) {
      auto it = params.find(key);
      if (it == params.end()) return fallback;
      try {
        return from_string(it->second);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("lcch: parameter " + key + ": " + e.what());
      }
    };
    const LS::Relation_normalization normalization =
      option("relation_normalization", LS::relation_normalization_from_string, LS::Relation_normalization::none);
    const LS::Simplification_method simplification =
      option("simplification_method", LS::simplification_method_from_string, LS::Simplification_method::random);

    std::vector<Pwn> pwn(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      pwn[i].first = K::Point_3(points[i][0], points[i][1], points[i][2]);
      if (normals) pwn[i].second = K::Vector_3((*normals)[i][0], (*normals)[i][1], (*normals)[i][2]);
    }
    std::vector<int> labels(points.size(), -1);
    std::vector<std::size_t> indices(points.size());
    for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = i;
    LS::Segmentation_report report;
    const auto np = LP::combine(
      LP::number_of_neighbors(int(number("number_of_neighbors", 16))),
      LP::planar_threshold(number("planar_threshold", relation.planar)),
      LP::convex_threshold(number("convex_threshold", relation.convex)),
      LP::concave_threshold(number("concave_threshold", relation.concave)),
      LP::relation_normalization(normalization),
      LP::reference_number_of_points(number("reference_number_of_points", 5000.)),
      LP::saddle_concave_share(number("saddle_concave_share", clustering.saddle_concave_share)),
      LP::saddle_planar_share(number("saddle_planar_share", clustering.saddle_planar_share)),
      LP::planar_share(number("planar_share", clustering.planar_share)),
      LP::maximum_planar_angle(number("maximum_planar_angle", clustering.maximum_planar_angle)),
      LP::convex_share(number("convex_share", clustering.convex_share)),
      LP::maximum_growth_concave_share(number("maximum_growth_concave_share", clustering.maximum_growth_concave_share)),
      LP::weak_concave_share(number("weak_concave_share", clustering.weak_concave_share)),
      LP::merging_error_floor(number("merging_error_floor", merging.error_floor)),
      LP::merging_error_ceiling(number("merging_error_ceiling", merging.error_ceiling)),
      LP::merging_noise_factor(number("merging_noise_factor", merging.noise_factor)),
      LP::sdf_merging_threshold(number("sdf_merging_threshold", sdf_merging.threshold)),
      LP::sdf_maximum_concave_border_share(number("sdf_maximum_concave_border_share", sdf_merging.maximum_concave_border_share)),
      LP::sdf_minimum_convex_border_share(number("sdf_minimum_convex_border_share", sdf_merging.minimum_convex_border_share)),
      LP::sdf_minimum_neck(number("sdf_minimum_neck", sdf_merging.minimum_neck)),
      LP::sdf_maximum_convex_thickness_ratio(
        number("sdf_maximum_convex_thickness_ratio", sdf_merging.maximum_convex_thickness_ratio)),
      LP::sdf_number_of_rays(int(number("sdf_number_of_rays", double(LS::pipeline_sdf_number_of_rays)))),
      LP::sdf_sample_stride(int(number("sdf_sample_stride", double(LS::pipeline_sdf_sample_stride)))),
      LP::graph_cut_band_rings(int(number("graph_cut_band_rings", double(graph_cut.band_rings)))),
      LP::graph_cut_smoothness(number("graph_cut_smoothness", graph_cut.smoothness)),
      LP::graph_cut_concavity_scale(number("graph_cut_concavity_scale", graph_cut.concavity_scale)),
      LP::graph_cut_data_cap(number("graph_cut_data_cap", graph_cut.data_cap)),
      LP::minimum_segment_size(int(number("minimum_segment_size", double(graph_cut.minimum_segment_size)))),
      LP::graph_cut_sdf_weight(number("graph_cut_sdf_weight", graph_cut.sdf_weight)),
      LP::graph_cut_sdf_ratio(number("graph_cut_sdf_ratio", graph_cut.sdf_ratio)),
      LP::graph_cut_rounds(int(number("graph_cut_rounds", double(graph_cut.rounds)))),
      LP::split_segments(number("split_segments", split.enabled ? 1. : 0.) != 0.),
      LP::split_between_rounds(number("split_between_rounds", split.between_rounds ? 1. : 0.) != 0.),
      LP::split_maximum_normalized_cut(number("split_maximum_normalized_cut", split.maximum_normalized_cut)),
      LP::split_minimum_part_share(number("split_minimum_part_share", split.minimum_part_share)),
      LP::split_minimum_convex_share(number("split_minimum_convex_share", split.minimum_convex_share)),
      LP::split_neck_maximum_normalized_cut(number("split_neck_maximum_normalized_cut", split.neck_maximum_normalized_cut)),
      LP::split_neck_maximum_ratio(number("split_neck_maximum_ratio", split.neck_maximum_ratio)),
      LP::split_protrusion_maximum_normalized_cut(
        number("split_protrusion_maximum_normalized_cut", split.protrusion_maximum_normalized_cut)),
      LP::split_protrusion_maximum_part_share(
        number("split_protrusion_maximum_part_share", split.protrusion_maximum_part_share)),
      LP::split_protrusion_maximum_root_weight(
        number("split_protrusion_maximum_root_weight", split.protrusion_maximum_root_weight)),
      LP::merge_segments(number("merge_segments", weak_merge.enabled ? 1. : 0.) != 0.),
      LP::merge_minimum_normalized_cut(number("merge_minimum_normalized_cut", weak_merge.minimum_normalized_cut)),
      LP::merge_minimum_part_normalized_cut(
        number("merge_minimum_part_normalized_cut", weak_merge.minimum_part_normalized_cut)),
      LP::merge_maximum_sdf_ratio(number("merge_maximum_sdf_ratio", weak_merge.maximum_sdf_ratio)),
      LP::merge_relaxed_minimum_segments(
        int(number("merge_relaxed_minimum_segments", double(weak_merge.relaxed_minimum_segments)))),
      LP::merge_relaxed_minimum_normalized_cut(
        number("merge_relaxed_minimum_normalized_cut", weak_merge.relaxed_minimum_normalized_cut)),
      LP::merge_like_thickness_ratio(number("merge_like_thickness_ratio", weak_merge.like_thickness_ratio)),
      LP::merge_like_minimum_part_normalized_cut(
        number("merge_like_minimum_part_normalized_cut", weak_merge.like_minimum_part_normalized_cut)),
      LP::merge_like_minimum_border_weight(
        number("merge_like_minimum_border_weight", weak_merge.like_minimum_border_weight)),
      LP::simplification_size(int(number("simplification_size", double(LS::default_simplification_size)))),
      LP::simplification_method(simplification),
      LP::last_stage(int(number("last_stage", 5))), LP::segmentation_report(&report));
    // An index range with maps into the copy: the labels land in `labels` by index.
    if (normals)
      LS::segment_point_set(indices, CGAL::make_property_map(labels),
                            LP::combine(CGAL::parameters::point_map(Lcch_point_map<Pwn>{&pwn})
                                          .normal_map(Lcch_normal_map<Pwn>{&pwn}),
                                        np));
    else
      LS::segment_point_set(indices, CGAL::make_property_map(labels),
                            LP::combine(CGAL::parameters::point_map(Lcch_point_map<Pwn>{&pwn}), np));
    for (std::size_t s = 0; s < report.seconds.size(); ++s)
      times.add(std::string("stage") + std::to_string(s) + "_" + LS::Segmentation_report::stage_names[s],
                report.seconds[s]);
    return labels;
  }
  bool takes_parameters() const override { return true; }
};

inline std::unique_ptr<Point_method> make_lcch_method() { return std::make_unique<Lcch_method>(); }

}  // namespace psb

#endif  // LCCH_PSB_LCCH_METHOD_H
