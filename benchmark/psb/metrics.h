// Princeton Segmentation Benchmark metrics (Chen, Golovinskiy, Funkhouser, SIGGRAPH 2009)
// between two per-face segmentations of one triangle mesh:
//   Cut Discrepancy (CD), Hamming distance (Rm, Rf, HD), Global / Local Consistency Error
//   (GCE, LCE) and Rand Index, reported as 1 - RI.
//
// Definitions follow /work/shared/SPEC.md, "Evaluation on the Princeton benchmark", checked
// against the benchmark's own evaluation code (MeshsegBenchmark-1.0, src/apps/include/
// EvaluationMethods.h, functions EvaluateCutDiscrepancy, EvaluateHammingDistance,
// EvaluateConsistencyError, EvaluateRandIndex). Where the two differ, the comments below say
// which one is followed and why; the human-vs-human table of the data README is reproduced
// (test/test_psb_metrics.cpp).
//
// Usage: build a MeshContext once per mesh (adjacency, areas, average radius), a Segmentation
// once per labelling (relabelled ids, segment sizes, cut vertices and the geodesic distance of
// every vertex to the cut: one multi-source Dijkstra), then compare any pair cheaply:
// O(V) for CD, O(F + K1*K2) for the others.
//
// Standard library only.
#ifndef LCCH_PSB_METRICS_H
#define LCCH_PSB_METRICS_H

#include "psb/mesh.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace psb {

/// Per-mesh data shared by all comparisons on that mesh.
struct MeshContext {
  std::size_t num_vertices = 0;
  std::size_t num_faces = 0;
  std::vector<std::array<int, 3>> faces;
  std::vector<double> face_area;
  double total_area = 0;
  Point3 centroid{0, 0, 0};  ///< area-weighted mean of the face centroids
  /// Area-weighted mean distance of face centroids to `centroid` (GAPS R3Mesh::AverageRadius).
  double average_radius = 0;

  /// Undirected vertex graph along mesh edges (CSR): neighbours of v are
  /// adjacency[adjacency_offset[v] .. adjacency_offset[v+1]), with edge lengths alongside.
  std::vector<std::size_t> adjacency_offset;
  std::vector<int> adjacency;
  std::vector<double> adjacency_length;

  /// Faces meeting at a mesh edge. An edge with k >= 2 incident faces contributes the k-1 pairs of
  /// consecutive faces (sorted by index), which is enough to detect whether the labels on it
  /// differ. Boundary edges (one face) contribute nothing: they are never cut edges.
  struct FacePair {
    int f0, f1;  ///< the two faces
    int v0, v1;  ///< the edge's vertices
  };
  std::vector<FacePair> face_pairs;

  MeshContext() = default;
  explicit MeshContext(const Mesh& mesh) { build(mesh); }

  void build(const Mesh& mesh) {
    num_vertices = mesh.vertices.size();
    num_faces = mesh.faces.size();
    faces = mesh.faces;
    face_area = face_areas(mesh);
    total_area = 0;
    centroid = {0, 0, 0};
    for (std::size_t f = 0; f < num_faces; ++f) {
      const Point3 c = face_centroid(mesh, f);
      total_area += face_area[f];
      for (int k = 0; k < 3; ++k) centroid[k] += face_area[f] * c[k];
    }
    if (total_area > 0)
      for (int k = 0; k < 3; ++k) centroid[k] /= total_area;
    average_radius = 0;
    for (std::size_t f = 0; f < num_faces; ++f)
      average_radius += face_area[f] * distance(face_centroid(mesh, f), centroid);
    if (total_area > 0) average_radius /= total_area;

    // Half-edges keyed by their sorted vertex pair, grouped by sorting.
    struct HalfEdge {
      std::uint64_t key;
      int face;
    };
    std::vector<HalfEdge> he;
    he.reserve(3 * num_faces);
    const std::uint64_t nv = num_vertices;
    for (std::size_t f = 0; f < num_faces; ++f) {
      for (int k = 0; k < 3; ++k) {
        std::uint64_t a = static_cast<std::uint64_t>(mesh.faces[f][k]);
        std::uint64_t b = static_cast<std::uint64_t>(mesh.faces[f][(k + 1) % 3]);
        if (a == b) continue;  // degenerate face side
        if (a > b) std::swap(a, b);
        he.push_back({a * nv + b, static_cast<int>(f)});
      }
    }
    std::sort(he.begin(), he.end(), [](const HalfEdge& x, const HalfEdge& y) {
      return x.key != y.key ? x.key < y.key : x.face < y.face;
    });
    std::vector<std::pair<int, int>> edges;  // unique undirected edges
    face_pairs.clear();
    for (std::size_t i = 0; i < he.size();) {
      std::size_t j = i + 1;
      while (j < he.size() && he[j].key == he[i].key) ++j;
      const int a = static_cast<int>(he[i].key / nv), b = static_cast<int>(he[i].key % nv);
      edges.emplace_back(a, b);
      for (std::size_t k = i + 1; k < j; ++k)
        if (he[k].face != he[k - 1].face) face_pairs.push_back({he[k - 1].face, he[k].face, a, b});
      i = j;
    }
    adjacency_offset.assign(num_vertices + 1, 0);
    for (const auto& e : edges) {
      ++adjacency_offset[e.first + 1];
      ++adjacency_offset[e.second + 1];
    }
    for (std::size_t v = 0; v < num_vertices; ++v) adjacency_offset[v + 1] += adjacency_offset[v];
    adjacency.assign(2 * edges.size(), 0);
    adjacency_length.assign(2 * edges.size(), 0);
    std::vector<std::size_t> fill(adjacency_offset.begin(), adjacency_offset.end() - 1);
    for (const auto& e : edges) {
      const double len = distance(mesh.vertices[e.first], mesh.vertices[e.second]);
      adjacency[fill[e.first]] = e.second;
      adjacency_length[fill[e.first]++] = len;
      adjacency[fill[e.second]] = e.first;
      adjacency_length[fill[e.second]++] = len;
    }
  }

  /// Shortest-path distance along mesh edges from the nearest source vertex, for every vertex
  /// (multi-source Dijkstra); +infinity where no source is reachable.
  std::vector<double> distances_from(const std::vector<int>& sources) const {
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> dist(num_vertices, inf);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    for (int s : sources) {
      dist[s] = 0;
      heap.push({0.0, s});
    }
    while (!heap.empty()) {
      const auto [d, v] = heap.top();
      heap.pop();
      if (d > dist[v]) continue;
      for (std::size_t k = adjacency_offset[v]; k < adjacency_offset[v + 1]; ++k) {
        const int w = adjacency[k];
        const double nd = d + adjacency_length[k];
        if (nd < dist[w]) {
          dist[w] = nd;
          heap.push({nd, w});
        }
      }
    }
    return dist;
  }
};

/// A per-face labelling prepared for comparisons on one mesh.
struct Segmentation {
  std::vector<int> labels;  ///< relabelled 0..K-1 (order of the input ids kept)
  int num_segments = 0;     ///< K, the number of distinct ids
  std::vector<std::size_t> segment_faces;  ///< faces per segment
  std::vector<double> segment_area;        ///< area per segment
  std::vector<int> cut_vertices;  ///< vertices of edges between faces with different labels
  std::vector<double> distance_to_cut;  ///< per vertex, geodesic (edge-path) distance; empty if no cut

  bool has_cut() const { return !cut_vertices.empty(); }
};

/// Prepares a labelling (one id per face, any non-negative ids) for comparisons on `ctx`.
/// With `with_distances` false the Dijkstra is skipped (CD then unavailable for it).
inline Segmentation prepare(const MeshContext& ctx, std::vector<int> labels, bool with_distances = true) {
  if (labels.size() != ctx.num_faces)
    throw std::invalid_argument("psb::prepare: " + std::to_string(labels.size()) + " labels for a mesh of " +
                                std::to_string(ctx.num_faces) + " faces");
  for (int l : labels)
    if (l < 0) throw std::invalid_argument("psb::prepare: negative segment id " + std::to_string(l));
  Segmentation s;
  s.num_segments = compact_labels(labels);
  s.labels = std::move(labels);
  s.segment_faces.assign(s.num_segments, 0);
  s.segment_area.assign(s.num_segments, 0.0);
  for (std::size_t f = 0; f < ctx.num_faces; ++f) {
    ++s.segment_faces[s.labels[f]];
    s.segment_area[s.labels[f]] += ctx.face_area[f];
  }
  std::vector<char> is_cut(ctx.num_vertices, 0);
  for (const auto& p : ctx.face_pairs) {
    if (s.labels[p.f0] != s.labels[p.f1]) {
      is_cut[p.v0] = 1;
      is_cut[p.v1] = 1;
    }
  }
  for (std::size_t v = 0; v < ctx.num_vertices; ++v)
    if (is_cut[v]) s.cut_vertices.push_back(static_cast<int>(v));
  if (with_distances && s.has_cut()) s.distance_to_cut = ctx.distances_from(s.cut_vertices);
  return s;
}

// ------------------------------------------------------------------------------------------
// Cut Discrepancy
// ------------------------------------------------------------------------------------------

/// CD = (sum over cut vertices of `a` of the distance to the nearest cut vertex of `b`
///       + the same from `b` to `a`) / (|cut(a)| + |cut(b)|) / average radius.
/// std::nullopt when either side has no cut (the benchmark then records no value). Symmetric.
///
/// As in the benchmark, distances are shortest paths along mesh edges. A cut vertex that cannot
/// reach any cut vertex of the other side (a mesh with several connected components, cut in
/// different components) has no finite distance; the benchmark would add FLT_MAX and produce a
/// meaningless huge score, here such vertices are skipped and counted in neither sum nor count
/// (nullopt when nothing is left). The Princeton meshes are connected closed manifolds, so this
/// never happens there (checked by the test).
/// A second, negligible difference: the benchmark finds "the cut vertices of the other side" as
/// the vertices at distance 0 from that side's cut, which also takes in vertices joined to a cut
/// vertex by zero-length edges (duplicate points); here they are exactly the cut vertices.
inline std::optional<double> cut_discrepancy(const MeshContext& ctx, const Segmentation& a, const Segmentation& b) {
  if (!a.has_cut() || !b.has_cut()) return std::nullopt;
  if (a.distance_to_cut.empty() || b.distance_to_cut.empty())
    throw std::invalid_argument("psb::cut_discrepancy: segmentation prepared without distances");
  double sum = 0;
  std::size_t count = 0;
  for (int v : a.cut_vertices) {
    const double d = b.distance_to_cut[v];
    if (std::isfinite(d)) {
      sum += d;
      ++count;
    }
  }
  for (int v : b.cut_vertices) {
    const double d = a.distance_to_cut[v];
    if (std::isfinite(d)) {
      sum += d;
      ++count;
    }
  }
  if (count == 0 || !(ctx.average_radius > 0)) return std::nullopt;
  return sum / static_cast<double>(count) / ctx.average_radius;
}

/// CD split by how far each cut vertex lies from the other side's cut: a diagnostic of how much
/// of the discrepancy is where the two cuts run (distances of a few sample spacings) and how much
/// is cuts that only one side has (distances of many). Bin k holds the vertices at a distance d
/// with bounds[k-1] < d <= bounds[k], the last bin those above bounds.back() (bounds increasing).
struct CutDiscrepancyParts {
  std::vector<double> from_a, from_b;          ///< per bin, that side's vertices' share of CD
  std::vector<double> share_a, share_b;        ///< per bin, that side's share of all cut vertices
};

/// The terms of cut_discrepancy(ctx, a, b) by bin: the four vectors have bounds.size() + 1
/// entries, and from_a and from_b together sum to the CD, share_a and share_b to 1. std::nullopt
/// exactly when cut_discrepancy() has no value.
inline std::optional<CutDiscrepancyParts> cut_discrepancy_parts(const MeshContext& ctx, const Segmentation& a,
                                                                const Segmentation& b,
                                                                const std::vector<double>& bounds) {
  if (!std::is_sorted(bounds.begin(), bounds.end()))
    throw std::invalid_argument("psb::cut_discrepancy_parts: the bounds must increase");
  if (!a.has_cut() || !b.has_cut()) return std::nullopt;
  if (a.distance_to_cut.empty() || b.distance_to_cut.empty())
    throw std::invalid_argument("psb::cut_discrepancy_parts: segmentation prepared without distances");
  CutDiscrepancyParts p;
  for (auto* v : {&p.from_a, &p.from_b, &p.share_a, &p.share_b}) v->assign(bounds.size() + 1, 0.0);
  std::size_t count = 0;
  const auto add = [&](const Segmentation& from, const Segmentation& to, std::vector<double>& sum,
                       std::vector<double>& number) {
    for (int v : from.cut_vertices) {
      const double d = to.distance_to_cut[v];
      if (!std::isfinite(d)) continue;
      const std::size_t k = static_cast<std::size_t>(std::lower_bound(bounds.begin(), bounds.end(), d) - bounds.begin());
      sum[k] += d;
      number[k] += 1;
      ++count;
    }
  };
  add(a, b, p.from_a, p.share_a);
  add(b, a, p.from_b, p.share_b);
  if (count == 0 || !(ctx.average_radius > 0)) return std::nullopt;
  for (auto* v : {&p.from_a, &p.from_b})
    for (double& x : *v) x /= static_cast<double>(count) * ctx.average_radius;
  for (auto* v : {&p.share_a, &p.share_b})
    for (double& x : *v) x /= static_cast<double>(count);
  return p;
}

// ------------------------------------------------------------------------------------------
// Contingency table (overlaps of the segments of two labellings)
// ------------------------------------------------------------------------------------------

struct Contingency {
  struct Cell {
    int i, j;           ///< segment of the first and of the second labelling
    std::size_t count;  ///< number of faces in both
    double area;        ///< area of those faces
  };
  int k1 = 0, k2 = 0;
  std::vector<Cell> cells;  ///< the non-empty cells only
};

/// O(F + K1*K2) with a dense table; when K1*K2 is much larger than F (e.g. one segment per face)
/// an O(F log F) sort is used instead, so no K1*K2 memory is ever needed.
inline Contingency contingency(const MeshContext& ctx, const Segmentation& a, const Segmentation& b) {
  if (a.labels.size() != ctx.num_faces || b.labels.size() != ctx.num_faces)
    throw std::invalid_argument("psb::contingency: segmentations of a different mesh");
  Contingency t;
  t.k1 = a.num_segments;
  t.k2 = b.num_segments;
  const std::size_t F = ctx.num_faces;
  const std::uint64_t cells = static_cast<std::uint64_t>(t.k1) * static_cast<std::uint64_t>(t.k2);
  if (cells <= 4 * static_cast<std::uint64_t>(F) + 4096) {
    std::vector<std::size_t> count(cells, 0);
    std::vector<double> area(cells, 0.0);
    for (std::size_t f = 0; f < F; ++f) {
      const std::size_t c = static_cast<std::size_t>(a.labels[f]) * t.k2 + b.labels[f];
      ++count[c];
      area[c] += ctx.face_area[f];
    }
    for (std::size_t c = 0; c < cells; ++c)
      if (count[c] > 0)
        t.cells.push_back({static_cast<int>(c / t.k2), static_cast<int>(c % t.k2), count[c], area[c]});
  } else {
    std::vector<std::pair<std::uint64_t, std::size_t>> keys(F);
    for (std::size_t f = 0; f < F; ++f)
      keys[f] = {static_cast<std::uint64_t>(a.labels[f]) * t.k2 + b.labels[f], f};
    std::sort(keys.begin(), keys.end());
    for (std::size_t i = 0; i < F;) {
      std::size_t j = i;
      double area = 0;
      while (j < F && keys[j].first == keys[i].first) area += ctx.face_area[keys[j++].second];
      t.cells.push_back({static_cast<int>(keys[i].first / t.k2), static_cast<int>(keys[i].first % t.k2), j - i, area});
      i = j;
    }
  }
  return t;
}

// ------------------------------------------------------------------------------------------
// Hamming distance
// ------------------------------------------------------------------------------------------

struct HammingDistance {
  double rm = 0;  ///< missing rate: (A - sum over reference segments of the best overlap) / A
  double rf = 0;  ///< false alarm rate: the same over the segments of the evaluated side
  double hd = 0;  ///< (rm + rf) / 2
};

/// `s` is the segmentation evaluated, `ref` the reference (human) one: each segment of one side
/// is matched to the segment of the other that it overlaps most by area. Rm and Rf swap when the
/// arguments swap; HD is symmetric. (Benchmark: missingRate = dh12/area with dh12 computed over
/// the segments of the second argument, the reference.)
inline HammingDistance hamming_distance(const MeshContext& ctx, const Contingency& t) {
  std::vector<double> best1(t.k1, 0.0), best2(t.k2, 0.0);
  for (const auto& c : t.cells) {
    best1[c.i] = std::max(best1[c.i], c.area);
    best2[c.j] = std::max(best2[c.j], c.area);
  }
  HammingDistance h;
  const double A = ctx.total_area;
  if (!(A > 0)) return h;
  double sum1 = 0, sum2 = 0;
  for (double v : best1) sum1 += v;
  for (double v : best2) sum2 += v;
  h.rm = std::max(0.0, (A - sum2) / A);
  h.rf = std::max(0.0, (A - sum1) / A);
  h.hd = 0.5 * (h.rm + h.rf);
  return h;
}

inline HammingDistance hamming_distance(const MeshContext& ctx, const Segmentation& s, const Segmentation& ref) {
  return hamming_distance(ctx, contingency(ctx, s, ref));
}

// ------------------------------------------------------------------------------------------
// Consistency errors
// ------------------------------------------------------------------------------------------

struct ConsistencyError {
  double gce = 0;
  double lce = 0;
};

/// E(S1,S2,f) = |R(S1,f) \ R(S2,f)| / |R(S1,f)|, R(S,f) the segment of S holding face f, |.| the
/// area (area_weighted, the default) or the number of faces.
/// GCE = min(sum_f E(S1,S2,f), sum_f E(S2,S1,f)) / N, LCE = sum_f min(E(S1,S2,f), E(S2,S1,f)) / N,
/// N the number of faces: each face is counted once (not weighted by its area) also in the
/// area-weighted variant, exactly as the benchmark's "GCEa"/"LCEa" (its reported values), which
/// multiply the area-based set differences by the face counts of the contingency cells.
/// Both are 0 when either side has one segment or one segment per face (benchmark convention).
/// Symmetric.
inline ConsistencyError consistency_error(const MeshContext& ctx, const Segmentation& s1, const Segmentation& s2,
                                          const Contingency& t, bool area_weighted = true) {
  ConsistencyError e;
  const std::size_t N = ctx.num_faces;
  const auto trivial = [N](int k) { return k <= 1 || static_cast<std::size_t>(k) == N; };
  if (N == 0 || trivial(s1.num_segments) || trivial(s2.num_segments)) return e;
  double sum12 = 0, sum21 = 0, sum_min = 0;
  for (const auto& c : t.cells) {
    double e12, e21;
    if (area_weighted) {
      const double a1 = s1.segment_area[c.i], a2 = s2.segment_area[c.j];
      e12 = a1 > 0 ? 1.0 - c.area / a1 : 0.0;
      e21 = a2 > 0 ? 1.0 - c.area / a2 : 0.0;
    } else {
      e12 = 1.0 - static_cast<double>(c.count) / static_cast<double>(s1.segment_faces[c.i]);
      e21 = 1.0 - static_cast<double>(c.count) / static_cast<double>(s2.segment_faces[c.j]);
    }
    const double n = static_cast<double>(c.count);
    sum12 += n * e12;
    sum21 += n * e21;
    sum_min += n * std::min(e12, e21);
  }
  e.gce = std::max(0.0, std::min(sum12, sum21) / static_cast<double>(N));
  e.lce = std::max(0.0, sum_min / static_cast<double>(N));
  return e;
}

inline ConsistencyError consistency_error(const MeshContext& ctx, const Segmentation& s1, const Segmentation& s2,
                                          bool area_weighted = true) {
  return consistency_error(ctx, s1, s2, contingency(ctx, s1, s2), area_weighted);
}

// ------------------------------------------------------------------------------------------
// Rand index
// ------------------------------------------------------------------------------------------

/// 1 - RI: the share of the F(F-1)/2 unordered face pairs on which the two labellings disagree
/// (same segment in one, different segments in the other); unweighted. From the contingency
/// table: (sum_i C(a_i,2) + sum_j C(b_j,2) - 2 sum_ij C(n_ij,2)) / C(F,2). Symmetric.
/// Difference from the benchmark code, on purpose: it divides by N * int((N-1)/2), an integer
/// division, so for an even number of faces its value is larger by the factor (N-1)/(N-2), about
/// 1e-4 relative on the Princeton meshes (invisible in the 4-digit tables); the exact pair count
/// C(N,2) is used here, as SPEC.md defines it.
inline double rand_index_error(const MeshContext& ctx, const Segmentation& s1, const Segmentation& s2,
                               const Contingency& t) {
  const double F = static_cast<double>(ctx.num_faces);
  if (ctx.num_faces < 2) return 0.0;
  const auto c2 = [](double n) { return 0.5 * n * (n - 1.0); };
  double same1 = 0, same2 = 0, both = 0;
  for (std::size_t n : s1.segment_faces) same1 += c2(static_cast<double>(n));
  for (std::size_t n : s2.segment_faces) same2 += c2(static_cast<double>(n));
  for (const auto& c : t.cells) both += c2(static_cast<double>(c.count));
  const double disagree = same1 + same2 - 2.0 * both;
  return std::max(0.0, disagree / c2(F));
}

inline double rand_index_error(const MeshContext& ctx, const Segmentation& s1, const Segmentation& s2) {
  return rand_index_error(ctx, s1, s2, contingency(ctx, s1, s2));
}

// ------------------------------------------------------------------------------------------
// All metrics at once
// ------------------------------------------------------------------------------------------

struct Scores {
  std::optional<double> cd;  ///< no value when either side has no cut
  double rm = 0, rf = 0, hd = 0;
  double gce = 0, lce = 0;
  double ri = 0;  ///< 1 - Rand Index
};

/// Scores `s` (the segmentation evaluated) against `ref` (a reference / human segmentation).
/// Only Rm and Rf depend on the order of the arguments.
inline Scores compare(const MeshContext& ctx, const Segmentation& s, const Segmentation& ref) {
  const Contingency t = contingency(ctx, s, ref);
  Scores r;
  r.cd = cut_discrepancy(ctx, s, ref);
  const HammingDistance h = hamming_distance(ctx, t);
  r.rm = h.rm;
  r.rf = h.rf;
  r.hd = h.hd;
  const ConsistencyError ce = consistency_error(ctx, s, ref, t);
  r.gce = ce.gce;
  r.lce = ce.lce;
  r.ri = rand_index_error(ctx, s, ref, t);
  return r;
}

/// Convenience: scores two raw labellings of `mesh` (builds the context; for many comparisons
/// on one mesh build a MeshContext and Segmentations once instead).
inline Scores compare(const Mesh& mesh, const std::vector<int>& s, const std::vector<int>& ref) {
  const MeshContext ctx(mesh);
  return compare(ctx, prepare(ctx, s), prepare(ctx, ref));
}

}  // namespace psb

#endif  // LCCH_PSB_METRICS_H
