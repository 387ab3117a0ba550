// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The whole method on a triangle mesh: area-weighted samples of its faces are segmented by
// segment_point_set(), their labels go back to the faces, and an optional graph cut on the
// dual graph moves the borders onto concave mesh edges.

#ifndef CGAL_LCCH_SEGMENTATION_SEGMENT_MESH_H
#define CGAL_LCCH_SEGMENTATION_SEGMENT_MESH_H

#include <CGAL/LCCH_segmentation/boundary_graph_cut.h>
#include <CGAL/LCCH_segmentation/internal/mesh_sampling.h>
#include <CGAL/LCCH_segmentation/internal/named_parameter.h>
#include <CGAL/LCCH_segmentation/internal/point_cloud.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/parameters.h>
#include <CGAL/LCCH_segmentation/region_growing.h>
#include <CGAL/LCCH_segmentation/segment_point_set.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/for_each.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <numeric>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {

/// The default `number_of_samples` of `segment_mesh()`: the number of points of the Princeton
/// benchmark protocol, at which the defaults of the method were chosen.
constexpr std::size_t default_number_of_samples = 20000;

/// The default `random_seed` of `segment_mesh()`.
constexpr std::uint64_t default_random_seed = 1;

/*!
  \ingroup PkgLCCHSegmentationPipeline

  The refinement of the borders of `segment_mesh()`, given by its named parameter
  `mesh_refinement_options`. When it is on, the labels of the faces (from their samples) are the
  starting point of a graph cut on the mesh's dual graph (a node per face, an edge per interior
  mesh edge) that minimizes, by alpha expansion,
  \f[ \sum_f a_f\,[\ell_f \neq \ell^0_f] \;+\; \lambda\, h \sum_{(f,g)} |e_{fg}|\, w(\theta_{fg})\, [\ell_f \neq \ell_g], \f]
  where \f$\ell^0_f\f$ is the label face \f$f\f$ took from its samples, \f$a_f\f$ its area,
  \f$|e_{fg}|\f$ the length of the edge between faces \f$f\f$ and \f$g\f$, \f$h = \sqrt{A / n}\f$ the
  spacing of the \f$n\f$ samples on the mesh of area \f$A\f$, \f$\lambda\f$ the `smoothness`, and
  \f$w(\theta) = \exp(-(\theta / \theta_0)^2)\f$ with \f$\theta\f$ the dihedral angle of the edge
  where it is concave (the angle between the face normals; 0 where the edge is convex or flat)
  and \f$\theta_0\f$ the `concavity_angle`. A border therefore moves, by up to about
  \f$\lambda h\f$, onto a concave crease, where it costs little (the minima rule), and straightens
  elsewhere; it always lies on mesh edges. A face may take only a label of itself or of a
  neighbor in each round of expansions; rounds repeat until no label changes.
*/
struct Mesh_refinement_options
{
  /// Whether the borders are refined. Default `false`: the faces keep the labels of their
  /// samples. On the Princeton benchmark the refinement lowers 1-RI by about 0.001 and raises the
  /// cut discrepancy by about 1 % (see the manual), too little and too mixed to be the default.
  bool refine_borders = false;
  /// The weight \f$\lambda\f$ of the borders' length against the faces' area, in sample spacings:
  /// about the distance a border moves to reach a crease. Finite and non-negative. Default 2.
  double smoothness = 2.;
  /// The dihedral angle \f$\theta_0\f$, in degrees, at which cutting a concave edge costs
  /// \f$e^{-1}\f$ of cutting a flat one. Finite and positive. Default 20.
  double concavity_angle = 20.;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// A face index map that numbers the faces 0..F-1 in the order of faces(mesh): a dynamic face
// property, which every FaceListGraph has (a Surface_mesh's has room for its removed faces too).
template <typename TriangleMesh>
class Face_numbers
{
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_face_property_t<std::size_t> >::const_type Map;

public:
  explicit Face_numbers(const TriangleMesh& mesh) : m_map(get(CGAL::dynamic_face_property_t<std::size_t>(), mesh))
  {
    std::size_t number = 0;
    for(face_descriptor f : faces(mesh))
      put(m_map, f, number++);
  }

  std::size_t operator()(face_descriptor f) const { return get(m_map, f); }

private:
  Map m_map;
};

// The vertex positions of every face, in the order of faces(mesh), each from the target of
// halfedge(f) on, checked: a mesh with faces, all triangles, with finite coordinates of
// magnitude at most 1e100 (as the point pipeline takes). Isolated vertices are not read.
template <typename TriangleMesh, typename VertexPointMap>
std::vector<Triangle> mesh_triangles(const TriangleMesh& mesh, VertexPointMap vertex_point_map)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  std::size_t number = 0;
  for(face_descriptor f : faces(mesh))
  {
    const auto around = CGAL::halfedges_around_face(halfedge(f, mesh), mesh);
    const std::size_t degree = std::size_t(std::distance(around.begin(), around.end()));
    if(degree != 3)
      throw Invalid_input_error("face " + std::to_string(number) + " has " + std::to_string(degree) +
                                " vertices; segment_mesh() takes triangle meshes: triangulate it with "
                                "CGAL::Polygon_mesh_processing::triangulate_faces()");
    ++number;
  }
  if(number == 0)
    throw Invalid_input_error("the mesh has no face");
  const auto vertex_number = [&](vertex_descriptor v) {
    std::size_t n = 0;
    for(vertex_descriptor w : vertices(mesh))
    {
      if(w == v)
        break;
      ++n;
    }
    return std::to_string(n);
  };
  std::vector<Triangle> triangles;
  triangles.reserve(number);
  for(face_descriptor f : faces(mesh))
  {
    Triangle t;
    std::size_t corner = 0;
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, mesh), mesh))
    {
      const Point p = to_internal_point(get(vertex_point_map, v));
      if(!is_finite(p))
        throw Invalid_input_error("vertex " + vertex_number(v) + " has a non-finite coordinate " + to_string(p));
      if(!(std::abs(p.x()) <= maximum_coordinate && std::abs(p.y()) <= maximum_coordinate &&
           std::abs(p.z()) <= maximum_coordinate))
        throw Invalid_input_error("vertex " + vertex_number(v) + " has a coordinate of magnitude above 1e100 " +
                                  to_string(p) + "; scale the mesh down");
      t[corner++] = p;
    }
    triangles.push_back(t);
  }
  return triangles;
}

// The dual graph of the mesh: an edge per interior mesh edge between the faces it separates
// (numbered as by Face_numbers), with the mesh edge's length and its concave dihedral angle
// (the angle between the face normals where the edge is concave, 0 where it is convex or flat
// or a face is degenerate).
struct Dual_graph
{
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  std::vector<double> lengths;
  std::vector<double> concave_angles;
};

inline double concave_angle(const Vector& n_f, const Vector& n_g, const Vector& across)
{
  // Concave when the neighbor rises on the outer side of the face.
  if(!(n_f * across > 0.))
    return 0.;
  return std::atan2(std::sqrt(CGAL::cross_product(n_f, n_g).squared_length()), n_f * n_g);
}

template <typename TriangleMesh, typename VertexPointMap>
Dual_graph dual_graph(const TriangleMesh& mesh, VertexPointMap vertex_point_map,
                      const Face_numbers<TriangleMesh>& numbers, const std::vector<Triangle>& triangles)
{
  std::vector<Vector> normals(triangles.size());
  for(std::size_t f = 0; f < triangles.size(); ++f)
    normals[f] = triangle_normal(triangles[f]);
  const auto position = [&](auto v) { return to_internal_point(get(vertex_point_map, v)); };
  Dual_graph dual;
  for(auto f : faces(mesh))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh))
    {
      const auto o = opposite(h, mesh);
      if(CGAL::is_border(o, mesh))
        continue;
      const std::size_t i = numbers(f), j = numbers(face(o, mesh));
      if(j <= i) // each edge once, from the face of smaller number
        continue;
      const Point p = position(source(h, mesh)), q = position(target(h, mesh));
      const Point opposite_corner = position(target(next(o, mesh), mesh));
      dual.edges.emplace_back(i, j);
      dual.lengths.push_back(std::sqrt(CGAL::squared_distance(p, q)));
      dual.concave_angles.push_back(concave_angle(normals[i], normals[j], opposite_corner - p));
    }
  return dual;
}

inline void check_mesh_refinement_options(const Mesh_refinement_options& o)
{
  if(!(o.smoothness >= 0.) || !std::isfinite(o.smoothness))
    throw Invalid_input_error("mesh_refinement_options.smoothness must be finite and non-negative, got " +
                              std::to_string(o.smoothness));
  if(!(o.concavity_angle > 0.) || !std::isfinite(o.concavity_angle))
    throw Invalid_input_error("mesh_refinement_options.concavity_angle must be finite and positive, got " +
                              std::to_string(o.concavity_angle));
}

// The graph cut of `Mesh_refinement_options` from the labels `labels` (0..K-1), in place. The
// energy stays that of the starting labels; each round lets a face take the labels of its
// neighbors, so a border moves by at most one face per round, and the energy never rises.
inline void refine_face_borders(const std::vector<Triangle>& triangles, const Dual_graph& dual, double spacing,
                                const Mesh_refinement_options& options, std::vector<std::size_t>& labels)
{
  const std::size_t N = labels.size(), K = number_of_ids(labels);
  if(K < 2)
    return;
  const double theta0 = options.concavity_angle * std::acos(-1.) / 180.;
  std::vector<double> edge_costs(dual.edges.size());
  for(std::size_t e = 0; e < dual.edges.size(); ++e)
  {
    const double ratio = dual.concave_angles[e] / theta0;
    edge_costs[e] = options.smoothness * spacing * dual.lengths[e] * std::exp(-ratio * ratio);
  }
  std::vector<double> areas(N);
  for(std::size_t f = 0; f < N; ++f)
    areas[f] = triangle_area(triangles[f]);
  std::vector<std::vector<std::size_t> > neighbors(N);
  for(const auto& e : dual.edges)
  {
    neighbors[e.first].push_back(e.second);
    neighbors[e.second].push_back(e.first);
  }
  const double forbidden = std::numeric_limits<double>::infinity();
  const std::vector<std::size_t> start = labels;
  std::vector<std::vector<double> > cost(K, std::vector<double>(N));
  // The energy falls every round that changes a label; the bound only guards against a
  // labelling that creeps by one face per round for long.
  const std::size_t maximum_rounds = 100;
  for(std::size_t round = 0; round < maximum_rounds; ++round)
  {
    for(std::vector<double>& c : cost)
      std::fill(c.begin(), c.end(), forbidden);
    for(std::size_t f = 0; f < N; ++f)
    {
      const auto allow = [&](std::size_t l) { cost[l][f] = l == start[f] ? 0. : areas[f]; };
      allow(labels[f]);
      for(std::size_t g : neighbors[f])
        allow(labels[g]);
    }
    const std::vector<std::size_t> before = labels;
    restricted_alpha_expansion(dual.edges, edge_costs, cost, labels, forbidden);
    if(labels == before)
      break;
  }
}

template <typename NamedParameters>
std::size_t number_of_samples(const NamedParameters& np, std::size_t k)
{
  const auto requested = CGAL_LCCH_GET_PARAMETER(np, number_of_samples, default_number_of_samples);
  static_assert(std::is_integral<std::decay_t<decltype(requested)> >::value, "number_of_samples must be an integer");
  if(!(double(requested) >= double(k + 1)))
    throw Invalid_input_error("number_of_samples must be at least number_of_neighbors + 1 = " + std::to_string(k + 1) +
                              ", got " + std::to_string(requested));
  return std::size_t(requested);
}

template <typename NamedParameters>
std::uint64_t random_seed(const NamedParameters& np)
{
  const auto seed = CGAL_LCCH_GET_PARAMETER(np, random_seed, default_random_seed);
  typedef std::decay_t<decltype(seed)> Seed;
  static_assert(std::is_integral<Seed>::value, "random_seed must be an integer");
  if constexpr(std::is_signed<Seed>::value)
    if(seed < 0)
      throw Invalid_input_error("random_seed must be non-negative, got " + std::to_string(seed));
  return std::uint64_t(seed);
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationPipeline

  Segments a triangle mesh into parts with the whole method of `segment_point_set()`, run on
  points sampled on its faces, and gives every face a segment.

  The samples, `number_of_samples` of them, are drawn independently and uniformly by area from
  `random_seed` with a generator of the package's own (xoshiro256**), so the same mesh and seed
  give the same samples on every platform and thread count: a face with probability
  proportional to its area, then a uniform point in that triangle. The samples are segmented as
  a point set without normals: `segment_point_set()` estimates and orients them (stage 0), so
  the mesh's orientation does not matter. The faces' own normals are not used: a face's normal
  is constant across it and jumps at every mesh edge, the defaults were chosen with normals
  fitted over neighborhoods, and the faces' normals score worse on the Princeton benchmark (see
  the manual). The samples depend on the order of `faces(mesh)` and, within a face, on which vertex comes first (the
  target of `halfedge(f, mesh)`); a mesh read by `CGAL::IO::read_polygon_mesh()` keeps the
  order of its file, for a `Surface_mesh` and a `Polyhedron_3` alike.

  A face then takes the label held by most of its samples (ties go to the smallest), and a face
  without a sample (a small or degenerate face) the label of the sample nearest to its
  centroid. With `Mesh_refinement_options::refine_borders`, a graph cut on the dual graph then
  moves the borders onto concave mesh edges (see `Mesh_refinement_options`). The segments are
  numbered `0..K-1` in the order in which `faces(mesh)` first meets them, every number used.
  The result is the same whatever the `ConcurrencyTag`.

  Isolated vertices are ignored. A mesh of several connected components, or with borders, is
  segmented as its samples are.

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
          `CGAL::Parallel_if_available_tag` (the default).
  \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles (`CGAL::Surface_mesh`,
          `CGAL::Polyhedron_3`, or any mesh adapted to CGAL's BGL).
  \tparam FaceSegmentMap a model of `WritablePropertyMap` whose key type is
          `boost::graph_traits<TriangleMesh>::face_descriptor` and whose value type is an integer type.
  \tparam NamedParameters a sequence of \ref PkgLCCHSegmentationNamedParameters "named parameters".

  \param mesh the input mesh.
  \param face_segment_map receives the segment of every face; left untouched when an exception
         is thrown or the callback stops the computation.
  \param np named parameters among the following ones:
  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `mesh`}
      \cgalParamType{a model of `ReadablePropertyMap` whose key type is
                     `boost::graph_traits<TriangleMesh>::vertex_descriptor` and whose value type is
                     the `Point_3` of a CGAL kernel}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, mesh)`}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_samples}
      \cgalParamDescription{the number of points sampled on the mesh}
      \cgalParamType{an integer type, at least `number_of_neighbors` + 1}
      \cgalParamDefault{`default_number_of_samples` (20000), the Princeton benchmark protocol's}
      \cgalParamExtra{above `simplification_size`, `segment_point_set()` simplifies the samples}
    \cgalParamNEnd
    \cgalParamNBegin{random_seed}
      \cgalParamDescription{the seed of the sampling}
      \cgalParamType{a non-negative integer, as a `std::uint64_t`}
      \cgalParamDefault{`default_random_seed` (1)}
    \cgalParamNEnd
    \cgalParamNBegin{mesh_refinement_options}
      \cgalParamDescription{whether and how the borders are moved onto concave mesh edges}
      \cgalParamType{`Mesh_refinement_options`}
      \cgalParamDefault{`Mesh_refinement_options()`: no refinement}
    \cgalParamNEnd
    \cgalParamNBegin{callback}
      \cgalParamDescription{receives the advancement in [0,1]; returning `false` stops the
                            computation cleanly: the function then returns 0}
      \cgalParamType{`std::function<bool(double)>`} \cgalParamDefault{none}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_neighbors, granularity, segmentation_options, simplification_size, last_stage}
      \cgalParamDescription{passed to `segment_point_set()`, which segments the samples}
      \cgalParamType{see `segment_point_set()`} \cgalParamDefault{those of `segment_point_set()`}
    \cgalParamNEnd
    \cgalParamNBegin{segmentation_report}
      \cgalParamDescription{receives the report of `segment_point_set()` on the samples (its
                            `number_of_segments` counts the samples' segments, which may be more
                            than the faces keep)}
      \cgalParamType{`Segmentation_report*`} \cgalParamDefault{`nullptr`: no report}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{unused: the positions are read as double-precision coordinates;
                            only the type matters}
      \cgalParamType{a model of `Kernel`}
      \cgalParamDefault{the kernel of the value type of `vertex_point_map`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \return the number of segments K, or 0 when the callback stopped the computation.
  \throws Invalid_input_error before any work on a mesh without a face, a face that is not a
          triangle, a vertex of a face with a non-finite coordinate or one of magnitude above
          1e100, a mesh whose faces all have zero area or whose area overflows (faces and
          vertices are numbered in the order of `faces(mesh)` and `vertices(mesh)`); and on the errors of
          `segment_point_set()` (bad parameters), or a face segment map whose value type cannot
          hold the ids `0..K-1`.
*/
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename TriangleMesh, typename FaceSegmentMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
std::size_t segment_mesh(const TriangleMesh& mesh, FaceSegmentMap face_segment_map,
                         const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename boost::property_traits<FaceSegmentMap>::value_type Label;
  static_assert(std::is_integral<Label>::value, "the face segment map must have an integer value type");
  const std::size_t k = internal::number_of_neighbors(np);
  const std::size_t count = internal::number_of_samples(np, k);
  const std::uint64_t seed = internal::random_seed(np);
  const Mesh_refinement_options refinement =
    CGAL_LCCH_GET_PARAMETER(np, mesh_refinement_options, Mesh_refinement_options());
  internal::check_mesh_refinement_options(refinement);
  const auto vertex_point_map = CGAL::parameters::choose_parameter(
    CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point), get(CGAL::vertex_point, mesh));

  const std::vector<internal::Triangle> triangles = internal::mesh_triangles(mesh, vertex_point_map);
  const internal::Mesh_samples samples = internal::sample_triangles(triangles, count, seed);

  // segment_point_set() reports into the first 90 % of the user's callback.
  const internal::Progress progress = internal::progress_from(np);
  std::function<bool(double)> forwarded;
  if(progress.callback)
    forwarded = [window = progress.window(0., 0.9)](double t) { return window.report(t); };
  std::vector<std::size_t> indices(samples.points.size()), sample_labels(samples.points.size());
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  const std::size_t sample_segments = segment_point_set<ConcurrencyTag>(
    indices, CGAL::make_property_map(sample_labels),
    parameters::combine(np, CGAL::parameters::point_map(CGAL::make_property_map(samples.points))
                              .geom_traits(internal::Kernel())
                              .callback(forwarded)));
  if(sample_segments == 0)
    return 0;

  std::vector<std::size_t> labels = internal::face_labels_from_samples<ConcurrencyTag>(triangles, samples, sample_labels);
  if(refinement.refine_borders)
  {
    const internal::Face_numbers<TriangleMesh> numbers(mesh);
    const internal::Dual_graph dual = internal::dual_graph(mesh, vertex_point_map, numbers, triangles);
    internal::refine_face_borders(triangles, dual, std::sqrt(samples.total_area / double(count)), refinement, labels);
  }
  labels = internal::relabel_by_first_appearance(labels, internal::number_of_ids(labels));
  const std::size_t K = internal::number_of_ids(labels);
  internal::check_label_range<Label>(K, "face segment map");
  if(!progress.report(1.))
    return 0;
  std::size_t f = 0;
  for(auto face : faces(mesh))
    put(face_segment_map, face, static_cast<Label>(labels[f++]));
  return K;
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_SEGMENT_MESH_H
