// Princeton Segmentation Benchmark runner: sampling a mesh into a point cloud.
//
// Points are drawn independently and uniformly by area: a face with probability proportional to
// its area, then a point uniformly inside it. Each sample remembers its face, so labels can go
// back to the faces (label_transfer.h). The sampling is that of segment_mesh(), the package's
// own (CGAL/LCCH_segmentation/internal/mesh_sampling.h), so the peers get the very points our
// method segments. Its random generator is written out (splitmix64 seeding xoshiro256**) rather
// than taken from <random>, whose distributions differ between standard libraries: a given
// (seed, model) gives the same cloud on every platform.
#ifndef LCCH_PSB_SAMPLING_H
#define LCCH_PSB_SAMPLING_H

#include "psb/mesh.h"

#include <CGAL/LCCH_segmentation/internal/mesh_sampling.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace psb {

using CGAL::LCCH_segmentation::internal::splitmix64;

/// xoshiro256** (Blackman and Vigna), seeded through splitmix64: the package's generator.
using Random_generator = CGAL::LCCH_segmentation::internal::Sampling_random_generator;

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

/// Face f as the package's triangle.
inline CGAL::LCCH_segmentation::internal::Triangle mesh_triangle(const Mesh& m, std::size_t f) {
  CGAL::LCCH_segmentation::internal::Triangle t;
  for (int k = 0; k < 3; ++k) {
    const Point3& p = m.vertices[m.faces[f][k]];
    t[k] = CGAL::LCCH_segmentation::internal::Point(p[0], p[1], p[2]);
  }
  return t;
}

/// The faces of `m` as the package's triangles, in order.
inline std::vector<CGAL::LCCH_segmentation::internal::Triangle> mesh_triangles(const Mesh& m) {
  std::vector<CGAL::LCCH_segmentation::internal::Triangle> triangles(m.faces.size());
  for (std::size_t f = 0; f < triangles.size(); ++f) triangles[f] = mesh_triangle(m, f);
  return triangles;
}

/// `count` points uniformly distributed by area over `mesh`, from `seed`. Zero-area faces get no
/// sample. Throws std::invalid_argument when the mesh has no area and count > 0.
inline Samples sample_uniform(const Mesh& mesh, std::size_t count, std::uint64_t seed) {
  namespace LI = CGAL::LCCH_segmentation::internal;
  Samples out;
  if (count == 0) return out;
  const std::vector<LI::Triangle> triangles = mesh_triangles(mesh);
  LI::Mesh_samples samples;
  try {
    samples = LI::sample_triangles(triangles, count, seed);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("psb::sample_uniform: the mesh has no area to sample (") + e.what() + ")");
  }
  out.points.reserve(count);
  out.faces.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const auto& p = samples.points[i];
    out.points.push_back({p.x(), p.y(), p.z()});
    out.faces.push_back(static_cast<int>(samples.faces[i]));
  }
  return out;
}

/// Unit normal of face f by the right-hand rule on its vertex order; (0,0,0) when degenerate.
inline Point3 face_normal(const Mesh& m, std::size_t f) {
  const auto n = CGAL::LCCH_segmentation::internal::triangle_normal(mesh_triangle(m, f));
  return {n.x(), n.y(), n.z()};
}

/// The normal of each sample's face (for --face-normals).
inline std::vector<Point3> sample_face_normals(const Mesh& mesh, const Samples& samples) {
  std::vector<Point3> normals(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) normals[i] = face_normal(mesh, samples.faces[i]);
  return normals;
}

}  // namespace psb

#endif  // LCCH_PSB_SAMPLING_H
