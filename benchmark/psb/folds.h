// Princeton Segmentation Benchmark: the 5-fold check by which defaults are chosen.
//
// A model's fold is its index within its category modulo 5 (ids 1-9 of each category: folds
// {1,6}, {2,7}, {3,8}, {4,9}, {5}). For each fold, the variant of least mean score on the other
// four folds is chosen and scored on the fold itself; the held-out score is the mean of these
// scores over all models. The held-out gain of a variant set over a reference is the
// reference's mean minus the held-out score of choosing among the set (the reference
// included). Standard library only.
#ifndef LCCH_PSB_FOLDS_H
#define LCCH_PSB_FOLDS_H

#include "psb/dataset.h"

#include <cstddef>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace psb {

constexpr int number_of_folds = 5;

/// The fold of a model: its index within its category (0 for the first id) modulo 5.
inline int fold_of(int model) {
  for (const auto& c : categories())
    if (model >= c.first && model <= c.last) return (model - c.first) % number_of_folds;
  throw std::invalid_argument("psb::fold_of: model " + std::to_string(model) + " is in no category");
}

/// One variant's scores: per seed, the score of each model.
struct Variant_scores {
  std::string name;
  std::vector<std::map<int, double>> seeds;
};

/// The mean of the scores of `models` in `scores`.
inline double mean_over(const std::map<int, double>& scores, const std::vector<int>& models) {
  double sum = 0.;
  for (int m : models) sum += scores.at(m);
  return models.empty() ? 0. : sum / double(models.size());
}

/// The 5-fold check of one seed over a set of variants.
struct Fold_check {
  std::vector<double> means;          ///< per variant, over all models
  std::vector<int> chosen;            ///< per fold, the variant chosen on the other folds
  double held_out = 0.;               ///< mean over all models of the chosen variant's score on its fold
};

/// The models scored by every variant at seed `seed`; throws when the variants disagree on them.
inline std::vector<int> common_models(const std::vector<Variant_scores>& variants, std::size_t seed) {
  if (variants.empty()) throw std::invalid_argument("psb::common_models: no variant");
  std::vector<int> models;
  for (const auto& kv : variants.front().seeds.at(seed)) models.push_back(kv.first);
  for (const auto& v : variants) {
    const auto& s = v.seeds.at(seed);
    bool same = s.size() == models.size();
    for (std::size_t k = 0; same && k < models.size(); ++k) same = s.count(models[k]) > 0;
    if (!same)
      throw std::invalid_argument("variant '" + v.name + "' at seed position " + std::to_string(seed + 1) +
                                  " scores other models than '" + variants.front().name + "'");
  }
  return models;
}

/// The 5-fold check at seed position `seed`: ties of the choice go to the earlier variant.
inline Fold_check check_folds(const std::vector<Variant_scores>& variants, std::size_t seed) {
  const std::vector<int> models = common_models(variants, seed);
  Fold_check r;
  for (const auto& v : variants) r.means.push_back(mean_over(v.seeds[seed], models));
  double held_out_sum = 0.;
  for (int f = 0; f < number_of_folds; ++f) {
    std::vector<int> in, out;
    for (int m : models) (fold_of(m) == f ? out : in).push_back(m);
    std::size_t best = 0;
    double best_mean = std::numeric_limits<double>::infinity();
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const double mean = mean_over(variants[v].seeds[seed], in);
      if (mean < best_mean) {
        best_mean = mean;
        best = v;
      }
    }
    r.chosen.push_back(int(best));
    for (int m : out) held_out_sum += variants[best].seeds[seed].at(m);
  }
  r.held_out = models.empty() ? 0. : held_out_sum / double(models.size());
  return r;
}

}  // namespace psb

#endif  // LCCH_PSB_FOLDS_H
