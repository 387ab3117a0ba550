// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Area-weighted sampling of triangles and the transfer of the samples' labels back to the
// triangles: the one implementation that segment_mesh() and the Princeton benchmark runner
// (benchmark/psb) share, so that the benchmark measures what segment_mesh() does.

#ifndef CGAL_LCCH_SEGMENTATION_INTERNAL_MESH_SAMPLING_H
#define CGAL_LCCH_SEGMENTATION_INTERNAL_MESH_SAMPLING_H

#include <CGAL/LCCH_segmentation/internal/point_cloud.h>
#include <CGAL/LCCH_segmentation/region_growing.h>

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/for_each.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace LCCH_segmentation {
namespace internal {

typedef std::array<Point, 3> Triangle;

// Area of a triangle, with the arithmetic of psb::face_area() (benchmark/psb/mesh.h), which
// weighs the benchmark's scores by area.
inline double triangle_area(const Triangle& t)
{
  const double u[3] = {t[1].x() - t[0].x(), t[1].y() - t[0].y(), t[1].z() - t[0].z()};
  const double v[3] = {t[2].x() - t[0].x(), t[2].y() - t[0].y(), t[2].z() - t[0].z()};
  const double x = u[1] * v[2] - u[2] * v[1];
  const double y = u[2] * v[0] - u[0] * v[2];
  const double z = u[0] * v[1] - u[1] * v[0];
  return 0.5 * std::sqrt(x * x + y * y + z * z);
}

// Unit normal by the right-hand rule on the vertex order (the mesh's orientation); zero for a
// degenerate triangle.
inline Vector triangle_normal(const Triangle& t)
{
  const Vector n = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
  const double length = std::sqrt(n.squared_length());
  return length > 0. && std::isfinite(length) ? n / length : Vector(0., 0., 0.);
}

inline Point triangle_centroid(const Triangle& t)
{
  return Point((t[0].x() + t[1].x() + t[2].x()) / 3., (t[0].y() + t[1].y() + t[2].y()) / 3.,
               (t[0].z() + t[1].z() + t[2].z()) / 3.);
}

inline std::uint64_t splitmix64(std::uint64_t& state)
{
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// xoshiro256** (Blackman and Vigna) seeded through splitmix64, also the generator of the
// benchmark runner's corruptions: written out because the distributions of <random> differ
// between standard libraries.
class Sampling_random_generator
{
public:
  explicit Sampling_random_generator(std::uint64_t seed)
  {
    for(std::uint64_t& s : m_state)
      s = splitmix64(seed);
  }

  std::uint64_t next()
  {
    const std::uint64_t result = rotate_left(m_state[1] * 5, 7) * 9;
    const std::uint64_t t = m_state[1] << 17;
    m_state[2] ^= m_state[0];
    m_state[3] ^= m_state[1];
    m_state[1] ^= m_state[2];
    m_state[0] ^= m_state[3];
    m_state[2] ^= t;
    m_state[3] = rotate_left(m_state[3], 45);
    return result;
  }

  // Uniform in [0, 1), from the top 53 bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

private:
  static std::uint64_t rotate_left(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t m_state[4];
};

// Points on a mesh, each with its face.
struct Mesh_samples
{
  std::vector<Point> points;
  std::vector<std::size_t> faces;
  double total_area = 0.;
};

// `count` points drawn independently and uniformly by area (also the benchmark runner's
// samples, benchmark/psb/sampling.h): a face with probability proportional to its area (binary
// search in the cumulative areas), then a uniform point in it. A face of zero area gets no
// sample.
inline Mesh_samples sample_triangles(const std::vector<Triangle>& triangles, std::size_t count, std::uint64_t seed)
{
  std::vector<double> cumulative(triangles.size());
  double total = 0.;
  for(std::size_t f = 0; f < triangles.size(); ++f)
  {
    total += triangle_area(triangles[f]);
    cumulative[f] = total;
  }
  if(!std::isfinite(total))
    throw Invalid_input_error("the area of the mesh overflows double precision; scale the mesh down");
  if(!(total > 0.))
    throw Invalid_input_error("the mesh has zero area: all its " + std::to_string(triangles.size()) +
                              " faces are degenerate");
  Mesh_samples out;
  out.total_area = total;
  out.points.reserve(count);
  out.faces.reserve(count);
  Sampling_random_generator random(seed);
  for(std::size_t i = 0; i < count; ++i)
  {
    // The first face whose cumulative area exceeds u is never a zero-area face (its value equals
    // its predecessor's); the clamp and the walk back guard the rounding edges.
    const double u = random.uniform() * total;
    std::size_t f = std::size_t(std::upper_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin());
    if(f >= cumulative.size())
      f = cumulative.size() - 1;
    while(f > 0 && cumulative[f] == cumulative[f - 1])
      --f;
    // p = (1 - sqrt(r1)) a + sqrt(r1) (1 - r2) b + sqrt(r1) r2 c is uniform in the triangle.
    const double s = std::sqrt(random.uniform());
    const double r2 = random.uniform();
    const double wa = 1. - s, wb = s * (1. - r2), wc = s * r2;
    const Triangle& t = triangles[f];
    out.points.emplace_back(wa * t[0].x() + wb * t[1].x() + wc * t[2].x(), wa * t[0].y() + wb * t[1].y() + wc * t[2].y(),
                            wa * t[0].z() + wb * t[1].z() + wc * t[2].z());
    out.faces.push_back(f);
  }
  return out;
}

// The majority label of the samples of every face, ties to the smallest label; `no_region` for a
// face without a sample.
inline std::vector<std::size_t> majority_face_labels(std::size_t number_of_faces,
                                                     const std::vector<std::size_t>& sample_faces,
                                                     const std::vector<std::size_t>& sample_labels)
{
  CGAL_precondition(sample_faces.size() == sample_labels.size());
  // The samples grouped by face (a counting sort), then a vote over each face's few samples.
  std::vector<std::size_t> offset(number_of_faces + 1, 0);
  for(std::size_t f : sample_faces)
    ++offset[f + 1];
  for(std::size_t f = 0; f < number_of_faces; ++f)
    offset[f + 1] += offset[f];
  std::vector<std::size_t> by_face(sample_faces.size());
  std::vector<std::size_t> fill(offset.begin(), offset.end() - 1);
  for(std::size_t i = 0; i < sample_faces.size(); ++i)
    by_face[fill[sample_faces[i]]++] = sample_labels[i];
  std::vector<std::size_t> labels(number_of_faces, no_region);
  for(std::size_t f = 0; f < number_of_faces; ++f)
  {
    const auto begin = by_face.begin() + std::ptrdiff_t(offset[f]), end = by_face.begin() + std::ptrdiff_t(offset[f + 1]);
    std::sort(begin, end); // runs of equal labels, smallest first: the first longest run wins a tie
    std::ptrdiff_t best = 0;
    for(auto run = begin; run != end;)
    {
      const auto run_end = std::upper_bound(run, end, *run);
      if(run_end - run > best)
      {
        best = run_end - run;
        labels[f] = *run;
      }
      run = run_end;
    }
  }
  return labels;
}

// The label of every face: the majority of its samples, or, for a face without a sample, the
// label of the sample nearest to its centroid (a CGAL kd-tree over the samples).
template <typename ConcurrencyTag>
std::vector<std::size_t> face_labels_from_samples(const std::vector<Triangle>& triangles, const Mesh_samples& samples,
                                                  const std::vector<std::size_t>& sample_labels)
{
  std::vector<std::size_t> labels = majority_face_labels(triangles.size(), samples.faces, sample_labels);
  std::vector<std::size_t> without_sample;
  for(std::size_t f = 0; f < labels.size(); ++f)
    if(labels[f] == no_region)
      without_sample.push_back(f);
  if(without_sample.empty())
    return labels;
  typedef CGAL::Search_traits_adapter<std::uint32_t, Indexed_map<Point>, CGAL::Search_traits_3<Kernel> > Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  typedef typename Search::Tree Tree;
  const Indexed_map<Point> point_map(samples.points);
  std::vector<std::uint32_t> ids(samples.points.size());
  std::iota(ids.begin(), ids.end(), std::uint32_t(0));
  Tree tree(ids.begin(), ids.end(), typename Tree::Splitter(), Traits(point_map));
  tree.build();
  // Each query writes only its own face: the same labels whatever the thread count.
  CGAL::for_each<ConcurrencyTag>(without_sample, [&](std::size_t f) {
    Search search(tree, triangle_centroid(triangles[f]), 1, 0., true, typename Search::Distance(point_map));
    labels[f] = sample_labels[search.begin()->first];
    return true;
  });
  return labels;
}

} // namespace internal
} // namespace LCCH_segmentation
} // namespace CGAL
/// \endcond

#endif // CGAL_LCCH_SEGMENTATION_INTERNAL_MESH_SAMPLING_H
