// Princeton Segmentation Benchmark runner: the logic of psb_benchmark, as a library so that the
// tests call it directly (benchmark/psb_benchmark.cpp is a thin main).
//
// Per model of the selection (models in parallel on --threads threads):
//   1. read the mesh and every human segmentation;
//   2. sample --points points uniformly by area, seeded by model_seed(--seed, model), each with
//      its face; with --face-normals, each point takes its face's normal;
//   3. run every method of --methods: point methods on those same points, their labels taken
//      back to the faces (label_transfer.h); mesh methods on the mesh;
//   4. write <out>/<method>/<N>.seg, score it against every human segmentation, and score the
//      humans against each other (the "Human" column);
//   5. with --thumbnails, draw <out>/thumbnails/<N>.png: the first human segmentation beside
//      every method's labels (psb/thumbnails.h), shown per model in the summary;
// then write <out>/results.csv (results.shard-<i>-of-<n>.csv for a shard), and, for a whole
// run, <out>/summary.md and the charts. --merge rebuilds the CSV, summary and charts of
// several shard folders.
#ifndef LCCH_PSB_RUNNER_H
#define LCCH_PSB_RUNNER_H

#include "psb/cgal_sdf_method.h"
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
        "                [--param key=value]... [--thumbnails]\n"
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
        "                     estimate their own)\n"
        "  --param key=value  a parameter for our method (lcch), passed as a string (repeatable)\n"
        "  --thumbnails       draw thumbnails/<N>.png per model: the first human segmentation beside\n"
        "                     each method's labels (about 0.1 s per model); the summary shows them\n"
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
/// `transferred`, when given, receives the first human's transferred face labels. Throws
/// std::invalid_argument when the model has no human segmentation.
inline ModelScores score_humans_through_points(const ModelData& data, const Samples& samples,
                                               std::vector<int>* transferred = nullptr) {
  if (data.humans.empty()) throw std::invalid_argument("no human segmentation");
  ModelScores out;
  out.model = data.model;
  out.category = data.category;
  ScoreMean mean;
  double segments = 0;
  for (std::size_t i = 0; i < data.humans.size(); ++i) {
    std::vector<int> labels(samples.size());
    for (std::size_t k = 0; k < samples.size(); ++k)
      labels[k] = data.humans[i].labels[static_cast<std::size_t>(samples.faces[k])];
    std::vector<int> faces = transfer_labels_to_faces(data.mesh, samples, labels);
    const Segmentation s = prepare(data.context, faces);
    for (const Segmentation& h : data.humans) mean.add(compare(data.context, s, h));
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

/// A fresh instance of a method: exactly one of the two pointers is set.
struct Method_instance {
  std::unique_ptr<Point_method> point;
  std::unique_ptr<Mesh_method> mesh;
};

inline Method_instance make_method(const std::string& name) {
  Method_instance m;
  if (name == "lcch") m.point = make_lcch_method();
  else if (name == "one_segment") m.point = std::make_unique<One_segment_method>();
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
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw std::invalid_argument("missing value after " + a);
      return args[++i];
    };
    const auto unsigned_value = [&](const std::string& v) { return parse_count_option(a, v); };
    if (a == "--data") o.data.dirs.push_back(value());
    else if (a == "--out") o.out_dir = value();
    else if (a == "--models") o.models = value();
    else if (a == "--points") o.points = static_cast<std::size_t>(unsigned_value(value()));
    else if (a == "--seed") o.seed = unsigned_value(value());
    else if (a == "--methods") {
      o.methods = split_list(value());
      methods_given = true;
    } else if (a == "--threads") o.threads = static_cast<unsigned>(unsigned_value(value()));
    else if (a == "--shard") o.shard = parse_shard(value());
    else if (a == "--face-normals") o.face_normals = true;
    else if (a == "--thumbnails") o.thumbnails = true;
    else if (a == "--param") {
      const std::string kv = value();
      const std::size_t eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--param: expected key=value, got '" + kv + "'");
      o.params[kv.substr(0, eq)] = kv.substr(eq + 1);
    } else if (a == "--merge") {
      o.merge = true;
      while (i + 1 < args.size() && args[i + 1].compare(0, 2, "--") != 0) o.merge_inputs.push_back(args[++i]);
    } else if (a == "--progress") {
      const std::string m = value();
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
      if (r.method != human_method_name() && r.error.empty()) r.error = std::string("thumbnail: ") + e.what();
  }
}

/// All rows of one model: Human, then the methods in order. A method that throws gets a row
/// with its error and no scores; a model that cannot be read gets such a row for every method.
inline std::vector<Result_row> run_model(const Runner_options& o, int model) {
  std::vector<Result_row> rows;
  const auto row_for = [&](const std::string& method) {
    Result_row r;
    r.model = model;
    r.category = category_of(model);
    r.method = method;
    r.scores.model = model;
    r.scores.category = r.category;
    return r;
  };
  ModelData data;
  Samples samples;
  try {
    data = load_model(o.data, model);
    samples = sample_uniform(data.mesh, o.points, model_seed(o.seed, model));
  } catch (const std::exception& e) {
    for (const auto& m : o.methods) {
      rows.push_back(row_for(m));
      rows.back().error = e.what();
    }
    return rows;
  }

  Result_row human = row_for(human_method_name());
  human.scores = score_humans(data);
  human.faces = data.mesh.faces.size();
  if (data.humans.empty()) human.error = "no human segmentation";
  rows.push_back(std::move(human));

  std::optional<Point_list> face_normals, estimated_normals;
  double estimated_normals_time = 0;
  if (o.face_normals) face_normals = sample_face_normals(data.mesh, samples);

  std::vector<Thumbnail_panel> thumbnail_panels;
  for (const auto& name : o.methods) {
    Result_row r = row_for(name);
    r.faces = data.mesh.faces.size();
    if (name == human_points_method_name()) {
      try {
        r.points = samples.size();
        std::vector<int> first;
        r.scores = score_humans_through_points(data, samples, &first);  // no time: not a method
        write_seg(seg_path(o.out_dir, name, model), first);
        if (o.thumbnails) thumbnail_panels.push_back({name, first});
      } catch (const std::exception& e) {
        r.error = e.what();
        r.scores = row_for(name).scores;
      }
      rows.push_back(std::move(r));
      continue;
    }
    try {
      Method_instance method = make_method(name);
      Stage_times times;
      std::vector<int> face_labels;
      if (method.point) {
        r.points = samples.size();
        const Point_list* normals = face_normals ? &*face_normals : nullptr;
        double normals_time = 0;
        if (!normals && method.point->needs_normals()) {
          if (!estimated_normals) {  // once per model, shared by the methods that need it
            const auto t = std::chrono::steady_clock::now();
            estimated_normals = estimate_point_normals(samples.points);
            estimated_normals_time = seconds_since(t);
          }
          normals = &*estimated_normals;
          normals_time = estimated_normals_time;
        }
        static const Method_parameters no_parameters;
        const auto start = std::chrono::steady_clock::now();
        std::vector<int> labels = method.point->segment(samples.points, normals,
                                                        method.point->takes_parameters() ? o.params : no_parameters, times);
        const double segment_time = seconds_since(start);
        if (labels.size() != samples.size())
          throw std::runtime_error("returned " + std::to_string(labels.size()) + " labels for " +
                                   std::to_string(samples.size()) + " points");
        if (times.empty()) times.add("segment", segment_time);
        if (normals_time > 0) times.add("normals", normals_time);
        times.time("transfer", [&] {
          fill_unlabelled(samples.points, labels);
          face_labels = transfer_labels_to_faces(data.mesh, samples, labels);
        });
        r.total_time = seconds_since(start) + normals_time;
      } else {
        const auto start = std::chrono::steady_clock::now();
        face_labels = method.mesh->segment(data.mesh, times);
        const double t = seconds_since(start);
        if (times.empty()) times.add("segment", t);
        r.total_time = t;
      }
      if (face_labels.size() != data.mesh.faces.size())
        throw std::runtime_error("returned " + std::to_string(face_labels.size()) + " face labels for " +
                                 std::to_string(data.mesh.faces.size()) + " faces");
      for (int l : face_labels)
        if (l < 0) throw std::runtime_error("left a face without a label");
      r.stage_times = times.stages();
      r.peak_rss_mb = peak_rss_mb();
      write_seg(seg_path(o.out_dir, name, model), face_labels);
      r.scores = score_against_humans(data, face_labels);
      if (o.thumbnails) thumbnail_panels.push_back({name, face_labels});
    } catch (const std::exception& e) {
      r.error = e.what();
      r.scores = row_for(name).scores;
    }
    rows.push_back(std::move(r));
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
    for (const auto& r : rows) {
      if (r.method == human_method_name()) continue;
      detail << ' ' << r.method << ' ';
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
      if (!r.error.empty()) warn_locked(r.method + " on model " + std::to_string(r.model) + ": " + r.error);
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
                 (o.face_normals ? "the faces'" : "estimated (by the method; the PCL peers get estimate_normals())") + ", threads: " + std::to_string(o.threads));
  info.push_back("methods: " + methods);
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
  for (const auto& m : o.methods) std::filesystem::create_directories(method_folder(o.out_dir, m));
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

/// Prints the "All" row of the main metrics per method.
inline void print_overall(std::ostream& os, const std::vector<Result_row>& rows) {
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
