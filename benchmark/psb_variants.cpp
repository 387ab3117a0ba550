// psb_variants: many variants of lcch's settings on the Princeton benchmark, the costly stages
// computed once per model for all variants that share their settings (a research tool for the
// parameter study; psb_benchmark is the reference and gives the same labels).
//
//   psb_variants --data DIR [--data DIR]... --variants FILE --out ROOT [--seed S] [--points N]
//                [--models SEL] [--threads T]
//
// FILE holds one variant a line: a name, then settings `name=value` (the names of
// CGAL::LCCH_segmentation::option_names(), and `granularity`); `#` starts a comment. Every
// model is sampled as psb_benchmark samples it (--points, --seed); its working cloud, stages 0
// and 1 and its shape diameters are computed once per distinct set of their settings, the other
// stages per variant. ROOT/<name>/results.csv holds the rows of method lcch and of Human, in
// psb_benchmark's format (no .seg files, no times), for psb_folds.

#include "psb/command_line.h"
#include "psb/dataset.h"
#include "psb/evaluate.h"
#include "psb/label_transfer.h"
#include "psb/results.h"
#include "psb/sampling.h"

#include <CGAL/LCCH_segmentation/segment_point_set.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace LS = CGAL::LCCH_segmentation;
namespace LI = CGAL::LCCH_segmentation::internal;

namespace {

struct Variant {
  std::string name;
  LS::Segmentation_options options;  // at its granularity
  std::string key_01, key_sdf;       // the settings of stages 0 and 1, and of the shape diameters
};

bool starts_with(const std::string& s, const char* prefix) { return s.compare(0, std::string(prefix).size(), prefix) == 0; }

std::vector<Variant> read_variants(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open '" + path + "'");
  std::vector<Variant> variants;
  std::string line;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    Variant v;
    if (!(words >> v.name)) continue;
    double granularity = 0.5;
    for (std::string kv; words >> kv;) {
      const std::size_t eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) throw std::invalid_argument(v.name + ": expected name=value, got '" + kv + "'");
      if (kv.substr(0, eq) == "granularity")
        granularity = std::stod(kv.substr(eq + 1));
      else
        LS::set_option(v.options, kv.substr(0, eq), kv.substr(eq + 1));
    }
    LS::apply_granularity(v.options, granularity);
    LI::check_segmentation_options(v.options);
    for (const std::string& name : LS::option_names()) {
      const std::string setting = name + "=" + LS::option_value(v.options, name) + ";";
      if (starts_with(name, "sdf.")) v.key_sdf += setting;
      else if (starts_with(name, "features.") || name == "number_of_normal_neighbors" || name == "simplification_method")
        v.key_01 += setting;
    }
    for (const auto& w : variants)
      if (w.name == v.name) throw std::invalid_argument("variant '" + v.name + "' given twice");
    variants.push_back(std::move(v));
  }
  if (variants.empty()) throw std::invalid_argument("'" + path + "' holds no variant");
  return variants;
}

// The labels of every variant on one model's samples, as segment_point_set() gives them: stages 0
// and 1 once per distinct setting of theirs, the shape diameters once per distinct setting of
// theirs, the rest per variant.
std::vector<std::vector<int>> segment_variants(const psb::Samples& samples, const std::vector<Variant>& variants) {
  typedef CGAL::Parallel_if_available_tag Tag;
  std::vector<LI::Point> points;
  for (const auto& p : samples.points) points.emplace_back(p[0], p[1], p[2]);
  const std::size_t k = 16;
  std::vector<std::vector<int>> labels(variants.size());
  std::map<std::string, std::vector<std::size_t>> groups;
  for (std::size_t v = 0; v < variants.size(); ++v) groups[variants[v].key_01].push_back(v);
  for (const auto& group : groups) {
    const LS::Segmentation_options& first = variants[group.second.front()].options;
    LS::Segmentation_report report;
    const LI::Working_cloud cloud =
        LI::working_cloud<Tag>(points, {}, k, LS::default_simplification_size, first, report);
    const std::vector<LI::Point>& pts = cloud.points;
    const LS::Neighborhood_graph graph = LI::build_neighborhood_graph<Tag>(pts, k);
    std::vector<LI::Vector> normals;
    LI::estimate_normals<Tag>(graph, LI::number_of_normal_neighbors(first.number_of_normal_neighbors, k), normals);
    const LS::Concave_convex_features features = LI::compute_features<Tag>(graph, normals, first.features);
    std::map<std::string, std::vector<double>> sdf_of;
    for (std::size_t v : group.second) {
      const LS::Segmentation_options& o = variants[v].options;
      LS::Regions regions = LS::semantic_clustering(graph, features, o.clustering);
      LS::variational_merging(graph, regions, o.variational_merging);
      std::vector<double>& sdf = sdf_of[variants[v].key_sdf];
      if (sdf.empty()) LI::shape_diameter_function<Tag>(graph, normals, o.sdf, sdf);
      LS::merge_regions_by_sdf(graph, features, sdf, regions, o.sdf_merging);
      LS::split_at_concave_cuts(graph, features, regions, o.splitting);
      const std::vector<std::size_t> segment = LS::refine_segments(graph, features, std::move(regions), sdf, o);
      labels[v].resize(points.size());
      for (std::size_t i = 0; i < points.size(); ++i) labels[v][i] = int(segment[cloud.representative[i]]);
    }
  }
  return labels;
}

}  // namespace

int main(int argc, char** argv) {
  psb::Data_folders data;
  std::string variants_path, out_root, selection = "all";
  std::size_t count = 20000;
  std::uint64_t seed = 1;
  unsigned threads = 1;
  try {
    psb::Arguments args(argc, argv);
    while (args.next()) {
      const std::string& a = args.option();
      if (a == "--data") data.dirs.push_back(args.value());
      else if (a == "--variants") variants_path = args.value();
      else if (a == "--out") out_root = args.value();
      else if (a == "--models") selection = args.value();
      else if (a == "--points") count = std::size_t(args.count());
      else if (a == "--seed") seed = args.count();
      else if (a == "--threads") threads = unsigned(args.count());
      else throw std::invalid_argument("unknown argument '" + a + "'");
    }
    if (data.empty() || variants_path.empty() || out_root.empty())
      throw std::invalid_argument("--data, --variants and --out are required");
    if (count > LS::default_simplification_size)
      throw std::invalid_argument("--points above " + std::to_string(LS::default_simplification_size) +
                                  ": the pipeline would simplify, which this tool does not do");
  } catch (const std::exception& e) {
    std::cerr << "psb_variants: " << e.what() << "\n"
              << "usage: psb_variants --data DIR [--data DIR]... --variants FILE --out ROOT [--seed S] [--points N]\n"
                 "                    [--models SEL] [--threads T]\n";
    return 2;
  }
  try {
    const std::vector<Variant> variants = read_variants(variants_path);
    const std::vector<int> models = psb::select_models(selection, data.models());
    const auto per_model = psb::for_each_model(
        models,
        [&](int model) {
          const psb::ModelData d = psb::load_model(data, model);
          const psb::Samples samples = psb::sample_uniform(d.mesh, count, psb::model_seed(seed, model));
          std::vector<psb::Result_row> rows;
          psb::Result_row human;
          human.model = model;
          human.category = d.category;
          human.method = psb::human_method_name();
          human.scores = psb::score_humans(d);
          human.faces = d.mesh.faces.size();
          rows.push_back(human);
          for (std::vector<int>& labels : segment_variants(samples, variants)) {
            psb::Result_row r = human;
            r.method = "lcch";
            r.points = samples.size();
            psb::fill_unlabelled(samples.points, labels);
            r.scores = psb::score_against_humans(d, psb::transfer_labels_to_faces(d.mesh, samples, labels));
            rows.push_back(std::move(r));
          }
          std::cerr << "." << std::flush;
          return rows;
        },
        threads);
    std::cerr << "\n";
    for (std::size_t v = 0; v < variants.size(); ++v) {
      std::vector<psb::Result_row> rows;
      for (const auto& m : per_model) {
        rows.push_back(m[0]);
        rows.push_back(m[1 + v]);
      }
      const std::filesystem::path dir = std::filesystem::path(out_root) / variants[v].name;
      std::filesystem::create_directories(dir);
      psb::write_results_csv((dir / "results.csv").string(), rows);
    }
    std::cout << models.size() << " models, " << variants.size() << " variants in " << out_root << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "psb_variants: error: " << e.what() << "\n";
    return 1;
  }
}
