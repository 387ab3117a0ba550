// psb_figures: makes every figure of the manual and the README from the project's own code, in
// one run (see doc/LCCH_segmentation/LCCH_segmentation.txt, "Figures"):
//
//   psb_figures --data ../shared/data/psb --out doc/LCCH_segmentation/fig [--work out/figures]
//
//   snowman_segmented.png  the bundled sample data/snowman.ply segmented (README, manual intro)
//   stages.png             one Princeton model after each stage 0..5 (as the paper's Fig. 1),
//                          and each panel alone, stage0.png .. stage5.png
//   psb_grid.png           our segmentation of the first model of every category (its Fig. 8)
//   psb_thumbnails.png     a few of the runner's per-model thumbnails (human beside the methods)
//   psb_fig10.png          the runner's bar charts over all models (its Fig. 10)
//
// The Princeton part runs psb::run_benchmark (the runner of psb_benchmark) with --thumbnails on
// the selected models, with the methods of benchmark/RESULTS.md (the PCL peers when built with
// -DLCCH_WITH_PCL=ON); the working folder keeps its summary.md, results.csv and thumbnails.
// Only renderings of our pipeline's output go into the figure folder, never benchmark data.
#include "psb/runner.h"
#include "psb/thumbnails.h"

#include "render/render_png.h"

#include <CGAL/LCCH_segmentation/concave_convex_features.h>
#include <CGAL/LCCH_segmentation/estimate_normals.h>
#include <CGAL/LCCH_segmentation/io.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/semantic_clustering.h>
#include <CGAL/LCCH_segmentation/segment_point_set.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Real_timer.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#ifndef LCCH_SOURCE_DIR
#define LCCH_SOURCE_DIR "."
#endif

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;

namespace LS = CGAL::LCCH_segmentation;
namespace LP = CGAL::LCCH_segmentation::parameters;

struct Options {
  std::string data = "../shared/data/psb";
  std::string out = "doc/LCCH_segmentation/fig";
  std::string work = "out/figures";
  std::string models = "all";
  std::string snowman = std::string(LCCH_SOURCE_DIR) + "/data/snowman.ply";
  int stages_model = 381;
  std::vector<int> thumbnail_models = {1, 121, 381};
  std::size_t points = 20000;
  unsigned threads = 2;
  bool benchmark = true;  ///< --skip-benchmark: only the figures that need no benchmark run
};

void usage(std::ostream& os) {
  os << "usage: psb_figures [--data DIR] [--out DIR] [--work DIR] [--models SEL] [--stages-model N]\n"
        "                   [--thumbnail-models N1,N2,...] [--threads T] [--snowman FILE.ply]\n"
        "Writes the figures of the manual and README into --out (default doc/LCCH_segmentation/fig):\n"
        "snowman_segmented.png, stages.png, psb_grid.png, psb_thumbnails.png, psb_fig10.png.\n"
        "  --data DIR               Princeton benchmark folder (default ../shared/data/psb)\n"
        "  --work DIR               the benchmark run's folder (default out/figures)\n"
        "  --models SEL             models of the benchmark run (default all; psb_benchmark's syntax)\n"
        "  --stages-model N         the model drawn after each stage (default 381, a four-legged animal)\n"
        "  --thumbnail-models LIST  the runner thumbnails put in psb_thumbnails.png (default 1,121,381)\n"
        "  --threads T              models in parallel in the benchmark run (default 2)\n"
        "  --snowman FILE           the sample of the README picture (default data/snowman.ply)\n"
        "  --skip-benchmark         only snowman_segmented.png and the stage figures (no benchmark run)\n";
}

void write(const std::string& path, const lcch_render::Image& image) {
  psb::write_thumbnail(path, image);
  std::cout << "psb_figures: wrote " << path << " (" << image.width << " x " << image.height << ")\n";
}

// The README's picture: the bundled sample segmented with the defaults, three views.
void snowman_figure(const Options& o) {
  CGAL::Point_set_3<Point> points;
  LS::read_point_set(o.snowman, points);
  auto label = points.add_property_map<int>("segment", -1).first;
  LS::Segmentation_report report;
  const std::size_t k = LS::segment_point_set(points, label, LP::segmentation_report(&report));
  std::vector<std::array<double, 3>> xyz, normals;
  std::vector<int> labels;
  for (auto it = points.begin(); it != points.end(); ++it) {
    const Point& p = points.point(*it);
    xyz.push_back({p.x(), p.y(), p.z()});
    if (points.has_normal_map()) {
      const Vector& n = points.normal(*it);
      normals.push_back({n.x(), n.y(), n.z()});
    }
    labels.push_back(label[*it]);
  }
  lcch_render::Render_options ro;
  ro.width = ro.height = 320;
  ro.views = {lcch_render::front_view(), lcch_render::three_quarter_view(), lcch_render::top_view()};
  ro.legend = true;
  ro.title = "snowman.ply: " + std::to_string(k) + " segments";
  lcch_render::Image image;
  std::string error;
  if (!lcch_render::render_points_image(xyz, normals.empty() ? nullptr : &normals, labels, ro, image, &error))
    throw std::runtime_error(error);
  write((std::filesystem::path(o.out) / "snowman_segmented.png").string(), image);
}

// Stage 1 drawn as the class of each point: saddle feature points, then the dominant relation.
std::vector<int> feature_labels(const LS::Concave_convex_features& f) {
  std::vector<int> labels(f.number_of_points(), -1);
  const LS::Semantic_clustering_options clustering;  // the saddle thresholds of the pipeline
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (LS::is_saddle_feature_point(f, i, clustering.saddle_concave_share, clustering.saddle_planar_share))
      labels[i] = 0;  // red
    else {
      const double planar = f.share(i, LS::Relation_class::planar);
      const double convex = f.convex_share(i), concave = f.concave_share(i);
      if (planar >= convex && planar >= concave) labels[i] = 3;  // yellow
      else if (convex >= concave) labels[i] = 1;                 // green
      else labels[i] = 2;                                        // blue
    }
  }
  return labels;
}

// As the paper's Fig. 1: one model, the points after each stage, colours matched to the last.
void stages_figure(const Options& o) {
  const psb::ModelData data = psb::load_model(o.data, o.stages_model);
  const psb::Samples samples = psb::sample_uniform(data.mesh, o.points, psb::model_seed(1, o.stages_model));
  CGAL::Point_set_3<Point> cloud;
  for (const auto& p : samples.points) cloud.insert(Point(p[0], p[1], p[2]));
  LS::estimate_normals(cloud);  // adds the normal map; the stages below reuse these normals
  const LS::Neighborhood_graph graph = LS::build_neighborhood_graph(cloud);
  const LS::Concave_convex_features features = LS::compute_concave_convex_features(cloud, graph);

  std::vector<std::vector<int>> stage_labels;  // stages 2..5
  std::vector<std::size_t> counts;
  auto label = cloud.add_property_map<int>("segment", -1).first;
  for (int stage = 2; stage <= 5; ++stage) {
    const std::size_t k = LS::segment_point_set(cloud, label, LP::last_stage(stage));
    std::vector<int> labels;
    for (auto it = cloud.begin(); it != cloud.end(); ++it) labels.push_back(label[*it]);
    stage_labels.push_back(labels);
    counts.push_back(k);
  }
  const std::vector<double> unit(cloud.size(), 1.0);
  for (std::size_t s = 0; s + 1 < stage_labels.size(); ++s)
    stage_labels[s] = psb::match_colors(stage_labels[s], stage_labels.back(), unit);
  std::vector<std::array<double, 3>> xyz, normals;
  for (auto it = cloud.begin(); it != cloud.end(); ++it) {
    const Point& p = cloud.point(*it);
    const Vector& n = cloud.normal(*it);
    xyz.push_back({p.x(), p.y(), p.z()});
    normals.push_back({n.x(), n.y(), n.z()});
  }

  int up_axis = 2;
  const lcch_render::View view = psb::thumbnail_view(data.mesh, up_axis);
  const std::vector<std::pair<std::string, std::vector<int>>> panels = {
      {"0: points, normals", std::vector<int>()},
      {"1: LCCH (saddle red)", feature_labels(features)},
      {"2: clustering, " + std::to_string(counts[0]), stage_labels[0]},
      {"3: quadric merge, " + std::to_string(counts[1]), stage_labels[1]},
      {"4: SDF merge, " + std::to_string(counts[2]), stage_labels[2]},
      {"5: graph cut, " + std::to_string(counts[3]), stage_labels[3]}};
  std::vector<lcch_render::Image> images;
  for (const auto& [title, labels] : panels) {
    lcch_render::Render_options ro;
    ro.width = ro.height = 250;
    ro.views = {view};
    ro.up_axis = up_axis;
    ro.title = title;
    ro.title_scale = 1;
    ro.margin = 0.03;
    lcch_render::Image image;
    std::string error;
    if (!lcch_render::render_points_image(xyz, &normals, labels, ro, image, &error)) throw std::runtime_error(error);
    // One file per stage for the manual's stage sections, and all six together.
    write((std::filesystem::path(o.out) / ("stage" + std::to_string(images.size()) + ".png")).string(), image);
    images.push_back(std::move(image));
  }
  write((std::filesystem::path(o.out) / "stages.png").string(), psb::tile_images(images, 3, 4));
}

// The runner on the selection, with thumbnails; then the grid, the thumbnails and the charts.
void benchmark_figures(const Options& o) {
  psb::Runner_options r;
  r.data = psb::Data_folders(o.data);
  r.out_dir = o.work;
  r.models = o.models;
  r.points = o.points;
  r.seed = 1;
  r.methods = {"lcch", "cgal_sdf"};
#ifdef LCCH_HAVE_PCL
  r.methods.push_back("pcl_lccp");
  r.methods.push_back("pcl_cpc");
#endif
  r.methods.push_back("one_segment");
  r.threads = o.threads;
  r.thumbnails = true;
  r.terminal = 0;
  r.command_line = "psb_figures (psb::run_benchmark with --thumbnails)";
  const psb::Run_result run = psb::run_benchmark(r);
  std::cout << "psb_figures: benchmark run on " << run.models.size() << " models in "
            << psb::Progress::duration(run.wall_seconds) << ", " << run.failures << " failed runs; "
            << o.work << "/summary.md\n";
  psb::print_overall(std::cout, run.rows);

  // Fig. 8: the first model of every category present, our labels matched to the first human's.
  std::vector<lcch_render::Image> cells;
  std::string last_category;
  for (int model : run.models) {
    const std::string category = psb::category_of(model);
    if (category == last_category) continue;
    last_category = category;
    const psb::ModelData data = psb::load_model(o.data, model);
    const std::string seg = psb::seg_path(o.work, "lcch", model);
    if (!std::filesystem::exists(seg)) continue;
    const std::vector<int> labels = psb::read_seg(seg, data.mesh.faces.size());
    std::vector<int> reference;
    if (!data.humans.empty()) reference = data.humans.front().labels;
    cells.push_back(psb::render_thumbnail(data.mesh, {{category + " " + std::to_string(model), labels}}, reference, 200));
  }
  if (!cells.empty()) write((std::filesystem::path(o.out) / "psb_grid.png").string(), psb::tile_images(cells, 5, 2));

  std::vector<lcch_render::Image> rows;
  for (int model : o.thumbnail_models) {
    const psb::ModelData data = psb::load_model(o.data, model);
    std::vector<psb::Thumbnail_panel> panels;
    std::vector<int> reference;
    if (!data.humans.empty()) {
      reference = data.humans.front().labels;
      panels.push_back({"human " + std::to_string(model), reference});
    }
    for (const auto& m : r.methods) {
      const std::string seg = psb::seg_path(o.work, m, model);
      if (std::filesystem::exists(seg)) panels.push_back({m, psb::read_seg(seg, data.mesh.faces.size())});
    }
    rows.push_back(psb::render_thumbnail(data.mesh, panels, reference, 160));
  }
  if (!rows.empty()) write((std::filesystem::path(o.out) / "psb_thumbnails.png").string(), psb::tile_images(rows, 1, 2));

  const std::filesystem::path fig10 = std::filesystem::path(o.work) / "fig10.png";
  if (std::filesystem::exists(fig10)) {
    std::filesystem::copy_file(fig10, std::filesystem::path(o.out) / "psb_fig10.png",
                               std::filesystem::copy_options::overwrite_existing);
    std::cout << "psb_figures: copied " << fig10.string() << " to " << o.out << "/psb_fig10.png\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    psb::Arguments args(argc, argv);
    while (args.next()) {
      const std::string& a = args.option();
      if (a == "-h" || a == "--help") {
        usage(std::cout);
        return 0;
      } else if (a == "--data") o.data = args.value();
      else if (a == "--out") o.out = args.value();
      else if (a == "--work") o.work = args.value();
      else if (a == "--models") o.models = args.value();
      else if (a == "--snowman") o.snowman = args.value();
      else if (a == "--skip-benchmark") o.benchmark = false;
      else if (a == "--stages-model") o.stages_model = std::stoi(args.value());
      else if (a == "--threads") o.threads = static_cast<unsigned>(std::stoul(args.value()));
      else if (a == "--thumbnail-models") {
        o.thumbnail_models.clear();
        for (const auto& t : psb::split_list(args.value())) o.thumbnail_models.push_back(std::stoi(t));
      } else throw std::invalid_argument("unknown argument '" + a + "'");
    }
  } catch (const std::exception& e) {
    std::cerr << "psb_figures: " << e.what() << "\n";
    usage(std::cerr);
    return 2;
  }
  try {
    CGAL::Real_timer timer;
    timer.start();
    std::filesystem::create_directories(o.out);
    snowman_figure(o);
    stages_figure(o);
    if (o.benchmark) benchmark_figures(o);
    std::printf("psb_figures: done in %.0f s\n", timer.time());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "psb_figures: error: " << e.what() << "\n";
    return 1;
  }
}
