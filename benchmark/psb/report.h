// Princeton Segmentation Benchmark: per-category summaries and CSV / Markdown reports.
//
// Every writer takes several methods (e.g. "Human", our method, peers), each a list of
// per-model scores; methods become column groups (CSV) or columns (Markdown).
// Standard library only.
#ifndef LCCH_PSB_REPORT_H
#define LCCH_PSB_REPORT_H

#include "psb/dataset.h"
#include "psb/evaluate.h"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <ostream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace psb {

enum class Metric { CD, Rm, Rf, HD, GCE, LCE, RI, Segments };

struct MetricInfo {
  Metric metric;
  const char* column;  ///< CSV column name
  const char* title;   ///< Markdown heading
};

/// The reported quantities, in report order.
inline const std::vector<MetricInfo>& metric_list() {
  static const std::vector<MetricInfo> m = {
      {Metric::CD, "CD", "Cut Discrepancy (CD)"},
      {Metric::Rm, "Rm", "Hamming distance, missing rate (Rm)"},
      {Metric::Rf, "Rf", "Hamming distance, false alarm rate (Rf)"},
      {Metric::HD, "HD", "Hamming distance (HD)"},
      {Metric::GCE, "GCE", "Global Consistency Error (GCE)"},
      {Metric::LCE, "LCE", "Local Consistency Error (LCE)"},
      {Metric::RI, "1-RI", "1 - Rand Index (1-RI)"},
      {Metric::Segments, "segments", "Number of segments"}};
  return m;
}

/// A metric of one model; none when the model has no comparison (or, for CD, no CD value).
inline std::optional<double> metric_value(const ModelScores& s, Metric m) {
  if (s.comparisons == 0 && m != Metric::Segments) return std::nullopt;
  switch (m) {
    case Metric::CD: return s.cd;
    case Metric::Rm: return s.rm;
    case Metric::Rf: return s.rf;
    case Metric::HD: return s.hd;
    case Metric::GCE: return s.gce;
    case Metric::LCE: return s.lce;
    case Metric::RI: return s.ri;
    case Metric::Segments: return s.num_segments;
  }
  return std::nullopt;
}

/// One method's scores ("Human", "LCCH", ...).
struct MethodResults {
  std::string name;
  std::vector<ModelScores> models;
};

/// Mean of a metric over the models of a category (empty name or "All": over all models) that
/// have a value; none when no model has one.
inline std::optional<double> category_mean(const std::vector<ModelScores>& models, const std::string& category,
                                           Metric m) {
  const bool all = category.empty() || category == "All";
  double sum = 0;
  std::size_t n = 0;
  for (const auto& s : models) {
    if (!all && s.category != category) continue;
    const auto v = metric_value(s, m);
    if (!v) continue;
    sum += *v;
    ++n;
  }
  if (n == 0) return std::nullopt;
  return sum / static_cast<double>(n);
}

/// Number of models of a category (or "All") with at least one comparison.
inline std::size_t category_count(const std::vector<ModelScores>& models, const std::string& category) {
  const bool all = category.empty() || category == "All";
  std::size_t n = 0;
  for (const auto& s : models)
    if ((all || s.category == category) && s.comparisons > 0) ++n;
  return n;
}

/// Categories present in any of the methods, in the benchmark's order.
inline std::vector<std::string> present_categories(const std::vector<MethodResults>& methods) {
  std::set<std::string> seen;
  for (const auto& m : methods)
    for (const auto& s : m.models) seen.insert(s.category);
  std::vector<std::string> out;
  for (const auto& c : categories())
    if (seen.count(c.name)) out.push_back(c.name);
  return out;
}

namespace detail {
inline std::string format_number(std::optional<double> v, int precision) {
  if (!v) return {};
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", precision, *v);
  return buf;
}
inline std::string csv_escape(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) {
    if (c == '"') o += '"';
    o += c;
  }
  return o + "\"";
}
inline void check_names(const std::vector<MethodResults>& methods) {
  std::set<std::string> names;
  for (const auto& m : methods)
    if (!names.insert(m.name).second) throw std::invalid_argument("psb report: duplicate method name '" + m.name + "'");
}
}  // namespace detail

/// CSV, one row per model (the union of the models of all methods, sorted by id):
///   model,category,<method>.CD,<method>.Rm,<method>.Rf,<method>.HD,<method>.GCE,<method>.LCE,
///   <method>.1-RI,<method>.segments,<method>.comparisons  (one group per method)
/// Empty cells where a method has no value (model not scored, or no CD).
inline void write_csv(std::ostream& os, const std::vector<MethodResults>& methods, int precision = 6) {
  detail::check_names(methods);
  std::vector<std::map<int, const ModelScores*>> index(methods.size());
  std::map<int, std::string> rows;
  for (std::size_t k = 0; k < methods.size(); ++k)
    for (const auto& s : methods[k].models) {
      index[k][s.model] = &s;
      rows[s.model] = s.category;
    }
  os << "model,category";
  for (const auto& m : methods) {
    for (const auto& info : metric_list()) os << ',' << detail::csv_escape(m.name + "." + info.column);
    os << ',' << detail::csv_escape(m.name + ".comparisons");
  }
  os << '\n';
  for (const auto& [model, category] : rows) {
    os << model << ',' << detail::csv_escape(category);
    for (std::size_t k = 0; k < methods.size(); ++k) {
      const auto it = index[k].find(model);
      for (const auto& info : metric_list()) {
        os << ',';
        if (it != index[k].end()) os << detail::format_number(metric_value(*it->second, info.metric), precision);
      }
      os << ',';
      if (it != index[k].end()) os << it->second->comparisons;
    }
    os << '\n';
  }
}

/// Markdown: one table per metric, categories as rows plus an "All" row (mean over all models,
/// not over categories), methods as columns.
inline void write_markdown(std::ostream& os, const std::vector<MethodResults>& methods, int precision = 4,
                           const std::string& title = "Princeton Segmentation Benchmark") {
  detail::check_names(methods);
  std::vector<std::string> rows = present_categories(methods);
  rows.push_back("All");
  os << "# " << title << "\n\n";
  os << "Per model: mean over the comparisons with the human segmentations; per category and \"All\": "
        "mean over the models (CD: over the models with a value).\n";
  for (const auto& info : metric_list()) {
    os << "\n## " << info.title << "\n\n| category | models |";
    for (const auto& m : methods) os << ' ' << m.name << " |";
    os << "\n|---|---|";
    for (std::size_t k = 0; k < methods.size(); ++k) os << "---|";
    os << '\n';
    for (const auto& row : rows) {
      std::size_t n = 0;
      for (const auto& m : methods) n = std::max(n, category_count(m.models, row));
      os << "| " << row << " | " << n << " |";
      for (const auto& m : methods) {
        const std::string v = detail::format_number(category_mean(m.models, row, info.metric), precision);
        os << ' ' << (v.empty() ? "-" : v) << " |";
      }
      os << '\n';
    }
  }
}

inline void write_csv(const std::string& path, const std::vector<MethodResults>& methods, int precision = 6) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("psb::write_csv: cannot open '" + path + "' for writing");
  write_csv(f, methods, precision);
  if (!f) throw std::runtime_error("psb::write_csv: error while writing '" + path + "'");
}

inline void write_markdown(const std::string& path, const std::vector<MethodResults>& methods, int precision = 4,
                           const std::string& title = "Princeton Segmentation Benchmark") {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("psb::write_markdown: cannot open '" + path + "' for writing");
  write_markdown(f, methods, precision, title);
  if (!f) throw std::runtime_error("psb::write_markdown: error while writing '" + path + "'");
}

}  // namespace psb

#endif  // LCCH_PSB_REPORT_H
