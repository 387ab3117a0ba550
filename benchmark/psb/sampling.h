// Princeton Segmentation Benchmark runner: sampling a mesh into a point cloud.
//
// Points are drawn independently and uniformly by area: a face with probability proportional to
// its area, then a point uniformly inside it. Each sample remembers its face, so labels can go
// back to the faces (label_transfer.h). The random generator is written out here (splitmix64
// seeding xoshiro256**, doubles from the top 53 bits) rather than taken from <random>, whose
// distributions differ between standard libraries: a given (seed, model) gives the same cloud
// on every platform.
//
// Standard library only.
#ifndef LCCH_PSB_SAMPLING_H
#define LCCH_PSB_SAMPLING_H

#include "psb/mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace psb {

inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// xoshiro256** (Blackman and Vigna), seeded through splitmix64.
class Random_generator {
public:
  explicit Random_generator(std::uint64_t seed) {
    for (auto& s : s_) s = splitmix64(seed);
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

/// The seed of one model's sampling: a hash of the run's seed and the model id, so that models
/// get unrelated streams, a model's cloud does not depend on which other models (or shard) run,
/// and changing the run's seed changes every cloud.
inline std::uint64_t model_seed(std::uint64_t seed, int model) {
  std::uint64_t state = seed;
  const std::uint64_t a = splitmix64(state);
  state = a ^ (static_cast<std::uint64_t>(static_cast<std::uint32_t>(model)) * 0xD1B54A32D192ED03ull);
  return splitmix64(state);
}

/// Points sampled on a mesh, each with the index of the face it lies on.
struct Samples {
  std::vector<Point3> points;
  std::vector<int> faces;
  std::size_t size() const { return points.size(); }
};

/// `count` points uniformly distributed by area over `mesh`, from `seed`. Zero-area faces get no
/// sample. Throws std::invalid_argument when the mesh has no area and count > 0.
inline Samples sample_uniform(const Mesh& mesh, std::size_t count, std::uint64_t seed) {
  Samples out;
  if (count == 0) return out;
  std::vector<double> cumulative(mesh.faces.size());
  double total = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    total += face_area(mesh, f);
    cumulative[f] = total;
  }
  if (!(total > 0) || !std::isfinite(total))
    throw std::invalid_argument("psb::sample_uniform: the mesh has no area to sample");
  Random_generator rng(seed);
  out.points.reserve(count);
  out.faces.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    // First face whose cumulative area exceeds u: never a zero-area face (its cumulative value
    // equals its predecessor's); the clamp guards the u -> total rounding edge.
    const double u = rng.uniform() * total;
    std::size_t f = static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin());
    if (f >= cumulative.size()) f = cumulative.size() - 1;
    while (f > 0 && cumulative[f] == cumulative[f - 1]) --f;  // rounding put u on a zero-area face
    // Uniform point in the triangle: p = (1 - sqrt(r1)) a + sqrt(r1) (1 - r2) b + sqrt(r1) r2 c.
    const double s = std::sqrt(rng.uniform());
    const double r2 = rng.uniform();
    const double wa = 1.0 - s, wb = s * (1.0 - r2), wc = s * r2;
    const Point3& a = mesh.vertices[mesh.faces[f][0]];
    const Point3& b = mesh.vertices[mesh.faces[f][1]];
    const Point3& c = mesh.vertices[mesh.faces[f][2]];
    out.points.push_back({wa * a[0] + wb * b[0] + wc * c[0], wa * a[1] + wb * b[1] + wc * c[1],
                          wa * a[2] + wb * b[2] + wc * c[2]});
    out.faces.push_back(static_cast<int>(f));
  }
  return out;
}

/// Unit normal of face f by the right-hand rule on its vertex order; (0,0,0) when degenerate.
inline Point3 face_normal(const Mesh& m, std::size_t f) {
  const Point3& a = m.vertices[m.faces[f][0]];
  const Point3& b = m.vertices[m.faces[f][1]];
  const Point3& c = m.vertices[m.faces[f][2]];
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  Point3 n = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(len > 0)) return {0, 0, 0};
  for (double& x : n) x /= len;
  return n;
}

/// The normal of each sample's face (for --face-normals).
inline std::vector<Point3> sample_face_normals(const Mesh& mesh, const Samples& samples) {
  std::vector<Point3> normals(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) normals[i] = face_normal(mesh, samples.faces[i]);
  return normals;
}

/// Diagonal of the axis-aligned bounding box of a point set (0 when empty).
inline double bounding_box_diagonal(const std::vector<Point3>& points) {
  if (points.empty()) return 0;
  Point3 lo = points.front(), hi = points.front();
  for (const auto& p : points)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  return distance(lo, hi);
}

}  // namespace psb

#endif  // LCCH_PSB_SAMPLING_H
