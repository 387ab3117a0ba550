// A diagnostic, not a method: how far a segmentation's 1 - Rand Index could drop by merging its
// segments only, with the answers known. Adjacent segments (sharing a mesh edge) are merged two
// at a time, each time the pair whose union lowers the mean 1 - RI against the model's human
// segmentations most, until no union lowers it. What remains is the error of the boundaries the
// segmentation draws (missing cuts, cuts in the wrong place), not of its extra cuts: an
// over-segmentation of a human segmentation merges back to that segmentation exactly.
//
// Greedy, so a bound that can be beaten by other merge orders, but deterministic: ties go to the
// pair of smallest segment ids.
//
// With weights (Oracle_merge_weights), the merging lowers mean 1 - RI + w_GCE mean GCE + w_LCE
// mean LCE instead: one point of the trade-off between the Rand index, which punishes a missing
// cut as much as an extra one, and the consistency errors, which forgive a segmentation that is a
// coarsening of the human one (one segment scores 0). Sweeping the weights traces the trade-off
// between them that a (greedy) merging of a segmentation's segments reaches, the answers known.
// For given weights, a mean of the weighted sum above what a target's figures give shows that
// no merging meets the target, up to what the greedy order misses.
#pragma once

#include "psb/metrics.h"

#include <algorithm>
#include <array>
#include <cmath>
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
  /// The objective merged against: mean 1 - RI + w_GCE mean GCE + w_LCE mean LCE (equal to the
  /// error without weights).
  double objective_before = 0, objective_after = 0;
};

/// The weights of the consistency errors in the oracle merge's objective; both 0: 1 - RI alone.
struct Oracle_merge_weights {
  double gce = 0;
  double lce = 0;
};

namespace oracle_detail {

// The weighted objective's per-human state, from the contingency counts of one segmentation
// against one human (face counts and areas per cell), kept per row (segment) so that a union of
// two rows changes it in O(human segments). Same formulas as rand_index_error() and
// consistency_error() (area-weighted) in metrics.h.
struct Human_terms {
  std::vector<std::vector<double>> area;  // [segment][human segment] (the face counts are the oracle's)
  std::vector<double> human_area;         // per human segment
  std::vector<std::array<double, 4>> rows;  // per segment: row_terms() of its cells
  double same2 = 0;                       // sum over human segments of C(faces, 2)
  bool trivial = false;                   // one human segment, or one per face
};

inline double c2(double n) { return 0.5 * n * (n - 1.0); }

// Row terms of a segment with the given cells, face count and area: (sum n e12, sum n e21,
// sum n min(e12, e21), sum C(n, 2)).
inline std::array<double, 4> row_terms(const Human_terms& t, const std::vector<double>& count,
                                       const std::vector<double>& area, double segment_area) {
  std::array<double, 4> r{0, 0, 0, 0};
  for (std::size_t c = 0; c < count.size(); ++c) {
    const double n = count[c];
    if (n <= 0) continue;
    const double e12 = segment_area > 0 ? 1.0 - area[c] / segment_area : 0.0;
    const double e21 = t.human_area[c] > 0 ? 1.0 - area[c] / t.human_area[c] : 0.0;
    r[0] += n * e12;
    r[1] += n * e21;
    r[2] += n * std::min(e12, e21);
    r[3] += c2(n);
  }
  return r;
}

}  // namespace oracle_detail

/// Merges adjacent segments of `labels` (one id per face of `ctx`) while a union lowers the mean
/// 1 - RI against `humans` (plus the weighted mean GCE and LCE, see Oracle_merge_weights). Throws
/// std::invalid_argument if `humans` is empty, a labelling does not fit the mesh or a weight is
/// negative or not finite.
inline Oracle_merge_result oracle_merge(const MeshContext& ctx, const std::vector<int>& labels,
                                        const std::vector<Segmentation>& humans,
                                        const Oracle_merge_weights& weights = {}) {
  if (humans.empty()) throw std::invalid_argument("psb::oracle_merge: no human segmentation");
  if (!(weights.gce >= 0 && weights.lce >= 0 && std::isfinite(weights.gce) && std::isfinite(weights.lce)))
    throw std::invalid_argument("psb::oracle_merge: the weights must be finite and non-negative");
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
  // The union of b into a, in the state both objectives share: counts, sizes, adjacency, parent.
  const auto unite = [&](std::size_t a, std::size_t b) {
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
  };
  const bool weighted = weights.gce > 0 || weights.lce > 0;
  if (weighted) {
    // Per human, the row terms of every segment; the objective of a candidate union replaces the
    // two rows' terms by those of their union.
    std::vector<oracle_detail::Human_terms> terms(H);
    std::vector<double> area(K, 0.0);
    for (std::size_t a = 0; a < K; ++a) area[a] = s.segment_area[a];
    for (std::size_t h = 0; h < H; ++h) {
      oracle_detail::Human_terms& t = terms[h];
      const std::size_t C = static_cast<std::size_t>(humans[h].num_segments);
      t.area.assign(K, std::vector<double>(C, 0.0));
      for (std::size_t f = 0; f < F; ++f)
        t.area[static_cast<std::size_t>(s.labels[f])][static_cast<std::size_t>(humans[h].labels[f])] += ctx.face_area[f];
      t.human_area = humans[h].segment_area;
      for (std::size_t n : humans[h].segment_faces) t.same2 += oracle_detail::c2(static_cast<double>(n));
      t.trivial = C <= 1 || C == F;
      t.rows.resize(K);
      for (std::size_t a = 0; a < K; ++a) t.rows[a] = oracle_detail::row_terms(t, count[h][a], t.area[a], area[a]);
    }
    std::size_t alive = K;
    const double pairs = oracle_detail::c2(static_cast<double>(F));
    // Sums over the live rows, recomputed after each union (no drift): sum C(faces, 2), and per
    // human the sums of the row terms.
    double same1 = 0;
    std::vector<std::array<double, 4>> total(H);
    const auto sum_rows = [&]() {
      same1 = 0;
      for (std::size_t x = 0; x < K; ++x)
        if (size[x] > 0) same1 += oracle_detail::c2(size[x]);
      for (std::size_t h = 0; h < H; ++h) {
        total[h] = {0, 0, 0, 0};
        for (std::size_t x = 0; x < K; ++x)
          if (size[x] > 0)
            for (std::size_t i = 0; i < 4; ++i) total[h][i] += terms[h].rows[x][i];
      }
    };
    // The objective with rows a and b replaced by `merged` (per human: the row terms of their
    // union's cells), or the current one when a == K.
    const auto objective = [&](std::size_t a, std::size_t b, const std::vector<std::array<double, 4>>& merged) {
      const bool join = a != K;
      const double s1 = join ? same1 - oracle_detail::c2(size[a]) - oracle_detail::c2(size[b]) +
                                   oracle_detail::c2(size[a] + size[b])
                             : same1;
      const std::size_t k = join ? alive - 1 : alive;
      const bool trivial = k <= 1 || k == F;
      double sum = 0;
      for (std::size_t h = 0; h < H; ++h) {
        const oracle_detail::Human_terms& t = terms[h];
        std::array<double, 4> v = total[h];
        if (join)
          for (std::size_t i = 0; i < 4; ++i) v[i] += merged[h][i] - t.rows[a][i] - t.rows[b][i];
        const double ri = F < 2 ? 0.0 : std::max(0.0, (s1 + t.same2 - 2.0 * v[3]) / pairs);
        double gce = 0, lce = 0;
        if (!trivial && !t.trivial) {
          gce = std::max(0.0, std::min(v[0], v[1]) / static_cast<double>(F));
          lce = std::max(0.0, v[2] / static_cast<double>(F));
        }
        sum += ri + weights.gce * gce + weights.lce * lce;
      }
      return sum / static_cast<double>(H);
    };
    const auto union_terms = [&](std::size_t a, std::size_t b) {
      std::vector<std::array<double, 4>> merged(H);
      for (std::size_t h = 0; h < H; ++h) {
        const oracle_detail::Human_terms& t = terms[h];
        std::vector<double> n(count[h][a]), ar(t.area[a]);
        for (std::size_t c = 0; c < n.size(); ++c) {
          n[c] += count[h][b][c];
          ar[c] += t.area[b][c];
        }
        merged[h] = oracle_detail::row_terms(t, n, ar, area[a] + area[b]);
      }
      return merged;
    };
    sum_rows();
    double current = objective(K, K, {});
    for (;;) {
      double best = current;
      std::size_t best_a = K, best_b = K;
      std::vector<std::array<double, 4>> best_terms;
      for (std::size_t a = 0; a < K; ++a)
        for (std::size_t b : adjacent[a])
          if (b > a) {
            std::vector<std::array<double, 4>> merged = union_terms(a, b);
            const double o = objective(a, b, merged);
            if (o < best - 1e-12 * std::max(1.0, std::abs(best))) {  // a relative margin: ties to the smallest ids
              best = o;
              best_a = a;
              best_b = b;
              best_terms = std::move(merged);
            }
          }
      if (best_a == K) break;
      const std::size_t a = best_a, b = best_b;
      for (std::size_t h = 0; h < H; ++h) {
        oracle_detail::Human_terms& t = terms[h];
        for (std::size_t c = 0; c < t.area[a].size(); ++c) t.area[a][c] += t.area[b][c];
        t.rows[a] = best_terms[h];
      }
      area[a] += area[b];
      area[b] = 0;
      unite(a, b);
      --alive;
      sum_rows();
      current = objective(K, K, {});
    }
  }
  while (!weighted) {  // 1 - RI alone: the change of its numerator, in counts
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
    unite(best_a, best_b);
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
    const ConsistencyError before = consistency_error(ctx, s, h), after = consistency_error(ctx, merged, h);
    r.objective_before += (weights.gce * before.gce + weights.lce * before.lce) / static_cast<double>(H);
    r.objective_after += (weights.gce * after.gce + weights.lce * after.lce) / static_cast<double>(H);
  }
  r.objective_before += r.error_before;
  r.objective_after += r.error_after;
  return r;
}

}  // namespace psb
