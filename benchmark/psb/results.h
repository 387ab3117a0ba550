// Princeton Segmentation Benchmark runner: result rows, their CSV file, merging shards, and the
// Markdown summary and bar charts made from them.
//
// results.csv holds one row per model and method ("Human" included: the human segmentations
// scored against each other), with the columns
//   model, category, method, corruption, CD, Rm, Rf, HD, GCE, LCE, 1-RI, segments, points,
//   time_<stage>... (seconds; the union of the stages of all rows), total_time (seconds),
//   peak_rss_mb (the process's peak resident set so far, getrusage ru_maxrss),
//   faces (the faces scored), comparisons (human segmentations scored against), error (empty
//   when it ran).
// Empty cells: no value (CD without a cut on either side, Human's points and times, a failed run).
// corruption: empty for the clean run; a condition of --corrupt (corruption.h) for the method
// run on the corrupted points; "clean@<condition>" for the clean run's labels scored on the faces
// the condition scores (a one-sided view), the reference the condition is compared with. A CSV
// without the column (older runs) is all clean.
// The CSV is everything: summaries and charts are regenerated from it (psb_benchmark --merge).
//
// Standard library and libpng (chart.h) only.
#ifndef LCCH_PSB_RESULTS_H
#define LCCH_PSB_RESULTS_H

#include "psb/chart.h"
#include "psb/dataset.h"
#include "psb/evaluate.h"
#include "psb/report.h"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <istream>
#include <map>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace psb {

inline const std::string& human_method_name() {
  static const std::string name = "Human";
  return name;
}

/// One model scored for one method.
struct Result_row {
  int model = 0;
  std::string category;
  std::string method;
  /// Empty: the clean run; else the --corrupt condition, or clean_reference_name() of one.
  std::string corruption;
  /// Averaged over the human segmentations of the model; scores.comparisons == 0 when not scored.
  ModelScores scores;
  std::size_t points = 0;  ///< points given to a point method; 0 for a mesh method and Human
  std::size_t faces = 0;
  std::vector<std::pair<std::string, double>> stage_times;  ///< seconds
  std::optional<double> total_time;                         ///< seconds
  std::optional<double> peak_rss_mb;
  std::string error;  ///< why the method produced no segmentation; empty when it ran
};

/// The corruption of the clean run's labels scored on the faces that `condition` scores.
inline std::string clean_reference_name(const std::string& condition) { return "clean@" + condition; }

/// The rows of the clean run (the per-category tables, charts and times are theirs).
inline std::vector<Result_row> clean_rows(const std::vector<Result_row>& rows) {
  std::vector<Result_row> out;
  for (const auto& r : rows)
    if (r.corruption.empty()) out.push_back(r);
  return out;
}

/// Corruptions in report order: the clean run ("") first, then in the order of their first row,
/// each reference "clean@c" right after its condition c.
inline std::vector<std::string> corruption_order(const std::vector<Result_row>& rows) {
  std::vector<std::string> seen;
  for (const auto& r : rows)
    if (std::find(seen.begin(), seen.end(), r.corruption) == seen.end()) seen.push_back(r.corruption);
  std::vector<std::string> order = {""};
  const std::string prefix = clean_reference_name("");
  for (const auto& c : seen) {
    if (c.empty() || c.compare(0, prefix.size(), prefix) == 0) continue;
    order.push_back(c);
    if (std::find(seen.begin(), seen.end(), clean_reference_name(c)) != seen.end())
      order.push_back(clean_reference_name(c));
  }
  for (const auto& c : seen)  // a reference whose condition has no row (all failed? merged?)
    if (std::find(order.begin(), order.end(), c) == order.end()) order.push_back(c);
  return order;
}

/// Methods in report order: Human first, then in the order of their first row.
inline std::vector<std::string> method_order(const std::vector<Result_row>& rows) {
  std::vector<std::string> order;
  bool human = false;
  for (const auto& r : rows) {
    if (r.method == human_method_name()) {
      human = true;
      continue;
    }
    if (std::find(order.begin(), order.end(), r.method) == order.end()) order.push_back(r.method);
  }
  if (human) order.insert(order.begin(), human_method_name());
  return order;
}

/// Sorts rows by model id, then by corruption in corruption_order(), then by method in
/// method_order().
inline void sort_rows(std::vector<Result_row>& rows) {
  const std::vector<std::string> order = method_order(rows), corruptions = corruption_order(rows);
  const auto rank = [&](const std::string& m) { return std::find(order.begin(), order.end(), m) - order.begin(); };
  const auto corruption_rank = [&](const std::string& c) {
    return std::find(corruptions.begin(), corruptions.end(), c) - corruptions.begin();
  };
  std::stable_sort(rows.begin(), rows.end(), [&](const Result_row& a, const Result_row& b) {
    if (a.model != b.model) return a.model < b.model;
    if (a.corruption != b.corruption) return corruption_rank(a.corruption) < corruption_rank(b.corruption);
    return rank(a.method) < rank(b.method);
  });
}

/// Stage names of all rows, in the order of their first appearance.
inline std::vector<std::string> stage_names(const std::vector<Result_row>& rows) {
  std::vector<std::string> names;
  for (const auto& r : rows)
    for (const auto& s : r.stage_times)
      if (std::find(names.begin(), names.end(), s.first) == names.end()) names.push_back(s.first);
  return names;
}

namespace detail {

inline std::string number_cell(std::optional<double> v) {
  if (!v) return {};
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", *v);
  return buf;
}

/// Splits one CSV line (RFC 4180 quoting, no newline inside a field).
inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else if (c != '\r') {
      cells.back() += c;
    }
  }
  return cells;
}

inline std::optional<double> parse_cell(const std::string& cell, const std::string& where) {
  if (cell.empty()) return std::nullopt;
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(cell, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != cell.size()) throw std::runtime_error(where + ": not a number: '" + cell + "'");
  return v;
}

inline std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  return s;
}

}  // namespace detail

inline void write_results_csv(std::ostream& os, const std::vector<Result_row>& rows) {
  const std::vector<std::string> stages = stage_names(rows);
  os << "model,category,method,corruption";
  for (const auto& info : metric_list()) os << ',' << info.column;  // CD ... 1-RI, segments
  os << ",points";
  for (const auto& s : stages) os << ',' << detail::csv_escape("time_" + s);
  os << ",total_time,peak_rss_mb,faces,comparisons,error\n";
  for (const auto& r : rows) {
    os << r.model << ',' << detail::csv_escape(r.category) << ',' << detail::csv_escape(r.method) << ','
       << detail::csv_escape(r.corruption);
    for (const auto& info : metric_list()) os << ',' << detail::number_cell(metric_value(r.scores, info.metric));
    os << ',';
    if (r.points > 0) os << r.points;
    for (const auto& s : stages) {
      os << ',';
      for (const auto& t : r.stage_times)
        if (t.first == s) os << detail::number_cell(t.second);
    }
    os << ',' << detail::number_cell(r.total_time) << ',' << detail::number_cell(r.peak_rss_mb) << ',' << r.faces
       << ',' << r.scores.comparisons << ',' << detail::csv_escape(detail::one_line(r.error)) << '\n';
  }
}

inline void write_results_csv(const std::string& path, const std::vector<Result_row>& rows) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("psb::write_results_csv: cannot open '" + path + "' for writing");
  write_results_csv(f, rows);
  if (!f) throw std::runtime_error("psb::write_results_csv: error while writing '" + path + "'");
}

/// Reads a CSV written by write_results_csv; `source` names it in error messages.
inline std::vector<Result_row> read_results_csv(std::istream& in, const std::string& source) {
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(source + ": empty file");
  const std::vector<std::string> header = detail::split_csv_line(line);
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  for (const char* required : {"model", "method"})
    if (!column.count(required)) throw std::runtime_error(source + ": no column '" + required + "'");
  std::vector<Result_row> rows;
  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = detail::split_csv_line(line);
    const std::string where = source + ", line " + std::to_string(line_number);
    const auto cell = [&](const std::string& name) -> std::string {
      const auto it = column.find(name);
      return it != column.end() && it->second < cells.size() ? cells[it->second] : std::string();
    };
    const auto number = [&](const std::string& name) { return detail::parse_cell(cell(name), where); };
    Result_row r;
    const auto model = number("model");
    if (!model) throw std::runtime_error(where + ": no model id");
    r.model = static_cast<int>(*model);
    r.method = cell("method");
    if (r.method.empty()) throw std::runtime_error(where + ": no method");
    r.corruption = cell("corruption");
    r.category = column.count("category") ? cell("category") : category_of(r.model);
    ModelScores& s = r.scores;
    s.model = r.model;
    s.category = r.category;
    s.cd = number("CD");
    s.rm = number("Rm").value_or(0);
    s.rf = number("Rf").value_or(0);
    s.hd = number("HD").value_or(0);
    s.gce = number("GCE").value_or(0);
    s.lce = number("LCE").value_or(0);
    s.ri = number("1-RI").value_or(0);
    s.num_segments = number("segments").value_or(0);
    s.comparisons = static_cast<std::size_t>(number("comparisons").value_or(number("1-RI") ? 1 : 0));
    s.cd_comparisons = s.cd ? s.comparisons : 0;
    r.points = static_cast<std::size_t>(number("points").value_or(0));
    r.faces = static_cast<std::size_t>(number("faces").value_or(0));
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i].compare(0, 5, "time_") == 0 && i < cells.size())
        if (const auto t = detail::parse_cell(cells[i], where)) r.stage_times.emplace_back(header[i].substr(5), *t);
    r.total_time = number("total_time");
    r.peak_rss_mb = number("peak_rss_mb");
    r.error = cell("error");
    rows.push_back(std::move(r));
  }
  return rows;
}

inline std::vector<Result_row> read_results_csv(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("psb::read_results_csv: cannot open '" + path + "'");
  return read_results_csv(f, path);
}

/// The result CSVs of a run folder: its shard files results.shard-<i>-of-<n>.csv when it has
/// any, otherwise its results.csv (a file path is taken as it is). Sorted by name.
inline std::vector<std::string> result_files(const std::string& path) {
  namespace fs = std::filesystem;
  if (fs::is_regular_file(path)) return {path};
  if (!fs::is_directory(path)) throw std::runtime_error("psb: no such folder or file '" + path + "'");
  std::vector<std::string> shards;
  for (const auto& e : fs::directory_iterator(path)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.compare(0, 14, "results.shard-") == 0 && e.path().extension() == ".csv")
      shards.push_back(e.path().string());
  }
  std::sort(shards.begin(), shards.end());
  if (!shards.empty()) return shards;
  const fs::path single = fs::path(path) / "results.csv";
  if (fs::is_regular_file(single)) return {single.string()};
  throw std::runtime_error("psb: no results.csv nor results.shard-*.csv in '" + path + "'");
}

/// Concatenates row sets; a (model, method, corruption) seen again is dropped (the first one is kept)
/// and counted in `duplicates`. The result is sorted (sort_rows).
inline std::vector<Result_row> merge_rows(const std::vector<std::vector<Result_row>>& parts,
                                          std::size_t* duplicates = nullptr) {
  std::vector<Result_row> out;
  std::set<std::tuple<int, std::string, std::string>> seen;
  std::size_t dropped = 0;
  for (const auto& part : parts)
    for (const auto& r : part) {
      if (seen.insert({r.model, r.method, r.corruption}).second)
        out.push_back(r);
      else
        ++dropped;
    }
  if (duplicates) *duplicates = dropped;
  sort_rows(out);
  return out;
}

/// Per method (in method_order()), the scores of the clean rows that ran, for report.h.
inline std::vector<MethodResults> method_results(const std::vector<Result_row>& rows) {
  std::vector<MethodResults> out;
  for (const auto& m : method_order(rows)) {
    MethodResults mr{m, {}};
    for (const auto& r : rows)
      if (r.method == m && r.corruption.empty() && r.error.empty()) mr.models.push_back(r.scores);
    out.push_back(std::move(mr));
  }
  return out;
}

// ------------------------------------------------------------------------------------------
// Charts
// ------------------------------------------------------------------------------------------

/// The four charts of Fig. 10 (CD, consistency error, HD, 1-RI), each the mean over all models
/// per method, written as chart_cd.png, chart_ce.png, chart_hd.png, chart_ri.png and the four
/// together as fig10.png. Returns the file names (relative to out_dir).
inline std::vector<std::string> write_charts(const std::string& out_dir, const std::vector<Result_row>& rows) {
  const std::vector<MethodResults> methods = method_results(rows);
  if (methods.empty()) return {};
  chart::Bar_chart base;
  for (std::size_t k = 0; k < methods.size(); ++k) {
    base.groups.push_back(methods[k].name);
    if (methods[k].name == human_method_name()) base.reference_group = static_cast<int>(k);
  }
  const auto series = [&](const char* name, Metric m) {
    chart::Series s{name, {}};
    for (const auto& mr : methods) s.values.push_back(category_mean(mr.models, "All", m));
    return s;
  };
  std::size_t models = 0;
  for (const auto& mr : methods) models = std::max(models, category_count(mr.models, "All"));
  const std::string over = ", mean over " + std::to_string(models) + " models";
  struct Spec {
    const char* file;
    std::string title;
    std::vector<chart::Series> series;
  };
  const std::vector<Spec> specs = {
      {"chart_cd.png", "(a) Cut Discrepancy (CD)" + over, {series("CD", Metric::CD)}},
      {"chart_ce.png", "(b) Consistency Error" + over, {series("GCE", Metric::GCE), series("LCE", Metric::LCE)}},
      {"chart_hd.png", "(c) Hamming Distance (HD)" + over, {series("HD", Metric::HD)}},
      {"chart_ri.png", "(d) Rand Index (1-RI)" + over, {series("1-RI", Metric::RI)}}};
  std::vector<std::string> files;
  std::vector<chart::Image> images;
  for (const auto& spec : specs) {
    chart::Bar_chart c = base;
    c.title = spec.title;
    c.series = spec.series;
    images.push_back(chart::render_bar_chart(c));
    chart::write_png((std::filesystem::path(out_dir) / spec.file).string(), images.back());
    files.push_back(spec.file);
  }
  chart::write_png((std::filesystem::path(out_dir) / "fig10.png").string(), chart::tile(images, 2));
  files.push_back("fig10.png");
  return files;
}

// ------------------------------------------------------------------------------------------
// Markdown summary
// ------------------------------------------------------------------------------------------

/// The mean of a quantity over the rows of one method and corruption that ran and have a value,
/// and how many they are.
inline std::pair<std::optional<double>, std::size_t> corruption_cell(const std::vector<Result_row>& rows,
                                                                     const std::string& method,
                                                                     const std::string& corruption,
                                                                     const std::optional<Metric>& metric) {
  double sum = 0;
  std::size_t n = 0;
  for (const auto& r : rows) {
    if (r.method != method || r.corruption != corruption || !r.error.empty()) continue;
    const std::optional<double> v = metric ? metric_value(r.scores, *metric) : r.total_time;
    if (!v) continue;
    sum += *v;
    ++n;
  }
  return {n ? std::optional<double>(sum / static_cast<double>(n)) : std::nullopt, n};
}

/// The section of summary.md comparing each --corrupt condition with the clean run: one table, a
/// block of rows per quantity (1-RI first), a row per method, a column per corruption in
/// corruption_order(). Nothing when the rows are all clean.
inline void write_corruption_table(std::ostream& os, const std::vector<Result_row>& rows) {
  const std::vector<std::string> corruptions = corruption_order(rows);
  if (corruptions.size() < 2) return;
  struct Quantity {
    const char* name;
    std::optional<Metric> metric;  ///< none: the total time
    int precision;
  };
  const std::vector<Quantity> quantities = {{"1-RI", Metric::RI, 4},     {"CD", Metric::CD, 4},
                                            {"HD", Metric::HD, 4},       {"GCE", Metric::GCE, 4},
                                            {"LCE", Metric::LCE, 4},     {"segments", Metric::Segments, 2},
                                            {"time (s)", std::nullopt, 3}};
  os << "\n## Corruptions (mean over the models)\n\n| quantity | method |";
  for (const auto& c : corruptions) os << ' ' << (c.empty() ? "clean" : c) << " |";
  os << "\n|---|---|";
  for (std::size_t k = 0; k < corruptions.size(); ++k) os << "---|";
  os << '\n';
  for (const auto& q : quantities)
    for (const auto& m : method_order(rows)) {
      std::vector<std::string> cells;
      const std::size_t clean_count = corruption_cell(rows, m, "", q.metric).second;
      for (const auto& c : corruptions) {
        const auto [mean, n] = corruption_cell(rows, m, c, q.metric);
        std::string cell = mean ? detail::format_number(mean, q.precision) : "-";
        if (mean && n < clean_count) cell += " (" + std::to_string(n) + ")";
        cells.push_back(cell);
      }
      if (std::all_of(cells.begin(), cells.end(), [](const std::string& x) { return x == "-"; })) continue;
      os << "| " << q.name << " | " << m << " |";
      for (const auto& cell : cells) os << ' ' << cell << " |";
      os << '\n';
    }
  os << "\nEach condition's points are the clean run's samples corrupted (benchmark/README.md, `--corrupt`), "
        "the same for every point method. `clean@c`: the clean run's labels scored on the faces that c scores "
        "(those that kept a sample in its one-sided view), the reference to compare c with. Mesh methods see the "
        "mesh, not the points: they have no corrupted run. (n): the models in a mean when fewer than in the clean "
        "run's (the others failed, see Failures; CD: the models with a value).\n";
}

/// summary.md: `run_info` lines as a list, the tables of report.h (one per metric, categories as
/// rows and an "All" row, methods as columns) of the clean run, the corruption table, the mean
/// time per model, stage times, peak memory, failures, and the charts (`chart_files`, relative to
/// the summary).
inline void write_summary(std::ostream& os, const std::vector<Result_row>& all_rows, const std::vector<std::string>& run_info,
                          const std::vector<std::string>& chart_files) {
  const std::vector<Result_row> rows = clean_rows(all_rows);
  const std::vector<MethodResults> methods = method_results(rows);
  std::ostringstream tables;
  write_markdown(tables, methods, 4, "Princeton Segmentation Benchmark: psb_benchmark");
  std::string text = tables.str();
  const std::size_t title_end = text.find("\n\n");
  os << text.substr(0, title_end + 2);
  if (!run_info.empty()) {
    for (const auto& l : run_info) os << "- " << l << '\n';
    os << '\n';
  }
  os << text.substr(title_end + 2);
  write_corruption_table(os, all_rows);

  // Time: mean total time per model, per category and method (Human and the references, which
  // have no time in any row, are left out).
  std::vector<std::string> timed;
  for (const auto& m : method_order(rows))
    if (m != human_method_name() &&
        std::any_of(rows.begin(), rows.end(), [&](const Result_row& r) { return r.method == m && r.total_time; }))
      timed.push_back(m);
  if (!timed.empty()) {
    std::vector<std::string> cats = present_categories(methods);
    cats.push_back("All");
    os << "\n## Time per model (seconds, mean)\n\n| category |";
    for (const auto& m : timed) os << ' ' << m << " |";
    os << "\n|---|";
    for (std::size_t k = 0; k < timed.size(); ++k) os << "---|";
    os << '\n';
    for (const auto& c : cats) {
      os << "| " << c << " |";
      for (const auto& m : timed) {
        double sum = 0;
        std::size_t n = 0;
        for (const auto& r : rows)
          if (r.method == m && r.total_time && r.error.empty() && (c == "All" || r.category == c)) {
            sum += *r.total_time;
            ++n;
          }
        os << ' ' << (n ? detail::format_number(sum / static_cast<double>(n), 3) : "-") << " |";
      }
      os << '\n';
    }
    const std::vector<std::string> stages = stage_names(rows);
    os << "\n## Stages (seconds per model, mean over all models)\n\n| method |";
    for (const auto& s : stages) os << ' ' << s << " |";
    os << " total | peak RSS (MB) |\n|---|";
    for (std::size_t k = 0; k < stages.size() + 2; ++k) os << "---|";
    os << '\n';
    for (const auto& m : timed) {
      os << "| " << m << " |";
      for (const auto& s : stages) {
        double sum = 0;
        std::size_t n = 0;
        for (const auto& r : rows)
          if (r.method == m && r.error.empty())
            for (const auto& t : r.stage_times)
              if (t.first == s) {
                sum += t.second;
                ++n;
              }
        os << ' ' << (n ? detail::format_number(sum / static_cast<double>(n), 3) : "-") << " |";
      }
      double sum = 0, peak = 0;
      std::size_t n = 0;
      for (const auto& r : rows)
        if (r.method == m && r.error.empty()) {
          if (r.total_time) {
            sum += *r.total_time;
            ++n;
          }
          if (r.peak_rss_mb) peak = std::max(peak, *r.peak_rss_mb);
        }
      os << ' ' << (n ? detail::format_number(sum / static_cast<double>(n), 3) : "-") << " | "
         << (peak > 0 ? detail::format_number(peak, 0) : "-") << " |\n";
    }
    os << "\nTotal time: the method's call plus, for point methods, the estimated normals they asked for and the "
          "transfer of the labels to the faces (sampling excluded). Peak RSS: the process's peak when the row was "
          "written (getrusage), shared by the models run in parallel.\n";
  }

  std::vector<const Result_row*> failed;
  for (const auto& r : all_rows)
    if (!r.error.empty()) failed.push_back(&r);
  if (!failed.empty()) {
    os << "\n## Failures (left out of the tables)\n\n";
    for (const auto* r : failed)
      os << "- " << r->method << (r->corruption.empty() ? "" : " [" + r->corruption + "]") << " on model "
         << r->model << ": " << r->error << '\n';
  }
  if (!chart_files.empty()) {
    // The combined figure (the last file) is shown, the single charts are linked.
    os << "\n## Charts (as the paper's Fig. 10)\n\n![" << chart_files.back() << "](" << chart_files.back() << ")\n\n";
    for (std::size_t k = 0; k + 1 < chart_files.size(); ++k)
      os << (k ? ", " : "Single charts: ") << '[' << chart_files[k] << "](" << chart_files[k] << ')';
    os << '\n';
  }
}

inline void write_summary(const std::string& path, const std::vector<Result_row>& rows,
                          const std::vector<std::string>& run_info, const std::vector<std::string>& chart_files) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("psb::write_summary: cannot open '" + path + "' for writing");
  write_summary(f, rows, run_info, chart_files);
  if (!f) throw std::runtime_error("psb::write_summary: error while writing '" + path + "'");
}

/// The folder of the per-model thumbnails (psb_benchmark --thumbnails), inside the output folder.
inline const char* thumbnail_folder() { return "thumbnails"; }

/// Appends to the summary a section with the thumbnail of every model of `rows` that has one in
/// <out_dir>/thumbnails (the first human segmentation beside each method's labels).
inline void write_thumbnail_section(std::ostream& os, const std::string& out_dir, const std::vector<Result_row>& rows) {
  std::vector<std::pair<int, std::string>> models;
  for (const auto& r : rows)
    if (models.empty() || models.back().first != r.model) models.emplace_back(r.model, r.category);
  std::sort(models.begin(), models.end());
  models.erase(std::unique(models.begin(), models.end()), models.end());
  bool header = false;
  for (const auto& [model, category] : models) {
    const std::string file = std::string(thumbnail_folder()) + "/" + std::to_string(model) + ".png";
    if (!std::filesystem::exists(std::filesystem::path(out_dir) / file)) continue;
    if (!header) {
      os << "\n## Thumbnails (the first human segmentation, then each method; colours matched to the human's)\n\n"
            "| model | category | segmentations |\n|---|---|---|\n";
      header = true;
    }
    os << "| " << model << " | " << category << " | ![" << model << "](" << file << ") |\n";
  }
}

/// Writes summary.md and the charts of `rows` into out_dir (created).
inline void write_reports(const std::string& out_dir, const std::vector<Result_row>& rows,
                          const std::vector<std::string>& run_info) {
  std::filesystem::create_directories(out_dir);
  const std::vector<std::string> charts = write_charts(out_dir, rows);
  const std::string path = (std::filesystem::path(out_dir) / "summary.md").string();
  write_summary(path, rows, run_info, charts);
  std::ofstream f(path, std::ios::app);
  write_thumbnail_section(f, out_dir, rows);
  if (!f) throw std::runtime_error("psb::write_reports: error while writing '" + path + "'");
}

}  // namespace psb

#endif  // LCCH_PSB_RESULTS_H
