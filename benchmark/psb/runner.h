// Princeton Segmentation Benchmark runner: the logic of psb_benchmark, as a library so that the
// tests call it directly (benchmark/psb_benchmark.cpp is a thin main).
//
// Per model of the selection (models in parallel on --threads threads):
//   1. read the mesh and every human segmentation;
//   2. sample --points points uniformly by area, seeded by model_seed(--seed, model), each with
//      its face; with --face-normals, each point takes its face's normal;
//   3. run every method of --methods: point methods on those same points, their labels taken
//      back to the faces (label_transfer.h); mesh methods on the mesh; our method ("lcch") as
//      segment_mesh() on the mesh, which samples the same points, estimates their normals and
//      takes its labels to the faces itself (psb/lcch_method.h);
//   4. write <out>/<method>/<N>.seg, score it against every human segmentation, and score the
//      humans against each other (the "Human" column);
//   5. with --thumbnails, draw <out>/thumbnails/<N>.png: the first human segmentation beside
//      every method's labels (psb/thumbnails.h), shown per model in the summary;
//   6. with --corrupt, for each condition: corrupt the samples of step 2 (psb/corruption.h), run
//      every point method (lcch as segment_point_set()) on them as in step 3 (stray points left
//      out of the transfer), write
//      <out>/corrupted/<condition>/<method>/<N>.seg and score it; a condition with a one-sided
//      view is scored on the faces that kept a sample, and so are the clean run's labels and the
//      humans (the rows "clean@<condition>");
// then write <out>/results.csv (results.shard-<i>-of-<n>.csv for a shard), and, for a whole
// run, <out>/summary.md and the charts. --merge rebuilds the CSV, summary and charts of
// several shard folders.
#ifndef LCCH_PSB_RUNNER_H
#define LCCH_PSB_RUNNER_H

#include "psb/cgal_sdf_method.h"
#include "psb/command_line.h"
#include "psb/corruption.h"
#include "psb/dataset.h"
#include "psb/evaluate.h"
#include "psb/label_transfer.h"
#include "psb/lcch_method.h"
#include "psb/mesh.h"
#include "psb/methods.h"
#include "psb/results.h"
#include "psb/sampling.h"
#include "psb/thumbnails.h"
#ifdef LCCH_HAVE_PCL
#include "psb/pcl_methods.h"
#endif

#include <CGAL/LCCH_segmentation/estimate_normals.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/property_map.h>

#include <sys/ioctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace psb {

// ------------------------------------------------------------------------------------------
// Options
// ------------------------------------------------------------------------------------------

/// Shard i of n: the models whose position in the selection is i mod n (0 <= i < n).
struct Shard {
  int index = 0;
  int count = 1;
  bool whole() const { return count == 1; }
};

struct Runner_options {
  Data_folders data;  ///< --data, given once or more
  std::string out_dir;
  std::string models = "all";
  std::size_t points = 20000;
  std::uint64_t seed = 1;
  std::vector<std::string> methods = {"lcch", "cgal_sdf", "one_segment"};
  unsigned threads = 1;
  Shard shard;
  bool face_normals = false;
  bool thumbnails = false;  ///< --thumbnails: <out>/thumbnails/<N>.png per model
  Method_parameters params;  ///< --param key=value, for our method
  /// --corrupt: conditions run after the clean run, each on the clean samples corrupted
  std::vector<Corruption> corruptions;
  bool merge = false;
  std::vector<std::string> merge_inputs;  ///< folders (or CSV files) given to --merge
  /// Progress on stderr: -1 decide by isatty(stderr), 0 one line per model, 1 terminal line.
  int terminal = -1;
  bool quiet = false;  ///< no progress at all
  std::string command_line;  ///< recorded in the summary
};

inline void print_usage(std::ostream& os) {
  os << "usage:\n"
        "  psb_benchmark --data DIR [--data DIR]... --out DIR [--models SEL] [--points N] [--seed S]\n"
        "                [--methods M1,M2,...] [--threads T] [--shard i/n] [--face-normals]\n"
        "                [--param key=value]... [--thumbnails] [--corrupt C1,C2,...]\n"
        "  psb_benchmark --merge DIR1 DIR2 ... --out DIR\n"
        "options:\n"
        "  --data DIR         benchmark folder: off/<N>.off, seg/<N>/<N>_<k>.seg; repeat it to run\n"
        "                     the models of several folders as one set\n"
        "  --out DIR          output folder (created): <method>/<N>.seg, results.csv, summary.md, *.png\n"
        "  --models SEL       all (default) | ids, ranges and categories, comma separated: 1-5,Cup,301\n"
        "  --points N         points sampled per model, uniformly by area (default 20000)\n"
        "  --seed S           sampling seed (default 1); model N is sampled with a hash of (S, N)\n"
        "  --methods LIST     comma separated, from: lcch, cgal_sdf, one_segment, human_points"
#ifdef LCCH_HAVE_PCL
        ", pcl_lccp, pcl_cpc"
#endif
        "\n"
        "                     (default lcch,cgal_sdf,one_segment)\n"
        "  --threads T        models run in parallel (default 1; 0: all cores)\n"
        "  --shard i/n        run only the models at positions i, i+n, i+2n, ... of the selection\n"
        "                     (0 <= i < n); writes results.shard-<i>-of-<n>.csv, no summary\n"
        "  --face-normals     give the point methods the normals of the sampled faces (default: they\n"
        "                     estimate their own; lcch's clean run, segment_mesh(), always uses them)\n"
        "  --param key=value  a parameter for our method (lcch), passed as a string (repeatable)\n"
        "  --thumbnails       draw thumbnails/<N>.png per model: the first human segmentation beside\n"
        "                     each method's labels (about 0.1 s per model); the summary shows them\n"
        "  --corrupt LIST     after the clean run, run the point methods again on the samples corrupted\n"
        "                     by each condition of LIST (comma separated; repeatable); a condition is\n"
        "                     one mode or several joined by '+', applied in that order:\n"
        "                       noise:S     Gaussian noise, S times the median spacing per coordinate\n"
        "                       ramp:R      keep probability falling linearly from 1 to 1/R\n"
        "                       holes:N[:F] remove the points within F (default 0.05) times the\n"
        "                                   bounding-box diagonal of N random samples\n"
        "                       stray:F     add F times the points, uniform in the bounding box\n"
        "                       onesided    keep the samples seen from one direction; scored on\n"
        "                                   the faces that keep a sample, as is the clean run\n"
        "                     e.g. --corrupt noise:0.5,noise:1,onesided,onesided+noise:1\n"
        "  --merge DIR...     merge the results CSVs of run folders (their shard files, or their\n"
        "                     results.csv) into --out: results.csv, summary.md, charts\n"
        "  --progress MODE    auto (default: a live line when stderr is a terminal), lines, none\n"
        "  -h, --help         this text\n";
}

/// Parses "i/n" with 0 <= i < n.
inline Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    std::size_t u1 = 0, u2 = 0;
    const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
    s.index = std::stoi(a, &u1);
    s.count = std::stoi(b, &u2);
    if (u1 != a.size() || u2 != b.size()) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard: expected i/n (e.g. 0/8), got '" + text + "'");
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count)
    throw std::invalid_argument("--shard: need 0 <= i < n, got '" + text + "'");
  return s;
}

/// The models of `models` (in order) at positions p with p mod n == i.
inline std::vector<int> shard_models(const std::vector<int>& models, const Shard& shard) {
  std::vector<int> out;
  for (std::size_t p = 0; p < models.size(); ++p)
    if (static_cast<int>(p % static_cast<std::size_t>(shard.count)) == shard.index) out.push_back(models[p]);
  return out;
}

inline std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// ------------------------------------------------------------------------------------------
// Methods
// ------------------------------------------------------------------------------------------

/// The reference row "human_points": what a point method that labels every sample exactly as
/// one of the humans does would score. Each human segmentation's face labels are given to the
/// samples, taken back to the faces as a point method's labels are, and scored as a method is,
/// against every human segmentation (the copied one too); the row is the mean over the humans
/// copied. It is a reference, not a method: it sees the answers.
inline const std::string& human_points_method_name() {
  static const std::string name = "human_points";
  return name;
}

/// The scores of human_points_method_name() on one model: each human segmentation, its labels
/// through `samples` and transfer_labels_to_faces(), compared with every human segmentation (the
/// copied one too), as score_against_humans() compares a method's; the mean over all those
/// pairs, which is the mean over the copied humans of their method scores (each has as many
/// comparisons). The number of segments is the mean over the transferred segmentations.
/// `transferred`, when given, receives the first human's transferred face labels. Samples
/// without a face (stray points) take no part; with `scored`, the scores are on its faces only.
/// Throws std::invalid_argument when the model has no human segmentation.
inline ModelScores score_humans_through_points(const ModelData& data, const Samples& samples,
                                               std::vector<int>* transferred = nullptr,
                                               const Face_subset* scored = nullptr) {
  if (data.humans.empty()) throw std::invalid_argument("no human segmentation");
  ModelScores out;
  out.model = data.model;
  out.category = data.category;
  ScoreMean mean;
  double segments = 0;
  const MeshContext& context = scored ? scored->context : data.context;
  const std::vector<Segmentation>& humans = scored ? scored->humans : data.humans;
  for (std::size_t i = 0; i < data.humans.size(); ++i) {
    std::vector<int> labels(samples.size(), 0);  // a stray point's 0 is never read
    for (std::size_t k = 0; k < samples.size(); ++k)
      if (samples.faces[k] >= 0) labels[k] = data.humans[i].labels[static_cast<std::size_t>(samples.faces[k])];
    std::vector<int> faces = transfer_surface_labels_to_faces(data.mesh, samples, labels);
    const Segmentation s = prepare(context, scored ? scored->restrict(faces) : faces);
    for (const Segmentation& h : humans) mean.add(compare(context, s, h));
    segments += s.num_segments;
    if (i == 0 && transferred) *transferred = std::move(faces);
  }
  mean.finish(out);
  out.num_segments = segments / static_cast<double>(data.humans.size());
  return out;
}

/// Names accepted by --methods in this build.
inline std::vector<std::string> method_names() {
  std::vector<std::string> names = {"lcch", "cgal_sdf", "one_segment", human_points_method_name()};
#ifdef LCCH_HAVE_PCL
  names.push_back("pcl_lccp");
  names.push_back("pcl_cpc");
#endif
  return names;
}

/// A fresh instance of a method. A method with both pointers set ("lcch") segments the mesh on
/// the clean run and the points on the --corrupt conditions.
struct Method_instance {
  std::unique_ptr<Point_method> point;
  std::unique_ptr<Mesh_method> mesh;
};

inline Method_instance make_method(const std::string& name) {
  Method_instance m;
  if (name == "lcch") {
    m.point = make_lcch_method();
    m.mesh = make_lcch_mesh_method();
  } else if (name == "one_segment") m.point = std::make_unique<One_segment_method>();
  else if (name == "cgal_sdf") m.mesh = make_cgal_sdf_method();
#ifdef LCCH_HAVE_PCL
  else if (name == "pcl_lccp") m.point = make_pcl_lccp_method();
  else if (name == "pcl_cpc") m.point = make_pcl_cpc_method();
#endif
  else if (name == "pcl_lccp" || name == "pcl_cpc")
    throw std::invalid_argument("method '" + name + "' needs PCL: configure with -DLCCH_WITH_PCL=ON (PCL 1.13)");
  else {
    std::string known;
    for (const auto& n : method_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown method '" + name + "' (known: " + known + ")");
  }
  return m;
}

inline Runner_options parse_arguments(const std::vector<std::string>& args) {
  Runner_options o;
  std::ostringstream cmd;
  cmd << "psb_benchmark";
  for (const auto& a : args) cmd << ' ' << a;
  o.command_line = cmd.str();
  bool methods_given = false;
  Arguments in(args);
  while (in.next()) {
    const std::string& a = in.option();
    if (a == "--data") o.data.dirs.push_back(in.value());
    else if (a == "--out") o.out_dir = in.value();
    else if (a == "--models") o.models = in.value();
    else if (a == "--points") o.points = static_cast<std::size_t>(in.count());
    else if (a == "--seed") o.seed = in.count();
    else if (a == "--methods") {
      o.methods = split_list(in.value());
      methods_given = true;
    } else if (a == "--threads") o.threads = static_cast<unsigned>(in.count());
    else if (a == "--shard") o.shard = parse_shard(in.value());
    else if (a == "--face-normals") o.face_normals = true;
    else if (a == "--thumbnails") o.thumbnails = true;
    else if (a == "--param") {
      const std::string kv = in.value();
      const std::size_t eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--param: expected key=value, got '" + kv + "'");
      o.params[kv.substr(0, eq)] = kv.substr(eq + 1);
    } else if (a == "--corrupt") {
      for (Corruption& c : parse_corruption_list(in.value())) {
        const std::string name = corruption_name(c);
        for (const Corruption& seen : o.corruptions)
          if (corruption_name(seen) == name) throw std::invalid_argument("--corrupt: '" + name + "' given twice");
        o.corruptions.push_back(std::move(c));
      }
    } else if (a == "--merge") {
      o.merge = true;
      while (in.value_follows()) o.merge_inputs.push_back(in.value());
    } else if (a == "--progress") {
      const std::string m = in.value();
      if (m == "auto") o.terminal = -1;
      else if (m == "lines") o.terminal = 0;
      else if (m == "none") o.quiet = true;
      else throw std::invalid_argument("--progress: expected auto, lines or none, got '" + m + "'");
    } else throw std::invalid_argument("unknown argument '" + a + "'");
  }
  if (o.out_dir.empty()) throw std::invalid_argument("--out is required");
  if (o.merge) {
    if (o.merge_inputs.empty()) throw std::invalid_argument("--merge needs at least one folder");
    return o;
  }
  if (o.data.empty()) throw std::invalid_argument("--data is required");
  if (o.points == 0) throw std::invalid_argument("--points must be positive");
  if (o.methods.empty()) throw std::invalid_argument(methods_given ? "--methods: empty list" : "no method");
  for (std::size_t k = 0; k < o.methods.size(); ++k) {
    if (o.methods[k] == human_method_name())
      throw std::invalid_argument("--methods: 'Human' is always scored, it is not a method to run");
    if (std::find(o.methods.begin(), o.methods.begin() + k, o.methods[k]) != o.methods.begin() + k)
      throw std::invalid_argument("--methods: '" + o.methods[k] + "' given twice");
    if (o.methods[k] != human_points_method_name())
      make_method(o.methods[k]);  // throws on an unknown or unavailable name
  }
  return o;
}

// ------------------------------------------------------------------------------------------
// Running
// ------------------------------------------------------------------------------------------

/// Peak resident set size of the process so far, in MB (getrusage ru_maxrss, KB on Linux).
inline double peak_rss_mb() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

/// Oriented normals from the package's stage 0 (jet fit, MST orientation, outward flip), for the
/// methods that need_normals() when the run has no face normals.
inline Point_list estimate_point_normals(const Point_list& points) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point_with_normal = std::pair<Kernel::Point_3, Kernel::Vector_3>;
  std::vector<Point_with_normal> cloud(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    cloud[i].first = Kernel::Point_3(points[i][0], points[i][1], points[i][2]);
  CGAL::LCCH_segmentation::estimate_normals<CGAL::Sequential_tag>(
      cloud, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                 .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>()));
  Point_list normals(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    normals[i] = {cloud[i].second.x(), cloud[i].second.y(), cloud[i].second.z()};
  return normals;
}

inline double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

inline std::string method_folder(const std::string& out_dir, const std::string& method) {
  return (std::filesystem::path(out_dir) / method).string();
}

inline std::string seg_path(const std::string& out_dir, const std::string& method, int model) {
  return (std::filesystem::path(out_dir) / method / (std::to_string(model) + ".seg")).string();
}

inline std::string thumbnail_path(const std::string& out_dir, int model) {
  return (std::filesystem::path(out_dir) / thumbnail_folder() / (std::to_string(model) + ".png")).string();
}

/// --thumbnails: the first human segmentation, then every method that gave labels, recoloured
/// to match the human one. A failure to draw is reported, not fatal.
inline void write_model_thumbnail(const Runner_options& o, const ModelData& data,
                                  const std::vector<Thumbnail_panel>& methods, std::vector<Result_row>& rows) {
  try {
    std::vector<Thumbnail_panel> panels;
    std::vector<int> reference;
    if (!data.humans.empty()) {
      reference = data.humans.front().labels;
      panels.push_back({"human", reference});
    }
    panels.insert(panels.end(), methods.begin(), methods.end());
    if (panels.empty()) return;
    write_thumbnail(thumbnail_path(o.out_dir, data.model), render_thumbnail(data.mesh, panels, reference));
  } catch (const std::exception& e) {
    for (auto& r : rows)
      if (r.method != human_method_name() && r.corruption.empty() && r.error.empty())
        r.error = std::string("thumbnail: ") + e.what();
  }
}

/// What the methods of one run of a model (the clean one or a --corrupt condition) get, and
/// where their outputs go.
struct Condition_input {
  std::string corruption;                    ///< empty: the clean run
  const Samples* samples = nullptr;          ///< the points; face -1: a stray point
  const Point_list* face_normals = nullptr;  ///< --face-normals: one per point
  const Face_subset* scored = nullptr;       ///< null: every face is scored
  std::string seg_dir;                       ///< <seg_dir>/<method>/<N>.seg
  /// Oriented normals estimated once per run, for the methods that need them.
  std::optional<Point_list> estimated_normals;
  double estimated_normals_time = 0;
};

inline Result_row model_row(int model, const std::string& method, const std::string& corruption) {
  Result_row r;
  r.model = model;
  r.category = category_of(model);
  r.method = method;
  r.corruption = corruption;
  r.scores.model = model;
  r.scores.category = r.category;
  return r;
}

/// True for the methods that segment the points (human_points too), false for mesh methods.
inline bool is_point_method(const std::string& name) {
  return name == human_points_method_name() || make_method(name).point != nullptr;
}

/// Face labels of a point method on the run's points: its point labels, the unlabelled filled in
/// by their nearest labelled point, to the faces without the stray points. Times go into `r`.
inline std::vector<int> run_point_method(Point_method& method, const Runner_options& o, const ModelData& data,
                                         Condition_input& in, Result_row& r) {
  const Samples& samples = *in.samples;
  r.points = samples.size();
  const Point_list* normals = in.face_normals;
  double normals_time = 0;
  if (!normals && method.needs_normals()) {
    if (!in.estimated_normals) {  // once per run, shared by the methods that need it
      const auto t = std::chrono::steady_clock::now();
      in.estimated_normals = estimate_point_normals(samples.points);
      in.estimated_normals_time = seconds_since(t);
    }
    normals = &*in.estimated_normals;
    normals_time = in.estimated_normals_time;
  }
  static const Method_parameters no_parameters;
  Stage_times times;
  const auto start = std::chrono::steady_clock::now();
  std::vector<int> labels =
      method.segment(samples.points, normals, method.takes_parameters() ? o.params : no_parameters, times);
  const double segment_time = seconds_since(start);
  if (labels.size() != samples.size())
    throw std::runtime_error("returned " + std::to_string(labels.size()) + " labels for " +
                             std::to_string(samples.size()) + " points");
  if (times.empty()) times.add("segment", segment_time);
  if (normals_time > 0) times.add("normals", normals_time);
  std::vector<int> face_labels;
  times.time("transfer", [&] {
    fill_unlabelled(samples.points, labels);
    face_labels = transfer_surface_labels_to_faces(data.mesh, samples, labels);
  });
  r.total_time = seconds_since(start) + normals_time;
  r.stage_times = times.stages();
  return face_labels;
}

inline ModelScores score_face_labels(const ModelData& data, const Face_subset* scored, const std::vector<int>& labels) {
  return scored ? score_against_humans(data, *scored, labels) : score_against_humans(data, labels);
}

/// The row of method `name` in one run of a model; `face_labels` receives its labels (for
/// human_points the first human's copy), or nothing when it failed: a method that throws gets a
/// row with its error and no scores.
inline Result_row run_method(const std::string& name, const Runner_options& o, const ModelData& data,
                             Condition_input& in, std::vector<int>& face_labels) {
  Result_row r = model_row(data.model, name, in.corruption);
  r.faces = in.scored ? in.scored->faces.size() : data.mesh.faces.size();
  face_labels.clear();
  try {
    if (name == human_points_method_name()) {
      r.points = in.samples->size();
      r.scores = score_humans_through_points(data, *in.samples, &face_labels, in.scored);  // no time: not a method
    } else {
      Method_instance method = make_method(name);
      if (method.point && !(method.mesh && in.corruption.empty())) {
        face_labels = run_point_method(*method.point, o, data, in, r);
      } else {
        Mesh_run run;
        run.points = o.points;
        run.sampling_seed = model_seed(o.seed, data.model);
        if (method.mesh->takes_parameters()) run.params = o.params;
        if (method.point) r.points = in.samples->size();  // it samples the points the peers get
        Stage_times times;
        const auto start = std::chrono::steady_clock::now();
        face_labels = method.mesh->segment(data.mesh, run, times);
        const double t = seconds_since(start);
        if (times.empty()) times.add("segment", t);
        r.total_time = t;
        r.stage_times = times.stages();
      }
      if (face_labels.size() != data.mesh.faces.size())
        throw std::runtime_error("returned " + std::to_string(face_labels.size()) + " face labels for " +
                                 std::to_string(data.mesh.faces.size()) + " faces");
      for (int l : face_labels)
        if (l < 0) throw std::runtime_error("left a face without a label");
      r.peak_rss_mb = peak_rss_mb();
      r.scores = score_face_labels(data, in.scored, face_labels);
    }
    write_seg(seg_path(in.seg_dir, name, data.model), face_labels);
  } catch (const std::exception& e) {
    r.error = e.what();
    r.scores = model_row(data.model, name, in.corruption).scores;
    face_labels.clear();
  }
  return r;
}

/// The folder of a condition's .seg files, inside the output folder.
inline std::string corruption_folder(const std::string& out_dir, const std::string& condition) {
  return (std::filesystem::path(out_dir) / "corrupted" / condition).string();
}

/// The rows "clean@<condition>": the clean run's labels (`clean_labels`, by method) and the
/// humans, scored on the faces the condition scores.
inline std::vector<Result_row> clean_reference_rows(const Runner_options& o, const ModelData& data,
                                                    const Samples& clean, const std::string& condition,
                                                    const Face_subset& scored,
                                                    const std::map<std::string, std::vector<int>>& clean_labels) {
  const std::string corruption = clean_reference_name(condition);
  std::vector<Result_row> rows;
  Result_row human = model_row(data.model, human_method_name(), corruption);
  human.scores = score_humans(data, scored);
  human.faces = scored.faces.size();
  if (data.humans.empty()) human.error = "no human segmentation";
  rows.push_back(std::move(human));
  for (const auto& name : o.methods) {
    Result_row r = model_row(data.model, name, corruption);
    r.faces = scored.faces.size();
    try {
      const auto it = clean_labels.find(name);
      if (name == human_points_method_name()) {
        r.points = clean.size();
        r.scores = score_humans_through_points(data, clean, nullptr, &scored);  // the mean over the humans copied
      } else if (it == clean_labels.end() || it->second.empty()) {
        throw std::runtime_error("no labels from the clean run");
      } else {
        r.scores = score_against_humans(data, scored, it->second);
      }
    } catch (const std::exception& e) {
      r.error = e.what();
      r.scores = model_row(data.model, name, corruption).scores;
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

/// The rows of one --corrupt condition on a model: every point method on the corrupted samples,
/// and, when the condition scores only some faces, the clean references on those faces. When
/// the corruption itself fails (it leaves no point on the surface), every point method gets a row
/// with that error.
inline std::vector<Result_row> run_condition(const Runner_options& o, const ModelData& data, const Samples& clean,
                                             const Corruption& corruption,
                                             const std::map<std::string, std::vector<int>>& clean_labels) {
  const std::string name = corruption_name(corruption);
  std::vector<Result_row> rows;
  Corrupted_samples corrupted;
  std::optional<Face_subset> scored;
  try {
    corrupted = corrupt(data.mesh, clean, corruption, o.seed, data.model);
    if (!corrupted.scored_faces.empty()) scored = face_subset(data, corrupted.scored_faces);
  } catch (const std::exception& e) {
    for (const auto& m : o.methods)
      if (is_point_method(m)) {
        rows.push_back(model_row(data.model, m, name));
        rows.back().error = std::string("corruption: ") + e.what();
      }
    return rows;
  }
  Condition_input in;
  in.corruption = name;
  in.samples = &corrupted.samples;
  in.face_normals = o.face_normals ? &corrupted.normals : nullptr;
  in.scored = scored ? &*scored : nullptr;
  in.seg_dir = corruption_folder(o.out_dir, name);
  std::vector<int> face_labels;
  for (const auto& m : o.methods)
    if (is_point_method(m)) rows.push_back(run_method(m, o, data, in, face_labels));
  if (scored) {
    std::vector<Result_row> references = clean_reference_rows(o, data, clean, name, *scored, clean_labels);
    rows.insert(rows.end(), references.begin(), references.end());
  }
  return rows;
}

/// All rows of one model: Human, the methods in order, then each --corrupt condition. A model
/// that cannot be read gets a row with the error for every method and condition.
inline std::vector<Result_row> run_model(const Runner_options& o, int model) {
  std::vector<Result_row> rows;
  ModelData data;
  Samples samples;
  try {
    data = load_model(o.data, model);
    samples = sample_uniform(data.mesh, o.points, model_seed(o.seed, model));
  } catch (const std::exception& e) {
    for (const auto& m : o.methods) {
      rows.push_back(model_row(model, m, ""));
      for (const auto& c : o.corruptions)
        if (is_point_method(m)) rows.push_back(model_row(model, m, corruption_name(c)));
    }
    for (auto& r : rows) r.error = e.what();
    return rows;
  }

  Result_row human = model_row(model, human_method_name(), "");
  human.scores = score_humans(data);
  human.faces = data.mesh.faces.size();
  if (data.humans.empty()) human.error = "no human segmentation";
  rows.push_back(std::move(human));

  std::optional<Point_list> face_normals;
  if (o.face_normals) face_normals = sample_face_normals(data.mesh, samples);
  Condition_input in;
  in.samples = &samples;
  in.face_normals = face_normals ? &*face_normals : nullptr;
  in.seg_dir = o.out_dir;
  std::map<std::string, std::vector<int>> clean_labels;
  std::vector<Thumbnail_panel> thumbnail_panels;
  for (const auto& name : o.methods) {
    std::vector<int>& labels = clean_labels[name];
    rows.push_back(run_method(name, o, data, in, labels));
    if (o.thumbnails && !labels.empty()) thumbnail_panels.push_back({name, labels});
  }
  for (const Corruption& c : o.corruptions) {
    std::vector<Result_row> condition = run_condition(o, data, samples, c, clean_labels);
    rows.insert(rows.end(), condition.begin(), condition.end());
  }
  if (o.thumbnails) write_model_thumbnail(o, data, thumbnail_panels, rows);
  return rows;
}

/// Progress on stderr: a live line with an ETA on a terminal, one line per model otherwise.
class Progress {
public:
  Progress(std::size_t total, std::ostream& os, bool terminal, bool quiet)
      : total_(total), os_(os), terminal_(terminal), quiet_(quiet), start_(std::chrono::steady_clock::now()) {}

  static std::string duration(double s) {
    char buf[32];
    const long t = static_cast<long>(s + 0.5);
    if (t >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
    else if (t >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
    else std::snprintf(buf, sizeof buf, "%.1fs", s);
    return buf;
  }

  void model_done(const std::vector<Result_row>& rows) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    if (quiet_ || rows.empty()) return;
    const double elapsed = seconds_since(start_);
    const double eta = done_ < total_ ? elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_) : 0;
    std::ostringstream detail;
    const std::string reference = clean_reference_name("");
    for (const auto& r : rows) {
      if (r.method == human_method_name() || r.corruption.compare(0, reference.size(), reference) == 0) continue;
      detail << ' ' << r.method << (r.corruption.empty() ? "" : "[" + r.corruption + "]") << ' ';
      if (!r.error.empty()) detail << "FAILED";
      else {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.2fs k=%g", r.total_time.value_or(0), r.scores.num_segments);
        detail << buf;
      }
    }
    char head[160];
    std::snprintf(head, sizeof head, "[%zu/%zu %3.0f%%] elapsed %s ETA %s | model %d %s:", done_, total_,
                  100.0 * static_cast<double>(done_) / static_cast<double>(std::max<std::size_t>(1, total_)),
                  duration(elapsed).c_str(), duration(eta).c_str(), rows.front().model, rows.front().category.c_str());
    if (terminal_) {
      // One line that is rewritten: cut to the terminal's width, or a wrapped line would stay.
      std::string line = head + detail.str();
      winsize ws{};
      if (ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 1 && line.size() >= ws.ws_col)
        line.resize(ws.ws_col - 1);
      os_ << "\r\033[K" << line << std::flush;
    }
    else os_ << "psb_benchmark: " << head << detail.str() << '\n' << std::flush;
    for (const auto& r : rows)
      if (!r.error.empty())
        warn_locked(r.method + (r.corruption.empty() ? "" : " [" + r.corruption + "]") + " on model " +
                    std::to_string(r.model) + ": " + r.error);
  }

  void warn(const std::string& message) {
    std::lock_guard<std::mutex> lock(mutex_);
    warn_locked(message);
  }

  void finish() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (terminal_ && !quiet_ && done_ > 0) os_ << '\n' << std::flush;
  }

private:
  void warn_locked(const std::string& message) {
    if (terminal_ && !quiet_) os_ << "\r\033[K";
    os_ << "psb_benchmark: warning: " << message << '\n' << std::flush;
  }

  std::size_t total_, done_ = 0;
  std::ostream& os_;
  bool terminal_, quiet_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

struct Run_result {
  std::vector<int> models;  ///< the models run (the shard's share of the selection)
  std::vector<Result_row> rows;
  std::string csv_path;
  double wall_seconds = 0;
  std::size_t failures = 0;
};

inline std::string results_csv_name(const Shard& shard) {
  if (shard.whole()) return "results.csv";
  return "results.shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".csv";
}

/// The lines describing a run, for the summary.
inline std::vector<std::string> run_info(const Runner_options& o, const Run_result& r) {
  std::vector<std::string> info;
  info.push_back("command: `" + o.command_line + "`");
  std::string methods;
  for (const auto& m : o.methods) methods += (methods.empty() ? "" : ", ") + m;
  info.push_back("models: " + std::to_string(r.models.size()) + " (" + o.models + "), points per model: " +
                 std::to_string(o.points) + ", seed: " + std::to_string(o.seed) + ", normals: " +
                 (o.face_normals ? "the faces'" : "estimated (by the method; the PCL peers get estimate_normals())") +
                 (std::count(o.methods.begin(), o.methods.end(), "lcch") ? " (lcch's clean run: segment_mesh(), the faces')" : "") +
                 ", threads: " + std::to_string(o.threads));
  info.push_back("methods: " + methods);
  if (!o.corruptions.empty()) {
    std::string c;
    for (const auto& x : o.corruptions) c += (c.empty() ? "" : ", ") + corruption_name(x);
    info.push_back("corruptions (each beside the clean run, on the clean samples corrupted): " + c);
  }
  if (!o.params.empty()) {
    std::string p;
    for (const auto& [k, v] : o.params) p += (p.empty() ? "" : ", ") + k + "=" + v;
    info.push_back("parameters of lcch: " + p);
  }
  if (lcch_method_is_placeholder && std::find(o.methods.begin(), o.methods.end(), "lcch") != o.methods.end())
    info.push_back("**lcch is a placeholder (one segment per model, benchmark/psb/lcch_method.h)**");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f s", r.wall_seconds);
  info.push_back(std::string("wall time: ") + buf);
  return info;
}

/// Runs the benchmark as the options say and writes its outputs. Progress and warnings go to
/// `log`. Throws std::runtime_error when the data folder holds no selected model.
inline Run_result run_benchmark(const Runner_options& o, std::ostream& log = std::cerr) {
  const auto start = std::chrono::steady_clock::now();
  Run_result result;
  const std::vector<int> available = o.data.models();
  if (available.empty()) throw std::runtime_error("no meshes in the off/ folder of " + o.data.describe());
  const std::vector<int> selected = select_models(o.models, available);
  if (selected.empty()) throw std::runtime_error("the selection '" + o.models + "' matches no model in " + o.data.describe());
  result.models = shard_models(selected, o.shard);

  std::filesystem::create_directories(o.out_dir);
  for (const auto& m : o.methods) {
    std::filesystem::create_directories(method_folder(o.out_dir, m));
    for (const auto& c : o.corruptions)
      if (is_point_method(m))
        std::filesystem::create_directories(method_folder(corruption_folder(o.out_dir, corruption_name(c)), m));
  }
  if (o.thumbnails) std::filesystem::create_directories(std::filesystem::path(o.out_dir) / thumbnail_folder());

  const bool terminal = o.terminal < 0 ? (&log == &std::cerr && isatty(STDERR_FILENO)) : o.terminal == 1;
  Progress progress(result.models.size(), log, terminal, o.quiet);
  if (lcch_method_is_placeholder && std::find(o.methods.begin(), o.methods.end(), "lcch") != o.methods.end())
    progress.warn("lcch is still a placeholder returning one segment (TODO in benchmark/psb/lcch_method.h)");

  const auto per_model = for_each_model(
      result.models,
      [&](int id) {
        std::vector<Result_row> rows = run_model(o, id);
        progress.model_done(rows);
        return rows;
      },
      o.threads);
  progress.finish();

  result.rows = merge_rows(per_model);
  for (const auto& r : result.rows)
    if (!r.error.empty()) ++result.failures;
  result.csv_path = (std::filesystem::path(o.out_dir) / results_csv_name(o.shard)).string();
  write_results_csv(result.csv_path, result.rows);
  result.wall_seconds = seconds_since(start);
  if (o.shard.whole()) write_reports(o.out_dir, result.rows, run_info(o, result));
  return result;
}

struct Merge_result {
  std::vector<std::string> files;
  std::vector<Result_row> rows;
  std::size_t duplicates = 0;
  std::string csv_path;
};

/// --merge: reads the result CSVs of the input folders, writes the merged results.csv,
/// summary.md and charts into o.out_dir.
inline Merge_result run_merge(const Runner_options& o, std::ostream& log = std::cerr) {
  Merge_result m;
  std::vector<std::vector<Result_row>> parts;
  for (const auto& in : o.merge_inputs)
    for (const auto& f : result_files(in)) {
      m.files.push_back(f);
      parts.push_back(read_results_csv(f));
    }
  m.rows = merge_rows(parts, &m.duplicates);
  if (m.duplicates > 0)
    log << "psb_benchmark: warning: " << m.duplicates << " rows for a (model, method) seen before were dropped\n";
  std::filesystem::create_directories(o.out_dir);
  m.csv_path = (std::filesystem::path(o.out_dir) / "results.csv").string();
  write_results_csv(m.csv_path, m.rows);
  std::vector<std::string> info = {"merged from " + std::to_string(m.files.size()) + " files:"};
  for (const auto& f : m.files) info.push_back("`" + f + "`");
  std::set<int> models;
  for (const auto& r : m.rows) models.insert(r.model);
  info.push_back(std::to_string(models.size()) + " models, command: `" + o.command_line + "`");
  write_reports(o.out_dir, m.rows, info);
  return m;
}

/// Prints the mean 1-RI per method (rows) and corruption (columns), when some row is corrupted.
inline void print_corruptions(std::ostream& os, const std::vector<Result_row>& rows) {
  const std::vector<std::string> corruptions = corruption_order(rows);
  if (corruptions.size() < 2) return;
  os << "mean 1-RI per corruption:\n";
  char buf[80];
  std::snprintf(buf, sizeof buf, "%-14s", "method");
  os << buf;
  for (const auto& c : corruptions) {
    std::snprintf(buf, sizeof buf, " %8s", c.empty() ? "clean" : c.c_str());
    os << buf;
  }
  os << '\n';
  for (const auto& m : method_order(rows)) {
    std::snprintf(buf, sizeof buf, "%-14s", m.c_str());
    os << buf;
    for (const auto& c : corruptions) {
      const auto mean = corruption_cell(rows, m, c, Metric::RI).first;
      std::snprintf(buf, sizeof buf, " %*s", static_cast<int>(std::max<std::size_t>(8, c.size())),
                    mean ? detail::format_number(mean, 4).c_str() : "-");
      os << buf;
    }
    os << '\n';
  }
}

/// Prints the "All" row of the main metrics per method (the clean run), then the corruptions.
inline void print_overall(std::ostream& os, const std::vector<Result_row>& all_rows) {
  const std::vector<Result_row> rows = clean_rows(all_rows);
  const std::vector<MethodResults> methods = method_results(rows);
  char buf[200];
  std::snprintf(buf, sizeof buf, "%-14s %7s %8s %8s %8s %8s %8s %9s\n", "method", "models", "CD", "HD", "GCE", "LCE",
                "1-RI", "segments");
  os << buf;
  for (const auto& m : methods) {
    const auto f = [&](Metric k) {
      const auto v = category_mean(m.models, "All", k);
      return v ? *v : -1.0;
    };
    std::snprintf(buf, sizeof buf, "%-14s %7zu %8.4f %8.4f %8.4f %8.4f %8.4f %9.2f\n", m.name.c_str(),
                  category_count(m.models, "All"), f(Metric::CD), f(Metric::HD), f(Metric::GCE), f(Metric::LCE),
                  f(Metric::RI), f(Metric::Segments));
    os << buf;
  }
  print_corruptions(os, all_rows);
}

/// The whole program, for psb_benchmark.cpp.
inline int benchmark_main(int argc, char** argv) {
  Runner_options o;
  try {
    std::vector<std::string> args(argv + 1, argv + argc);
    for (const auto& a : args)
      if (a == "-h" || a == "--help") {
        print_usage(std::cout);
        return 0;
      }
    o = parse_arguments(args);
  } catch (const std::exception& e) {
    std::cerr << "psb_benchmark: " << e.what() << "\n";
    print_usage(std::cerr);
    return 2;
  }
  try {
    if (o.merge) {
      const Merge_result m = run_merge(o);
      std::cout << "merged " << m.files.size() << " files, " << m.rows.size() << " rows into " << m.csv_path << "\n";
      print_overall(std::cout, m.rows);
      return 0;
    }
    const Run_result r = run_benchmark(o);
    std::cout << r.models.size() << " models in " << Progress::duration(r.wall_seconds) << ", " << r.failures
              << " failed runs; wrote " << r.csv_path;
    if (o.shard.whole())
      std::cout << ", summary.md and charts in " << o.out_dir << "\n";
    else
      std::cout << "\n(shard " << o.shard.index << "/" << o.shard.count
                << ": merge the shards with psb_benchmark --merge DIR... --out DIR)\n";
    print_overall(std::cout, r.rows);
    return r.failures == 0 ? 0 : 3;
  } catch (const std::exception& e) {
    std::cerr << "psb_benchmark: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace psb

#endif  // LCCH_PSB_RUNNER_H
