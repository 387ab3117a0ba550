// psb_score: scores segmentations on the Princeton Segmentation Benchmark.
//
//   psb_score --data DIR --human [--models SEL] --out DIR
//       every human segmentation against the other human ones of its model
//   psb_score --data DIR --seg-folder DIR --method NAME [--models SEL] --out DIR
//       an existing folder of <N>.seg files (one per model) against the human segmentations
//
// --human and several "--seg-folder DIR --method NAME" pairs can be combined in one run; each
// becomes a column group / column of the outputs:
//   OUT/per_model.csv  one row per model: model, category, then per method CD, Rm, Rf, HD, GCE,
//                      LCE, 1-RI, number of segments, number of comparisons
//   OUT/summary.md     one table per metric, categories as rows plus "All" (mean over models)
// SEL: all (default), or a comma-separated list of ids, ranges (1-5) and category names (Cup).
// With --oracle-merge, each folder also gets a column "<name>+oracle_merge": its segmentation after
// merging adjacent segments while a union lowers 1 - RI against the humans (psb/oracle_merge.h),
// a diagnostic of how much of the error is extra cuts and how much is the boundaries. Each
// --oracle-weights G,L adds a column "<name>+oracle_merge[gce=G,lce=L]": the oracle merge that
// lowers 1 - RI + G GCE + L LCE instead, one point of the trade-off between the Rand index and
// the consistency errors that a (greedy) merging of the folder's segments reaches.
// With --cut-distances, OUT/cut_distances.md splits each column's CD by how far its cut vertices,
// and the humans', lie from the other cut, in sample spacings sqrt(area / N) (N: --points): the
// near bins are where the cuts run, the far ones cuts that only one side draws.
#include "psb/command_line.h"
#include "psb/dataset.h"
#include "psb/evaluate.h"
#include "psb/mesh.h"
#include "psb/metrics.h"
#include "psb/oracle_merge.h"
#include "psb/report.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

void usage(std::ostream& os) {
  os << "usage:\n"
        "  psb_score --data DIR --human [--models SEL] --out DIR\n"
        "  psb_score --data DIR --seg-folder DIR --method NAME [--models SEL] --out DIR\n"
        "options:\n"
        "  --data DIR        benchmark folder holding off/<N>.off and seg/<N>/<N>_<k>.seg (repeatable:\n"
        "                    the models of several folders as one set)\n"
        "  --human           score every human segmentation against the other ones of its model\n"
        "  --seg-folder DIR  folder of <N>.seg files to score against the humans (repeatable)\n"
        "  --method NAME     name of the preceding --seg-folder (default: the folder's name)\n"
        "  --models SEL      all (default) | ids, ranges and categories, comma separated: 1-5,Cup,301\n"
        "  --out DIR         output folder (created): per_model.csv, summary.md\n"
        "  --oracle-merge    also score each folder after the oracle merge: adjacent segments\n"
        "                    merged while that lowers 1-RI against the humans (a diagnostic:\n"
        "                    the error left is the boundaries', not the extra cuts')\n"
        "  --oracle-weights G,L\n"
        "                    also score each folder after the oracle merge that lowers\n"
        "                    1-RI + G GCE + L LCE (G, L >= 0; repeatable, a column each)\n"
        "  --cut-distances   also write cut_distances.md: CD split by the distance of each cut\n"
        "                    vertex to the other cut, in sample spacings\n"
        "  --points N        samples per model that set the spacing sqrt(area / N) of\n"
        "                    --cut-distances (default 20000, the runner's)\n"
        "  --threads N       worker threads over models (default: all cores)\n"
        "  -h, --help        this text\n";
}

struct Folder {
  std::string dir, name;
};

struct Weighted_oracle {
  psb::Oracle_merge_weights weights;
  std::string suffix;  // of the column name
};

// "G,L": two finite non-negative numbers.
Weighted_oracle parse_oracle_weights(const std::string& text) {
  const auto bad = [&] {
    return std::invalid_argument("--oracle-weights wants G,L, two non-negative numbers, not '" + text + "'");
  };
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos) throw bad();
  const auto number = [&](const std::string& t) {
    double v = 0;
    if (!psb::detail::parse_number(t, v) || !std::isfinite(v) || v < 0) throw bad();
    return v;
  };
  Weighted_oracle w;
  const std::string g = text.substr(0, comma), l = text.substr(comma + 1);
  w.weights.gce = number(g);
  w.weights.lce = number(l);
  w.suffix = "+oracle_merge[gce=" + g + ",lce=" + l + "]";
  return w;
}

// The bins of --cut-distances, in sample spacings.
const std::vector<double> cut_distance_bounds = {1, 2, 3, 5, 10};

std::string bound_text(double b) {
  std::ostringstream o;
  o << b;
  return o.str();
}

// The mean over `comparisons` of their CD parts (none when none has a value).
std::optional<psb::CutDiscrepancyParts> mean_parts(const std::vector<psb::CutDiscrepancyParts>& comparisons) {
  if (comparisons.empty()) return std::nullopt;
  psb::CutDiscrepancyParts m = comparisons.front();
  for (std::size_t c = 1; c < comparisons.size(); ++c)
    for (std::size_t k = 0; k < m.from_a.size(); ++k) {
      m.from_a[k] += comparisons[c].from_a[k];
      m.from_b[k] += comparisons[c].from_b[k];
      m.share_a[k] += comparisons[c].share_a[k];
      m.share_b[k] += comparisons[c].share_b[k];
    }
  const double n = static_cast<double>(comparisons.size());
  for (auto* v : {&m.from_a, &m.from_b, &m.share_a, &m.share_b})
    for (double& x : *v) x /= n;
  return m;
}

// `s` against every human segmentation of `d` but the one at `skip` (none: SIZE_MAX), with
// the spacing of `points` samples on the mesh.
std::optional<psb::CutDiscrepancyParts> model_parts(const psb::ModelData& d, const psb::Segmentation& s,
                                                     std::size_t skip, std::size_t points) {
  const double spacing = std::sqrt(d.context.total_area / static_cast<double>(points));
  std::vector<double> bounds;
  for (double b : cut_distance_bounds) bounds.push_back(b * spacing);
  std::vector<psb::CutDiscrepancyParts> all;
  for (std::size_t h = 0; h < d.humans.size(); ++h)
    if (h != skip)
      if (auto p = psb::cut_discrepancy_parts(d.context, s, d.humans[h], bounds)) all.push_back(std::move(*p));
  return mean_parts(all);
}

// Human mode: every human segmentation against the other ones, as psb::score_humans().
std::optional<psb::CutDiscrepancyParts> humans_parts(const psb::ModelData& d, std::size_t points) {
  std::vector<psb::CutDiscrepancyParts> all;
  for (std::size_t h = 0; h < d.humans.size(); ++h)
    if (auto p = model_parts(d, d.humans[h], h, points)) all.push_back(std::move(*p));
  return mean_parts(all);
}

// `per_model[i][m]`: model i's parts for column m (none without a value).
void write_cut_distances(const std::string& path, const std::vector<std::string>& names,
                         const std::vector<std::vector<std::optional<psb::CutDiscrepancyParts>>>& per_model,
                         std::size_t points) {
  std::vector<std::vector<psb::CutDiscrepancyParts>> per_column(names.size());
  for (const auto& model : per_model)
    for (std::size_t m = 0; m < model.size(); ++m)
      if (model[m]) per_column[m].push_back(*model[m]);
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "# CD by the distance of each cut vertex to the other cut\n\n"
      << "Distances along mesh edges, in sample spacings sqrt(area / " << points
      << ") of each model; mean over the models with a CD value (and, per model, over the comparisons "
         "with the humans). \"Its own\": the column's cut vertices, measured to the human's cut; "
         "\"the humans'\": a human's cut vertices, measured to the column's. Each part is that bin's "
         "share of CD; the parts of a column sum to its CD.\n";
  for (std::size_t m = 0; m < names.size(); ++m) {
    const auto mean = mean_parts(per_column[m]);
    out << "\n## " << names[m] << " (" << per_column[m].size() << " models)\n\n";
    if (!mean) continue;
    out << "| distance | CD part: its own | its vertices | CD part: the humans' | their vertices |\n"
        << "|---|---|---|---|---|\n";
    double total = 0;
    char row[256];
    for (std::size_t k = 0; k < mean->from_a.size(); ++k) {
      const std::string label = k == 0 ? "<= " + bound_text(cut_distance_bounds[0])
                                : k < cut_distance_bounds.size()
                                    ? bound_text(cut_distance_bounds[k - 1]) + " to " +
                                          bound_text(cut_distance_bounds[k])
                                    : "> " + bound_text(cut_distance_bounds.back());
      std::snprintf(row, sizeof row, "| %s | %.4f | %.3f | %.4f | %.3f |\n", label.c_str(), mean->from_a[k],
                    mean->share_a[k], mean->from_b[k], mean->share_b[k]);
      out << row;
      total += mean->from_a[k] + mean->from_b[k];
    }
    std::snprintf(row, sizeof row, "\nCD: %.4f\n", total);
    out << row;
  }
}

// What the command line asks for.
struct Score_options {
  psb::Data_folders data;
  std::string out_dir, selection = "all";
  bool help = false, human = false, oracle = false, cut_distances = false;
  std::size_t points = 20000;
  std::vector<Folder> folders;
  std::vector<Weighted_oracle> weighted;
  unsigned threads = 0;
};

// Throws std::invalid_argument, naming the argument, on a bad command line.
Score_options parse_arguments(int argc, char** argv) {
  Score_options o;
  psb::Arguments args(argc, argv);
  while (args.next()) {
    const std::string& a = args.option();
    if (a == "-h" || a == "--help") {
      o.help = true;
      return o;
    } else if (a == "--data") {
      o.data.dirs.push_back(args.value());
    } else if (a == "--out") {
      o.out_dir = args.value();
    } else if (a == "--models") {
      o.selection = args.value();
    } else if (a == "--human") {
      o.human = true;
    } else if (a == "--cut-distances") {
      o.cut_distances = true;
    } else if (a == "--points") {
      o.points = static_cast<std::size_t>(args.count());
      if (o.points == 0) throw std::invalid_argument("--points must be positive");
    } else if (a == "--oracle-merge") {
      o.oracle = true;
    } else if (a == "--oracle-weights") {
      Weighted_oracle w = parse_oracle_weights(args.value());
      for (const auto& x : o.weighted)
        if (x.weights.gce == w.weights.gce && x.weights.lce == w.weights.lce)
          throw std::invalid_argument("--oracle-weights " + w.suffix.substr(w.suffix.find('[')) + " given twice");
      o.weighted.push_back(std::move(w));
    } else if (a == "--seg-folder") {
      const std::string d = args.value();
      o.folders.push_back({d, std::filesystem::path(d).lexically_normal().filename().string()});
      if (o.folders.back().name.empty() || o.folders.back().name == ".")
        o.folders.back().name = std::filesystem::path(d).lexically_normal().parent_path().filename().string();
    } else if (a == "--method") {
      const std::string n = args.value();
      if (o.folders.empty()) throw std::invalid_argument("--method must follow a --seg-folder");
      o.folders.back().name = n;
    } else if (a == "--threads") {
      o.threads = static_cast<unsigned>(args.count());
    } else {
      throw std::invalid_argument("unknown argument '" + a + "'");
    }
  }
  if (o.data.empty()) throw std::invalid_argument("--data is required");
  if (o.out_dir.empty()) throw std::invalid_argument("--out is required");
  if (!o.human && o.folders.empty()) throw std::invalid_argument("give --human and/or --seg-folder DIR");
  if (o.oracle && o.folders.empty()) throw std::invalid_argument("--oracle-merge needs a --seg-folder");
  if (!o.weighted.empty() && o.folders.empty()) throw std::invalid_argument("--oracle-weights needs a --seg-folder");
  return o;
}

// One model's scores: the humans', then per folder its own and its oracle merges' (each empty
// when the folder has no file for the model), and with --cut-distances the CD parts of the
// humans and of every folder.
struct Model_scores {
  std::optional<psb::ModelScores> human;
  std::vector<std::optional<psb::ModelScores>> folders;
  std::vector<std::string> warnings;
  std::vector<std::optional<psb::CutDiscrepancyParts>> parts;  // Human, then the folders
};

Model_scores score_model(const Score_options& o, int id) {
  Model_scores r;
  const psb::ModelData d = psb::load_model(o.data, id);
  if (d.humans.empty()) r.warnings.push_back("model " + std::to_string(id) + ": no human segmentation");
  if (o.human) r.human = psb::score_humans(d);
  if (o.cut_distances && o.human) r.parts.push_back(humans_parts(d, o.points));
  for (const auto& f : o.folders) {
    const std::string path = (std::filesystem::path(f.dir) / (std::to_string(id) + ".seg")).string();
    if (!std::filesystem::exists(path)) {
      r.warnings.push_back(f.name + ": no " + path);
      r.folders.emplace_back();
      if (o.cut_distances) r.parts.emplace_back();
      if (o.oracle) r.folders.emplace_back();
      for (std::size_t w = 0; w < o.weighted.size(); ++w) r.folders.emplace_back();
      continue;
    }
    const std::vector<int> labels = psb::read_seg(path, d.context.num_faces);
    r.folders.emplace_back(psb::score_against_humans(d, labels));
    if (o.cut_distances) r.parts.push_back(model_parts(d, psb::prepare(d.context, labels), std::size_t(-1), o.points));
    const auto oracle_scores = [&](const psb::Oracle_merge_weights& weights) -> std::optional<psb::ModelScores> {
      if (d.humans.empty()) return std::nullopt;
      return psb::score_against_humans(d, psb::oracle_merge(d.context, labels, d.humans, weights).labels);
    };
    if (o.oracle) r.folders.push_back(oracle_scores(psb::Oracle_merge_weights{}));
    for (const auto& w : o.weighted) r.folders.push_back(oracle_scores(w.weights));
  }
  return r;
}

// Writes OUT/per_model.csv, OUT/summary.md and, with --cut-distances, OUT/cut_distances.md, and
// prints the mean 1-RI of every column.
void write_outputs(const Score_options& o, const std::vector<Model_scores>& per_model, std::size_t scored,
                   double seconds) {
  std::vector<psb::MethodResults> methods;
  if (o.human) methods.push_back({"Human", {}});
  for (const auto& f : o.folders) {
    methods.push_back({f.name, {}});
    if (o.oracle) methods.push_back({f.name + "+oracle_merge", {}});
    for (const auto& w : o.weighted) methods.push_back({f.name + w.suffix, {}});
  }
  std::size_t warnings = 0;
  for (const auto& r : per_model) {
    std::size_t k = 0;
    if (o.human) methods[k++].models.push_back(*r.human);
    for (const auto& s : r.folders) {
      if (s) methods[k].models.push_back(*s);
      ++k;
    }
    for (const auto& w : r.warnings) {
      std::cerr << "psb_score: warning: " << w << "\n";
      ++warnings;
    }
  }

  std::filesystem::create_directories(o.out_dir);
  const std::string csv = (std::filesystem::path(o.out_dir) / "per_model.csv").string();
  const std::string md = (std::filesystem::path(o.out_dir) / "summary.md").string();
  psb::write_csv(csv, methods);
  psb::write_markdown(md, methods);
  if (o.cut_distances) {
    std::vector<std::string> names;
    if (o.human) names.push_back("Human");
    for (const auto& f : o.folders) names.push_back(f.name);
    std::vector<std::vector<std::optional<psb::CutDiscrepancyParts>>> parts;
    for (const auto& r : per_model) parts.push_back(r.parts);
    const std::string path = (std::filesystem::path(o.out_dir) / "cut_distances.md").string();
    write_cut_distances(path, names, parts, o.points);
    std::printf("wrote %s\n", path.c_str());
  }

  std::printf("%zu models scored in %.2f s (%zu warnings); wrote %s and %s\n", scored, seconds, warnings, csv.c_str(),
              md.c_str());
  std::printf("%-10s", "All");
  for (const auto& m : methods) {
    const auto ri = psb::category_mean(m.models, "All", psb::Metric::RI);
    std::printf("  %s 1-RI %.4f", m.name.c_str(), ri ? *ri : -1.0);
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  Score_options o;
  try {
    o = parse_arguments(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "psb_score: " << e.what() << "\n";
    usage(std::cerr);
    return 2;
  }
  if (o.help) {
    usage(std::cout);
    return 0;
  }
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<int> available = o.data.models();
    if (available.empty()) throw std::runtime_error("no meshes in the off/ folder of " + o.data.describe());
    const std::vector<int> models = psb::select_models(o.selection, available);
    if (models.empty())
      throw std::runtime_error("the selection '" + o.selection + "' matches no model in " + o.data.describe());
    // Per model: one load of the mesh and human segmentations, scores for every column.
    const auto per_model = psb::for_each_model(models, [&](int id) { return score_model(o, id); }, o.threads);
    write_outputs(o, per_model, models.size(),
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  } catch (const std::exception& e) {
    std::cerr << "psb_score: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
