// psb_borders: how the borders of a folder of segmentations score on stage 5's own measures,
// and how well those measures tell the borders most humans draw from those they do not.
//
//   psb_borders --data DIR --seg-folder DIR [--models SEL] [--points N] [--seed S] [--threads T] --out DIR
//
// For every model: the runner's samples (--points, --seed: the same points as psb_benchmark's),
// the label of each sample taken from its face in <seg-folder>/<N>.seg, the pipeline's stages 0
// and 1 and its stage-4 shape diameters on the samples (as segment_point_set() computes them on a
// cloud without duplicates of at most `default_simplification_size` points), then every border
// between adjacent segments of at least 10 kNN edges (psb/border_analysis.h). A pair counts as
// "not separated" when fewer than half of the humans give its two segments different majority
// labels: a border the humans do not draw.
//
// Outputs: OUT/pairs.csv (one row per border; a and b are the two segments' ids in the .seg
// file), OUT/summary.md: the count of pairs, the area under
// the ROC curve of each measure for telling the two kinds apart, the share of pairs that stage 5's
// first-pass rule gets right, and held-out figures of logistic fits on sets of the measures,
// cross-validated over 5 folds of models (fold k: the k-th model of each category).

#include "psb/border_analysis.h"
#include "psb/command_line.h"
#include "psb/dataset.h"
#include "psb/evaluate.h"
#include "psb/mesh.h"
#include "psb/sampling.h"

#include <CGAL/LCCH_segmentation/segment_point_set.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace LS = CGAL::LCCH_segmentation;
namespace LI = CGAL::LCCH_segmentation::internal;

void usage(std::ostream& os) {
  os << "usage: psb_borders --data DIR --seg-folder DIR --out DIR [options]\n"
        "options:\n"
        "  --data DIR        benchmark folder holding off/<N>.off and seg/<N>/<N>_<k>.seg (repeatable:\n"
        "                    the models of several folders as one set)\n"
        "  --seg-folder DIR  folder of <N>.seg files (one label per face), as psb_benchmark writes\n"
        "  --models SEL      all (default) | ids, ranges and categories, comma separated: 1-5,Cup,301\n"
        "  --points N        samples per model (default 20000, at most "
     << LS::default_simplification_size
     << ")\n"
        "  --seed S          sampling seed (default 1): use the seed of the run that wrote the folder\n"
        "  --threads N       worker threads over models (default: all cores)\n"
        "  --out DIR         output folder (created): pairs.csv, summary.md\n"
        "  -h, --help        this text\n";
}

std::string format(const char* f, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, f, v);
  return buffer;
}

// Logs of positive measures; a missing SDF ratio counts as 1 (no thickness cue).
double safe_log(double v) { return std::log(std::max(v, 1e-9)); }

}  // namespace

int main(int argc, char** argv) {
  psb::Data_folders data;
  std::string seg_dir, out_dir, selection = "all";
  std::size_t count = 20000;
  std::uint64_t seed = 1;
  unsigned threads = 0;
  try {
    psb::Arguments args(argc, argv);
    while (args.next()) {
      const std::string& a = args.option();
      if (a == "-h" || a == "--help") {
        usage(std::cout);
        return 0;
      } else if (a == "--data") {
        data.dirs.push_back(args.value());
      } else if (a == "--seg-folder") {
        seg_dir = args.value();
      } else if (a == "--out") {
        out_dir = args.value();
      } else if (a == "--models") {
        selection = args.value();
      } else if (a == "--points") {
        count = std::size_t(args.count());
      } else if (a == "--seed") {
        seed = args.count();
      } else if (a == "--threads") {
        threads = unsigned(args.count());
      } else {
        throw std::invalid_argument("unknown argument '" + a + "'");
      }
    }
    if (data.empty()) throw std::invalid_argument("--data is required");
    if (seg_dir.empty()) throw std::invalid_argument("--seg-folder is required");
    if (out_dir.empty()) throw std::invalid_argument("--out is required");
    if (count < 100 || count > LS::default_simplification_size)
      throw std::invalid_argument("--points must be from 100 to " + std::to_string(LS::default_simplification_size) +
                                  " (the pipeline simplifies larger clouds, which this tool does not model)");
  } catch (const std::exception& e) {
    std::cerr << "psb_borders: " << e.what() << "\n";
    usage(std::cerr);
    return 2;
  }

  try {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<int> available = data.models();
    if (available.empty()) throw std::runtime_error("no meshes in the off/ folder of " + data.describe());
    const std::vector<int> models = psb::select_models(selection, available);
    if (models.empty()) throw std::runtime_error("the selection '" + selection + "' matches no model in " + data.describe());
    const auto per_model = psb::for_each_model(
        models, [&](int m) { return psb::model_borders(data.folder_of(m), seg_dir, m, count, seed); }, threads);

    // Fold of a model: its index within its category, modulo 5.
    std::map<std::string, int> seen;
    std::vector<int> model_fold;
    for (const auto& m : per_model) model_fold.push_back(seen[m.category]++ % 5);

    std::filesystem::create_directories(out_dir);
    const std::string csv = (std::filesystem::path(out_dir) / "pairs.csv").string();
    std::ofstream os(csv);
    os << "model,category,a,b,edges,smaller,score,part_score,mean_weight,sdf_ratio,linearity_smaller,"
          "linearity_larger,axis_alignment,separated\n";
    std::vector<const psb::Border_pair*> rows;
    std::vector<int> fold;
    for (std::size_t t = 0; t < per_model.size(); ++t)
      for (const auto& p : per_model[t].pairs) {
        os << per_model[t].model << ',' << per_model[t].category << ',' << per_model[t].segment_id[p.a] << ','
           << per_model[t].segment_id[p.b] << ',' << p.edges << ','
           << p.smaller << ',' << p.score << ',' << p.part_score << ',' << p.mean_weight << ',' << p.sdf_ratio << ','
           << p.linearity_smaller << ',' << p.linearity_larger << ',' << p.axis_alignment << ',' << p.separated << '\n';
        if (std::isfinite(p.separated)) {
          rows.push_back(&p);
          fold.push_back(model_fold[t]);
        }
      }
    if (!os) throw std::runtime_error("cannot write '" + csv + "'");
    os.close();

    // y: the humans do not separate the pair (a border they do not draw, which a merging should remove).
    std::vector<char> y;
    std::size_t spurious = 0;
    for (const auto* p : rows) {
      y.push_back(p->separated < 0.5 ? 1 : 0);
      spurious += y.back();
    }
    std::ostringstream md;
    md << "# Borders of `" << seg_dir << "`\n\n"
       << per_model.size() << " models, " << count << " points, seed " << seed << ": " << rows.size()
       << " borders of at least 10 kNN edges between adjacent segments; " << (rows.size() - spurious)
       << " separated by most humans, " << spurious << " not.\n\n";
    if (rows.empty() || spurious == 0 || spurious == rows.size()) {
      md << "Both kinds of border are needed for the figures below.\n";
    } else {
      const auto column = [&](auto f) {
        std::vector<double> v;
        for (const auto* p : rows) v.push_back(f(*p));
        return v;
      };
      const auto ratio = [](const psb::Border_pair& p) { return std::isfinite(p.sdf_ratio) ? p.sdf_ratio : 1.; };
      md << "## Each measure alone\n\nAUC: the chance that a border the humans do not draw ranks as more mergeable "
            "than one they do (0.5: no information).\n\n| measure | more mergeable when | AUC |\n|---|---|---|\n";
      const auto line = [&](const char* name, const char* way, const std::vector<double>& v) {
        md << "| " << name << " | " << way << " | " << format("%.3f", psb::rank_auc(v, y)) << " |\n";
      };
      line("score", "higher", column([](const psb::Border_pair& p) { return p.score; }));
      line("part score", "higher", column([](const psb::Border_pair& p) { return p.part_score; }));
      line("mean border weight", "higher (less concave)", column([](const psb::Border_pair& p) { return p.mean_weight; }));
      line("SDF ratio", "lower (like thickness)", column([&](const psb::Border_pair& p) { return -ratio(p); }));
      line("linearity of the smaller", "lower", column([](const psb::Border_pair& p) { return -p.linearity_smaller; }));
      line("linearity of the larger", "lower", column([](const psb::Border_pair& p) { return -p.linearity_larger; }));
      line("axis alignment", "higher", column([](const psb::Border_pair& p) { return p.axis_alignment; }));

      const LS::Weak_cut_merging_options defaults;
      std::size_t right = 0, merged_spurious = 0, merged_real = 0;
      for (std::size_t r = 0; r < rows.size(); ++r) {
        const bool merge = psb::merges_as_a_pair(*rows[r], defaults);
        right += merge == bool(y[r]) ? 1 : 0;
        merged_spurious += merge && y[r] ? 1 : 0;
        merged_real += merge && !y[r] ? 1 : 0;
      }
      md << "\n## Stage 5's rule\n\nThe merging at its defaults, each pair alone: merges "
         << merged_spurious << " of the " << spurious << " borders the humans do not draw and " << merged_real
         << " of the " << (rows.size() - spurious) << " they do; "
         << format("%.3f", double(right) / double(rows.size())) << " of the pairs right (keeping every border: "
         << format("%.3f", double(rows.size() - spurious) / double(rows.size())) << ").\n";

      md << "\n## Logistic fits, held out\n\nFitted on four folds of models, scored on the fifth (fold k: the k-th "
            "model of each category). The accuracy is that of the best threshold on the held-out scores, an "
            "optimistic figure.\n\n| measures | held-out AUC | accuracy |\n|---|---|---|\n";
      const std::vector<std::pair<const char*, std::vector<std::vector<double>>>> sets = {
          {"stage 5's: log score, log part score, mean weight, log size, log border edges",
           {column([](const psb::Border_pair& p) { return safe_log(p.score); }),
            column([](const psb::Border_pair& p) { return safe_log(p.part_score); }),
            column([](const psb::Border_pair& p) { return p.mean_weight; }),
            column([](const psb::Border_pair& p) { return safe_log(double(p.smaller)); }),
            column([](const psb::Border_pair& p) { return safe_log(p.edges); })}},
          {"+ log of the SDF ratio", {column([&](const psb::Border_pair& p) { return std::abs(std::log(ratio(p))); })}},
          {"+ linearities and axis alignment",
           {column([](const psb::Border_pair& p) { return p.linearity_smaller; }),
            column([](const psb::Border_pair& p) { return p.linearity_larger; }),
            column([](const psb::Border_pair& p) { return p.axis_alignment; })}}};
      std::vector<std::vector<double>> columns;
      for (const auto& [name, add] : sets) {
        columns.insert(columns.end(), add.begin(), add.end());
        Eigen::MatrixXd x(Eigen::Index(rows.size()), Eigen::Index(columns.size()));
        for (std::size_t c = 0; c < columns.size(); ++c)
          for (std::size_t r = 0; r < rows.size(); ++r) x(Eigen::Index(r), Eigen::Index(c)) = columns[c][r];
        const std::vector<double> held_out = psb::cross_validated_logistic(x, y, fold, 5);
        std::vector<double> thresholds = held_out;
        std::sort(thresholds.begin(), thresholds.end());
        std::size_t best = rows.size() - spurious;  // merging nothing
        for (double t : thresholds) {
          std::size_t ok = 0;
          for (std::size_t r = 0; r < rows.size(); ++r) ok += (held_out[r] >= t) == bool(y[r]) ? 1 : 0;
          best = std::max(best, ok);
        }
        md << "| " << name << " | " << format("%.3f", psb::rank_auc(held_out, y)) << " | "
           << format("%.3f", double(best) / double(rows.size())) << " |\n";
      }
    }
    const std::string summary = (std::filesystem::path(out_dir) / "summary.md").string();
    std::ofstream ms(summary);
    ms << md.str();
    if (!ms) throw std::runtime_error("cannot write '" + summary + "'");
    std::cout << md.str();
    std::printf("\n%zu models in %.1f s; wrote %s and %s\n", per_model.size(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), csv.c_str(),
                summary.c_str());
  } catch (const std::exception& e) {
    std::cerr << "psb_borders: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
