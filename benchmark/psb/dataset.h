// Princeton Segmentation Benchmark data folder: categories, models, human segmentation files.
//
// Layout (see the data README): <dir>/off/<N>.off, <dir>/seg/<N>/<N>_<k>.seg.
// Standard library only.
#ifndef LCCH_PSB_DATASET_H
#define LCCH_PSB_DATASET_H

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace psb {

struct Category {
  const char* name;
  int first, last;  ///< model ids, inclusive
};

/// The 19 categories of the benchmark, in the benchmark's order (Spring, 261-280, is excluded
/// from the release and from the paper's study).
inline const std::vector<Category>& categories() {
  static const std::vector<Category> c = {
      {"Human", 1, 20},       {"Cup", 21, 40},        {"Glasses", 41, 60},   {"Airplane", 61, 80},
      {"Ant", 81, 100},       {"Chair", 101, 120},    {"Octopus", 121, 140}, {"Table", 141, 160},
      {"Teddy", 161, 180},    {"Hand", 181, 200},     {"Plier", 201, 220},   {"Fish", 221, 240},
      {"Bird", 241, 260},     {"Armadillo", 281, 300}, {"Bust", 301, 320},   {"Mech", 321, 340},
      {"Bearing", 341, 360},  {"Vase", 361, 380},     {"Fourleg", 381, 400}};
  return c;
}

/// Category name of a model id; empty for ids outside the benchmark (including Spring 261-280).
inline std::string category_of(int model) {
  for (const auto& c : categories())
    if (model >= c.first && model <= c.last) return c.name;
  return {};
}

/// Index of a category in categories(), or -1.
inline int category_index(const std::string& name) {
  const auto& cs = categories();
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const std::string n = cs[i].name;
    if (n.size() == name.size() &&
        std::equal(n.begin(), n.end(), name.begin(), [](char a, char b) {
          return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
        }))
      return static_cast<int>(i);
  }
  return -1;
}

inline std::string off_path(const std::string& data_dir, int model) {
  return (std::filesystem::path(data_dir) / "off" / (std::to_string(model) + ".off")).string();
}

/// Models of the benchmark with a mesh in <data_dir>/off, sorted by id.
inline std::vector<int> available_models(const std::string& data_dir) {
  std::vector<int> ids;
  const std::filesystem::path off = std::filesystem::path(data_dir) / "off";
  std::error_code ec;
  if (!std::filesystem::is_directory(off, ec)) return ids;
  for (const auto& entry : std::filesystem::directory_iterator(off, ec)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".off") continue;
    const std::string stem = entry.path().stem().string();
    if (stem.empty() || !std::all_of(stem.begin(), stem.end(), [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)); }))
      continue;
    const int id = std::stoi(stem);
    if (!category_of(id).empty()) ids.push_back(id);
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

/// The benchmark folders of a run: `--data` given once or more (the 95 models of `psb/` and the
/// 76 of `psb_extra/`, say). Each model is read from the folder that holds its mesh.
struct Data_folders {
  std::vector<std::string> dirs;

  Data_folders() = default;
  explicit Data_folders(std::vector<std::string> d) : dirs(std::move(d)) {}
  explicit Data_folders(const std::string& d) : dirs(1, d) {}

  bool empty() const { return dirs.empty(); }

  /// The folders for messages: 'a', or 'a' and 'b'.
  std::string describe() const {
    std::string s;
    for (std::size_t i = 0; i < dirs.size(); ++i)
      s += (i == 0 ? "" : (i + 1 == dirs.size() ? " and " : ", ")) + ("'" + dirs[i] + "'");
    return s;
  }

  /// The models with a mesh in some folder, sorted. Throws std::runtime_error when a model has
  /// a mesh in two folders: which one to score would be a guess.
  std::vector<int> models() const {
    std::vector<std::pair<int, std::size_t>> found;
    for (std::size_t f = 0; f < dirs.size(); ++f)
      for (int id : available_models(dirs[f])) found.emplace_back(id, f);
    std::sort(found.begin(), found.end());
    std::vector<int> ids;
    for (std::size_t k = 0; k < found.size(); ++k) {
      if (k > 0 && found[k].first == found[k - 1].first)
        throw std::runtime_error("model " + std::to_string(found[k].first) + " has a mesh in both '" +
                                 dirs[found[k - 1].second] + "' and '" + dirs[found[k].second] + "'");
      ids.push_back(found[k].first);
    }
    return ids;
  }

  /// The folder that holds the mesh of `model`; the first folder when none does, so that the
  /// error of reading it names a path.
  std::string folder_of(int model) const {
    for (const auto& d : dirs) {
      std::error_code ec;
      if (std::filesystem::is_regular_file(off_path(d, model), ec)) return d;
    }
    return dirs.empty() ? std::string() : dirs.front();
  }
};

/// The human segmentation files of a model, <data_dir>/seg/<N>/<N>_<k>.seg, sorted by k.
inline std::vector<std::string> human_seg_files(const std::string& data_dir, int model) {
  std::vector<std::pair<int, std::string>> found;
  const std::filesystem::path dir = std::filesystem::path(data_dir) / "seg" / std::to_string(model);
  const std::string prefix = std::to_string(model) + "_";
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec)) {
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      if (!entry.is_regular_file() || entry.path().extension() != ".seg") continue;
      const std::string stem = entry.path().stem().string();
      if (stem.compare(0, prefix.size(), prefix) != 0) continue;
      const std::string k = stem.substr(prefix.size());
      if (k.empty() || !std::all_of(k.begin(), k.end(), [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)); }))
        continue;
      found.emplace_back(std::stoi(k), entry.path().string());
    }
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> files;
  for (auto& f : found) files.push_back(std::move(f.second));
  return files;
}

/// Parses a model selection against the available ids: "all", or a comma-separated list of
/// ids ("7"), id ranges ("1-5") and category names ("Cup", case-insensitive). Returns the
/// selected available ids, sorted, without duplicates. Throws std::invalid_argument on an
/// unknown token.
inline std::vector<int> select_models(const std::string& spec, const std::vector<int>& available) {
  std::vector<int> out;
  const auto add_range = [&](int lo, int hi) {
    for (int id : available)
      if (id >= lo && id <= hi) out.push_back(id);
  };
  std::size_t pos = 0;
  bool any = false;
  while (pos <= spec.size()) {
    std::size_t comma = spec.find(',', pos);
    if (comma == std::string::npos) comma = spec.size();
    std::string tok = spec.substr(pos, comma - pos);
    pos = comma + 1;
    tok.erase(0, tok.find_first_not_of(" \t"));
    tok.erase(tok.find_last_not_of(" \t") + 1);
    if (tok.empty()) continue;
    any = true;
    if (tok == "all" || tok == "All" || tok == "ALL") {
      add_range(0, 1 << 30);
      continue;
    }
    const int cat = category_index(tok);
    if (cat >= 0) {
      add_range(categories()[cat].first, categories()[cat].last);
      continue;
    }
    const auto is_num = [](const std::string& s) {
      return !s.empty() && std::all_of(s.begin(), s.end(), [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)); });
    };
    const std::size_t dash = tok.find('-');
    if (dash == std::string::npos && is_num(tok)) {
      add_range(std::stoi(tok), std::stoi(tok));
    } else if (dash != std::string::npos && is_num(tok.substr(0, dash)) && is_num(tok.substr(dash + 1))) {
      add_range(std::stoi(tok.substr(0, dash)), std::stoi(tok.substr(dash + 1)));
    } else {
      throw std::invalid_argument("psb::select_models: unknown model selection '" + tok +
                                  "' (use all, ids, id ranges like 1-5, or category names)");
    }
  }
  if (!any) throw std::invalid_argument("psb::select_models: empty model selection");
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// The value of a command-line option that counts something (--points, --seed, --threads): a
/// non-negative integer, the whole text. Throws std::invalid_argument naming `option` otherwise.
inline unsigned long long parse_count_option(const std::string& option, const std::string& v) {
  std::size_t used = 0;
  unsigned long long x = 0;
  try {
    if (v.empty() || v[0] == '-') throw std::invalid_argument("");
    x = std::stoull(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != v.size()) throw std::invalid_argument(option + ": expected a non-negative integer, got '" + v + "'");
  return x;
}

}  // namespace psb

#endif  // LCCH_PSB_DATASET_H
