// A diagnostic, not a method: how far a segmentation's 1 - Rand Index could drop by merging its
// segments only, with the answers known. Adjacent segments (sharing a mesh edge) are merged two
// at a time, each time the pair whose union lowers the mean 1 - RI against the model's human
// segmentations most, until no union lowers it. What remains is the error of the boundaries the
// segmentation draws (missing cuts, cuts in the wrong place), not of its extra cuts: an
// over-segmentation of a human segmentation merges back to that segmentation exactly.
//
// Greedy, so a bound that can be beaten by other merge orders, but deterministic: ties go to the
// pair of smallest segment ids.
#pragma once

#include "psb/metrics.h"

#include <cstddef>
#include <numeric>
#include <set>
#include <stdexcept>
#include <vector>

namespace psb {

struct Oracle_merge_result {
  std::vector<int> labels;  ///< per face, 0..K'-1
  int segments_before = 0, segments_after = 0;
  double error_before = 0, error_after = 0;  ///< mean 1 - RI against the humans
};

/// Merges adjacent segments of `labels` (one id per face of `ctx`) while a union lowers the mean
/// 1 - RI against `humans`. Throws std::invalid_argument if `humans` is empty or a labelling does
/// not fit the mesh.
inline Oracle_merge_result oracle_merge(const MeshContext& ctx, const std::vector<int>& labels,
                                        const std::vector<Segmentation>& humans) {
  if (humans.empty()) throw std::invalid_argument("psb::oracle_merge: no human segmentation");
  const Segmentation s = prepare(ctx, labels, false);
  for (const Segmentation& h : humans)
    if (h.labels.size() != ctx.num_faces) throw std::invalid_argument("psb::oracle_merge: a human segmentation of another mesh");
  const std::size_t K = static_cast<std::size_t>(s.num_segments);
  const std::size_t H = humans.size();
  const std::size_t F = ctx.num_faces;

  // count[h][a]: faces of segment a per segment of human h; size[a]: faces of a.
  std::vector<std::vector<std::vector<double>>> count(H);
  for (std::size_t h = 0; h < H; ++h) {
    count[h].assign(K, std::vector<double>(static_cast<std::size_t>(humans[h].num_segments), 0.0));
    for (std::size_t f = 0; f < F; ++f) count[h][static_cast<std::size_t>(s.labels[f])][static_cast<std::size_t>(humans[h].labels[f])] += 1.0;
  }
  std::vector<double> size(K, 0.0);
  for (std::size_t a = 0; a < K; ++a) size[a] = static_cast<double>(s.segment_faces[a]);
  std::vector<std::set<std::size_t>> adjacent(K);
  for (const auto& p : ctx.face_pairs) {
    const std::size_t a = static_cast<std::size_t>(s.labels[static_cast<std::size_t>(p.f0)]);
    const std::size_t b = static_cast<std::size_t>(s.labels[static_cast<std::size_t>(p.f1)]);
    if (a != b) {
      adjacent[a].insert(b);
      adjacent[b].insert(a);
    }
  }
  // Merging a and b adds size[a] size[b] same-segment pairs to the segmentation, and
  // sum_c count[h][a][c] count[h][b][c] of them agree with human h: the disagreements with h
  // change by the first minus twice the second (1 - RI's numerator, see rand_index_error()).
  const auto change = [&](std::size_t a, std::size_t b) {
    double agree = 0;
    for (std::size_t h = 0; h < H; ++h)
      for (std::size_t c = 0; c < count[h][a].size(); ++c) agree += count[h][a][c] * count[h][b][c];
    return static_cast<double>(H) * size[a] * size[b] - 2.0 * agree;
  };
  std::vector<std::size_t> parent(K);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  for (;;) {
    double best = 0;
    std::size_t best_a = K, best_b = K;
    for (std::size_t a = 0; a < K; ++a)
      for (std::size_t b : adjacent[a])
        if (b > a) {
          const double d = change(a, b);
          if (d < best) {
            best = d;
            best_a = a;
            best_b = b;
          }
        }
    if (best_a == K) break;
    const std::size_t a = best_a, b = best_b;
    for (std::size_t h = 0; h < H; ++h)
      for (std::size_t c = 0; c < count[h][a].size(); ++c) count[h][a][c] += count[h][b][c];
    size[a] += size[b];
    size[b] = 0;
    for (std::size_t c : adjacent[b]) {
      adjacent[c].erase(b);
      if (c != a) {
        adjacent[c].insert(a);
        adjacent[a].insert(c);
      }
    }
    adjacent[a].erase(b);
    adjacent[b].clear();
    parent[b] = a;
  }
  const auto root = [&](std::size_t a) {
    while (parent[a] != a) a = parent[a];
    return a;
  };
  Oracle_merge_result r;
  r.labels.resize(F);
  for (std::size_t f = 0; f < F; ++f) r.labels[f] = static_cast<int>(root(static_cast<std::size_t>(s.labels[f])));
  const Segmentation merged = prepare(ctx, r.labels, false);
  r.labels = merged.labels;
  r.segments_before = s.num_segments;
  r.segments_after = merged.num_segments;
  for (const Segmentation& h : humans) {
    r.error_before += rand_index_error(ctx, s, h) / static_cast<double>(H);
    r.error_after += rand_index_error(ctx, merged, h) / static_cast<double>(H);
  }
  return r;
}

}  // namespace psb
