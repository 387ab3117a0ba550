// psb_folds: the 5-fold check of variants of a method, over psb_benchmark runs at several seeds.
//
//   psb_folds --variant NAME=DIR[,DIR...] --variant NAME=DIR[,DIR...] ... [--reference NAME]
//             [--method lcch] [--metric 1-RI] [--corruption clean[,COND...]] [--out FILE]
//
// Each variant is one psb_benchmark run folder (its results.csv) per sampling seed, the seeds in
// the same order for every variant. A model's score is its mean over the --corruption conditions
// (default: the clean run alone). Per seed, the 5-fold check (psb/folds.h) chooses, on each
// fold, the variant of least mean score on the other four folds and scores it on the fold;
// the held-out gain is the reference's mean (the first variant unless --reference) minus that
// held-out score. Prints a Markdown table: per variant its mean per seed and over the seeds,
// then the held-out score and gain per seed and their mean, and which variant each fold chose.

#include "psb/command_line.h"
#include "psb/folds.h"
#include "psb/report.h"
#include "psb/results.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

void usage(std::ostream& os) {
  os << "usage: psb_folds --variant NAME=DIR[,DIR...] [--variant ...] [--reference NAME]\n"
        "                 [--method M] [--metric COLUMN] [--corruption LIST] [--out FILE]\n"
        "  --variant NAME=DIRS  a variant: its psb_benchmark run folders, one per seed (same seed order\n"
        "                       for every variant); at least one variant\n"
        "  --reference NAME     the variant the held-out gain is measured against (default: the first)\n"
        "  --method M           the method's rows to read (default lcch)\n"
        "  --metric COLUMN      CD, HD, GCE, LCE, 1-RI or segments (default 1-RI)\n"
        "  --corruption LIST    comma-separated conditions, clean for the clean run, a --corrupt\n"
        "                       condition of the runs otherwise: a model scores its mean over them\n"
        "                       (default clean)\n"
        "  --out FILE           write the table there instead of standard output\n";
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

psb::Metric metric_named(const std::string& column) {
  for (const auto& info : psb::metric_list())
    if (column == info.column) return info.metric;
  throw std::invalid_argument("--metric: unknown column '" + column + "'");
}

// The scores of `method` in the run folder `dir`, by model: the mean of its rows in the
// `conditions` ("clean" for the clean run, else a --corrupt condition); a failed or unscored row,
// or a model without a row in every condition, is an error.
std::map<int, double> read_scores(const std::string& dir, const std::string& method, psb::Metric metric,
                                  const std::vector<std::string>& conditions) {
  std::map<int, std::map<std::string, double>> by_model;
  for (const auto& file : psb::result_files(dir))
    for (const auto& row : psb::read_results_csv(file)) {
      const std::string condition = row.corruption.empty() ? "clean" : row.corruption;
      if (row.method != method || std::find(conditions.begin(), conditions.end(), condition) == conditions.end())
        continue;
      const auto v = psb::metric_value(row.scores, metric);
      if (!row.error.empty() || !v)
        throw std::runtime_error(dir + ": model " + std::to_string(row.model) + " has no score for " + method +
                                 " (" + condition + ")");
      by_model[row.model][condition] = *v;
    }
  std::map<int, double> scores;
  for (const auto& m : by_model) {
    if (m.second.size() != conditions.size())
      throw std::runtime_error(dir + ": model " + std::to_string(m.first) + " lacks a condition of --corruption");
    double sum = 0;
    for (const auto& c : m.second) sum += c.second;
    scores[m.first] = sum / double(conditions.size());
  }
  if (scores.empty()) throw std::runtime_error(dir + ": no row of method '" + method + "'");
  return scores;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::pair<std::string, std::vector<std::string>>> specs;
  std::string reference, method = "lcch", metric_column = "1-RI", out_path;
  std::vector<std::string> conditions = {"clean"};
  try {
    psb::Arguments args(argc, argv);
    while (args.next()) {
      const std::string& a = args.option();
      if (a == "-h" || a == "--help") {
        usage(std::cout);
        return 0;
      } else if (a == "--variant") {
        const std::string v = args.value();
        const std::size_t eq = v.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == v.size())
          throw std::invalid_argument("--variant: expected NAME=DIR[,DIR...], got '" + v + "'");
        specs.emplace_back(v.substr(0, eq), split(v.substr(eq + 1), ','));
      } else if (a == "--reference") {
        reference = args.value();
      } else if (a == "--method") {
        method = args.value();
      } else if (a == "--metric") {
        metric_column = args.value();
      } else if (a == "--corruption") {
        conditions = split(args.value(), ',');
        if (conditions.empty()) throw std::invalid_argument("--corruption: give at least one condition");
      } else if (a == "--out") {
        out_path = args.value();
      } else {
        throw std::invalid_argument("unknown argument '" + a + "'");
      }
    }
    if (specs.empty()) throw std::invalid_argument("give at least one --variant");
    for (const auto& s : specs)
      if (s.second.size() != specs.front().second.size())
        throw std::invalid_argument("variant '" + s.first + "' has " + std::to_string(s.second.size()) +
                                    " seeds, '" + specs.front().first + "' " +
                                    std::to_string(specs.front().second.size()));
  } catch (const std::exception& e) {
    std::cerr << "psb_folds: " << e.what() << "\n";
    usage(std::cerr);
    return 2;
  }

  try {
    const psb::Metric metric = metric_named(metric_column);
    std::vector<psb::Variant_scores> variants;
    std::size_t ref = 0;
    for (const auto& s : specs) {
      if (s.first == reference) ref = variants.size();
      psb::Variant_scores v;
      v.name = s.first;
      for (const auto& dir : s.second) v.seeds.push_back(read_scores(dir, method, metric, conditions));
      variants.push_back(std::move(v));
    }
    if (!reference.empty() && variants[ref].name != reference)
      throw std::invalid_argument("--reference: no variant named '" + reference + "'");
    const std::size_t seeds = variants.front().seeds.size();

    std::ostringstream os;
    os << "| variant |";
    for (std::size_t s = 0; s < seeds; ++s) os << " seed " << s + 1 << " |";
    os << " mean | against " << variants[ref].name << " |\n|---|";
    for (std::size_t s = 0; s <= seeds + 1; ++s) os << "---|";
    os << '\n';
    std::vector<psb::Fold_check> checks;
    for (std::size_t s = 0; s < seeds; ++s) checks.push_back(psb::check_folds(variants, s));
    for (std::size_t v = 0; v < variants.size(); ++v) {
      double mean = 0., ref_mean = 0.;
      os << "| " << variants[v].name << " |";
      for (std::size_t s = 0; s < seeds; ++s) {
        os << ' ' << number(checks[s].means[v]) << " |";
        mean += checks[s].means[v] / double(seeds);
        ref_mean += checks[s].means[ref] / double(seeds);
      }
      os << ' ' << number(mean) << " | " << (v == ref ? std::string("-") : number(mean - ref_mean)) << " |\n";
    }
    double held_out = 0., gain = 0.;
    os << "| 5-fold held out |";
    for (std::size_t s = 0; s < seeds; ++s) {
      os << ' ' << number(checks[s].held_out) << " |";
      held_out += checks[s].held_out / double(seeds);
      gain += (checks[s].means[ref] - checks[s].held_out) / double(seeds);
    }
    os << ' ' << number(held_out) << " | gain " << number(gain) << " |\n\nchosen per fold (seed: folds 1-5):";
    for (std::size_t s = 0; s < seeds; ++s) {
      os << (s == 0 ? " " : "; ") << s + 1 << ":";
      for (int c : checks[s].chosen) os << ' ' << variants[std::size_t(c)].name;
    }
    os << '\n';
    if (out_path.empty())
      std::cout << os.str();
    else {
      std::ofstream f(out_path);
      f << os.str();
      if (!f) throw std::runtime_error("cannot write '" + out_path + "'");
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "psb_folds: error: " << e.what() << "\n";
    return 1;
  }
}
