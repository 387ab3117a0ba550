// Princeton Segmentation Benchmark runner: our method, "lcch", the package's whole pipeline with
// its defaults, or with --param key=value overrides: the names of
// CGAL::LCCH_segmentation::option_names() (the settings of Segmentation_options), the pipeline's
// named parameters number_of_neighbors, granularity, simplification_size and last_stage, and
// mesh_refinement.refine_borders, .smoothness and .concavity_angle (Mesh_refinement_options).
//
// - On the clean run it is what a user with a mesh gets: CGAL::LCCH_segmentation::segment_mesh()
//   on a CGAL::Surface_mesh built from the OFF faces in order, with --points samples from the
//   runner's seed of the model, so it samples the very points the peers get (and estimates
//   their normals) and takes the labels back to the faces itself. A face that Surface_mesh
//   refuses (a non-manifold configuration) gets the label of the accepted face whose centroid
//   is nearest.
// - On a --corrupt condition, where the points are no longer samples of the faces, it is
//   segment_point_set() on the corrupted points, and the runner takes the labels to the faces.
#ifndef LCCH_PSB_LCCH_METHOD_H
#define LCCH_PSB_LCCH_METHOD_H

#include "psb/label_transfer.h"
#include "psb/mesh.h"
#include "psb/methods.h"
#include "psb/surface_mesh.h"

#include <CGAL/LCCH_segmentation/segment_mesh.h>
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

/// The --param pairs of "lcch", read.
struct Lcch_parameters {
  CGAL::LCCH_segmentation::Segmentation_options options;
  CGAL::LCCH_segmentation::Mesh_refinement_options refinement;
  int neighbors = 16;
  int simplification_size = int(CGAL::LCCH_segmentation::default_simplification_size);
  int last_stage = 5;
  double granularity = 0.5;
};

inline Lcch_parameters read_lcch_parameters(const Method_parameters& params) {
  namespace LS = CGAL::LCCH_segmentation;
  Lcch_parameters p;
  const auto number = [&](const std::string& key, const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0')
      throw std::invalid_argument("lcch: parameter " + key + " expects a number, got '" + text + "'");
    return v;
  };
  for (const auto& kv : params) {
    if (kv.first == "number_of_neighbors") p.neighbors = int(number(kv.first, kv.second));
    else if (kv.first == "simplification_size") p.simplification_size = int(number(kv.first, kv.second));
    else if (kv.first == "last_stage") p.last_stage = int(number(kv.first, kv.second));
    else if (kv.first == "granularity") p.granularity = number(kv.first, kv.second);
    else if (kv.first == "mesh_refinement.smoothness") p.refinement.smoothness = number(kv.first, kv.second);
    else if (kv.first == "mesh_refinement.concavity_angle") p.refinement.concavity_angle = number(kv.first, kv.second);
    else if (kv.first == "mesh_refinement.refine_borders") {
      if (kv.second != "true" && kv.second != "false")
        throw std::invalid_argument("lcch: parameter " + kv.first + " expects true or false, got '" + kv.second + "'");
      p.refinement.refine_borders = kv.second == "true";
    } else {
      try {
        LS::set_option(p.options, kv.first, kv.second);  // throws on an unknown name
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("lcch: ") + e.what());
      }
    }
  }
  return p;
}

/// The pipeline's named parameters from `p`, the report going to `report`.
inline auto lcch_named_parameters(const Lcch_parameters& p, CGAL::LCCH_segmentation::Segmentation_report* report) {
  namespace LP = CGAL::LCCH_segmentation::parameters;
  return LP::combine(LP::number_of_neighbors(p.neighbors), LP::segmentation_options(p.options),
                     LP::granularity(p.granularity), LP::simplification_size(p.simplification_size),
                     LP::last_stage(p.last_stage), LP::segmentation_report(report));
}

inline void add_report_times(const CGAL::LCCH_segmentation::Segmentation_report& report, Stage_times& times) {
  namespace LS = CGAL::LCCH_segmentation;
  for (std::size_t s = 0; s < report.seconds.size(); ++s)
    times.add(std::string("stage") + std::to_string(s) + "_" + LS::Segmentation_report::stage_names[s],
              report.seconds[s]);
}

/// "lcch" on points: segment_point_set() (the --corrupt conditions).
struct Lcch_method : Point_method {
  std::vector<int> segment(const Point_list& points, const Point_list* normals, const Method_parameters& params,
                           Stage_times& times) override {
    namespace LS = CGAL::LCCH_segmentation;
    typedef CGAL::Simple_cartesian<double> K;
    typedef std::pair<K::Point_3, K::Vector_3> Pwn;
    const Lcch_parameters p = read_lcch_parameters(params);

    std::vector<Pwn> pwn(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      pwn[i].first = K::Point_3(points[i][0], points[i][1], points[i][2]);
      if (normals) pwn[i].second = K::Vector_3((*normals)[i][0], (*normals)[i][1], (*normals)[i][2]);
    }
    std::vector<int> labels(points.size(), -1);
    std::vector<std::size_t> indices(points.size());
    for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = i;
    LS::Segmentation_report report;
    const auto np = lcch_named_parameters(p, &report);
    // An index range with maps into the copy: the labels land in `labels` by index.
    if (normals)
      LS::segment_point_set(indices, CGAL::make_property_map(labels),
                            LS::parameters::combine(CGAL::parameters::point_map(Lcch_point_map<Pwn>{&pwn})
                                                        .normal_map(Lcch_normal_map<Pwn>{&pwn}),
                                                    np));
    else
      LS::segment_point_set(indices, CGAL::make_property_map(labels),
                            LS::parameters::combine(CGAL::parameters::point_map(Lcch_point_map<Pwn>{&pwn}), np));
    add_report_times(report, times);
    return labels;
  }
  bool takes_parameters() const override { return true; }
};

/// "lcch" on the mesh: segment_mesh() (the clean run).
struct Lcch_mesh_method : Mesh_method {
  std::vector<int> segment(const Mesh& mesh, const Mesh_run& run, Stage_times& times) override {
    namespace LS = CGAL::LCCH_segmentation;
    namespace LP = CGAL::LCCH_segmentation::parameters;
    typedef CGAL::Simple_cartesian<double> K;
    const Lcch_parameters p = read_lcch_parameters(run.params);

    auto sm = to_surface_mesh<K::Point_3>(mesh, "lcch");
    auto segments = sm.mesh.add_property_map<Psb_surface_mesh<K::Point_3>::Face, std::size_t>("f:segment", 0).first;
    LS::Segmentation_report report;
    LS::segment_mesh(sm.mesh, segments,
                     LP::combine(lcch_named_parameters(p, &report),
                                 LP::number_of_samples(run.points), LP::random_seed(run.sampling_seed),
                                 LP::mesh_refinement_options(p.refinement)));
    add_report_times(report, times);
    return off_face_labels(mesh, sm, segments);
  }
  bool takes_parameters() const override { return true; }
};

inline std::unique_ptr<Point_method> make_lcch_method() { return std::make_unique<Lcch_method>(); }
inline std::unique_ptr<Mesh_method> make_lcch_mesh_method() { return std::make_unique<Lcch_mesh_method>(); }

}  // namespace psb

#endif  // LCCH_PSB_LCCH_METHOD_H
