// Princeton Segmentation Benchmark runner: our method, "lcch", the package's whole pipeline
// (CGAL::LCCH_segmentation::segment_point_set) with its defaults, or with --param key=value
// overrides: the names of CGAL::LCCH_segmentation::option_names() (the settings of
// Segmentation_options) and the pipeline's named parameters number_of_neighbors, granularity,
// simplification_size and last_stage.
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

    // The settings of Segmentation_options by their own names (LS::option_names()), and the
    // pipeline's named parameters.
    LS::Segmentation_options options;
    int neighbors = 16, simplification_size = int(LS::default_simplification_size), last_stage = 5;
    double granularity = 0.5;
    const auto number = [&](const std::string& key, const std::string& text) {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0')
        throw std::invalid_argument("lcch: parameter " + key + " expects a number, got '" + text + "'");
      return v;
    };
    for (const auto& kv : params) {
      if (kv.first == "number_of_neighbors") neighbors = int(number(kv.first, kv.second));
      else if (kv.first == "simplification_size") simplification_size = int(number(kv.first, kv.second));
      else if (kv.first == "last_stage") last_stage = int(number(kv.first, kv.second));
      else if (kv.first == "granularity") granularity = number(kv.first, kv.second);
      else {
        try {
          LS::set_option(options, kv.first, kv.second);  // throws on an unknown name
        } catch (const std::invalid_argument& e) {
          throw std::invalid_argument(std::string("lcch: ") + e.what());
        }
      }
    }

    std::vector<Pwn> pwn(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      pwn[i].first = K::Point_3(points[i][0], points[i][1], points[i][2]);
      if (normals) pwn[i].second = K::Vector_3((*normals)[i][0], (*normals)[i][1], (*normals)[i][2]);
    }
    std::vector<int> labels(points.size(), -1);
    std::vector<std::size_t> indices(points.size());
    for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = i;
    LS::Segmentation_report report;
    const auto np = LP::combine(LP::number_of_neighbors(neighbors), LP::segmentation_options(options),
                                LP::granularity(granularity), LP::simplification_size(simplification_size),
                                LP::last_stage(last_stage), LP::segmentation_report(&report));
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
