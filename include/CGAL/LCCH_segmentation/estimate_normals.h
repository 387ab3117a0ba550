// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 0 of the method: oriented normals when the input has none.

#ifndef CGAL_LCCH_SEGMENTATION_ESTIMATE_NORMALS_H
#define CGAL_LCCH_SEGMENTATION_ESTIMATE_NORMALS_H

#include <CGAL/LCCH_segmentation/internal/point_cloud.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/parameters.h>

#include <CGAL/jet_estimate_normals.h>
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Eigen_matrix.h>
#include <CGAL/Eigen_vector.h>
#include <Eigen/QR>
#include <CGAL/for_each.h>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/kruskal_min_spanning_tree.hpp>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cstddef>
#include <atomic>
#include <functional>
#include <limits>
#include <utility>
#include <numeric>
#include <optional>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {

/// \cond SKIP_IN_MANUAL
namespace internal {

// Flips, per connected component of `graph`, all normals when they point inward. The test is
// the sign of the surface's bending: seen from outside, a solid's surface bends away from its
// normals more than toward them (its total mean curvature is positive: always where it is
// convex, and on closed shapes unless deep pits riddle them; on the part of a solid a scan sees,
// the silhouette bends away from the scanner), so with outward normals the relation values
// (n_i - n_j) . (p_i - p_j) / |p_i - p_j| of stage 1 sum to a positive number, and flipping
// every normal negates each of them. Each point's relations weigh its spacing, so that a dense
// patch does not outvote a sparse one of the same area.
inline void orient_outward(const std::vector<Point>& points, const Neighborhood_graph& graph,
                           std::vector<Vector>& normals)
{
  std::vector<std::size_t> component;
  const std::size_t count = graph.connected_components(component);
  // Far outliers do not vote: a point 1,000 sizes away weighs a thousand points of the shape,
  // and its relations would decide the shape's orientation. A component of outliers only votes
  // with all its points.
  std::vector<char> voter = isolated_points(graph, 20.);
  std::vector<char> has_inlier(count, 0);
  for(std::size_t i = 0; i < points.size(); ++i)
    if(!voter[i])
      has_inlier[component[i]] = 1;
  for(std::size_t i = 0; i < points.size(); ++i)
    voter[i] = !voter[i] || !has_inlier[component[i]];
  std::vector<double> bending(count, 0.);
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    if(!voter[i])
      continue;
    double sum = 0.;
    for(std::size_t e = graph.entry_begin(i); e < graph.entry_end(i); ++e)
    {
      const std::size_t j = graph.target(e);
      const Vector d = points[i] - points[j];
      const double length = std::sqrt(d.squared_length());
      if(length > 0.)
        sum += ((normals[i] - normals[j]) * d) / length;
    }
    bending[component[i]] += graph.spacing(i) * sum;
  }
  for(std::size_t i = 0; i < points.size(); ++i)
    if(bending[component[i]] < 0.)
      normals[i] = -normals[i];
}

// Flips, per connected component of `graph`, all normals when they point away from the
// `viewpoint` a scan was taken from. Every point the scanner saw faces it, but near the
// silhouette a fitted normal may lean past the line of sight: each point votes with the cosine
// between its normal and its line of sight, weighted by its area, so grazing points, whose
// side is uncertain, weigh least.
inline void orient_toward(const std::vector<Point>& points, const Neighborhood_graph& graph, const Point& viewpoint,
                          std::vector<Vector>& normals)
{
  std::vector<std::size_t> component;
  const std::size_t count = graph.connected_components(component);
  std::vector<double> vote(count, 0.);
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    const Vector sight = viewpoint - points[i];
    const double length = std::sqrt(sight.squared_length());
    if(length > 0.)
      vote[component[i]] += graph.spacing(i) * graph.spacing(i) * (normals[i] * sight) / length;
  }
  for(std::size_t i = 0; i < points.size(); ++i)
    if(vote[component[i]] < 0.)
      normals[i] = -normals[i];
}

// Consistent orientation by propagation along a minimum spanning tree of the kNN graph, as in
// CGAL::mst_orient_normals() (Hoppe et al. 1992), with one change that CGAL's function does
// not allow: its Riemannian graph weighs an edge 1 - |n_i . n_j|, which is smallest between
// the two sides of a thin wall (a cup, a vase: parallel normals, a few spacings apart), so the
// orientation jumps across the wall and flips whole regions. Here an edge also pays the square
// of how far it leaves the tangent planes, max(|d . n_i|, |d . n_j|) for the unit direction d:
// about 0 along the surface, about 1 across a wall, which is then used only where nothing else
// connects. Each component of the graph is seeded at its highest point with an upward normal
// (outward there for a closed surface), before the outward vote of orient_outward().
inline void orient_along_spanning_tree(const std::vector<Point>& points, const Neighborhood_graph& graph,
                                       std::vector<Vector>& normals)
{
  typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                boost::property<boost::edge_weight_t, double> >
    Graph;
  const std::size_t n = points.size();
  Graph g(n);
  for(std::size_t i = 0; i < n; ++i)
    for(auto j : graph.neighbors(i))
    {
      if(j <= i)
        continue;
      Vector d = points[j] - points[i];
      const double length = std::sqrt(d.squared_length());
      double cross = 1.;
      if(length > 0.)
      {
        d = d / length;
        cross = (std::max)(std::abs(d * normals[i]), std::abs(d * normals[j]));
      }
      boost::add_edge(i, std::size_t(j), 1. - std::abs(normals[i] * normals[j]) + cross * cross, g);
    }
  std::vector<boost::graph_traits<Graph>::edge_descriptor> tree;
  boost::kruskal_minimum_spanning_tree(g, std::back_inserter(tree));
  std::vector<std::vector<std::size_t> > children(n);
  for(const auto& e : tree)
  {
    const std::size_t a = boost::source(e, g), b = boost::target(e, g);
    children[a].push_back(b);
    children[b].push_back(a);
  }
  // Seeds: the highest point of each component (ties by index).
  std::vector<std::size_t> component;
  const std::size_t count = graph.connected_components(component);
  std::vector<std::size_t> seed(count, std::size_t(-1));
  for(std::size_t i = 0; i < n; ++i)
  {
    std::size_t& s = seed[component[i]];
    if(s == std::size_t(-1) || points[i].z() > points[s].z())
      s = i;
  }
  std::vector<char> done(n, 0);
  std::vector<std::size_t> stack;
  for(std::size_t s : seed)
  {
    if(normals[s].z() < 0.)
      normals[s] = -normals[s];
    done[s] = 1;
    stack.assign(1, s);
    while(!stack.empty())
    {
      const std::size_t i = stack.back();
      stack.pop_back();
      for(std::size_t j : children[i])
        if(!done[j])
        {
          if(normals[i] * normals[j] < 0.)
            normals[j] = -normals[j];
          done[j] = 1;
          stack.push_back(j);
        }
    }
  }
}

// A model of CGAL's `SvdTraits` for the jet fit: the least-squares solution of the (k+1) x 6
// system by a column-pivoting Householder QR instead of `CGAL::Eigen_svd`'s Jacobi SVD. Both
// solve the same system; on a full-rank one (any neighborhood that is not degenerate) their
// solutions agree to rounding, and the QR costs a fraction of the SVD, which was 1.25 of the
// 6.47 G instructions of the whole pipeline on 50,000 points (callgrind, sequential). A
// rank-deficient system (all neighbors on a line) gets a basic solution instead of the
// minimum-norm one; its normal is meaningless either way. The returned condition number is the
// ratio of the extreme diagonal entries of R (Monge_via_jet_fitting only stores it).
struct Jet_fitting_qr_traits
{
  typedef double FT;
  typedef CGAL::Eigen_vector<FT> Vector;
  typedef CGAL::Eigen_matrix<FT> Matrix;

  static FT solve(const Matrix& M, Vector& B)
  {
    const Eigen::ColPivHouseholderQR<Matrix::EigenType> qr(M.eigen_object());
    B.eigen_object() = qr.solve(Vector::EigenType(B.eigen_object()));
    const auto diagonal = qr.matrixQR().diagonal().cwiseAbs();
    const FT smallest = diagonal.minCoeff();
    return smallest > 0. ? diagonal.maxCoeff() / smallest : std::numeric_limits<FT>::infinity();
  }
};

// Jet-fitted normals, oriented along a spanning tree, then per component of `graph` outward,
// or toward `viewpoint` (in the graph's frame) when there is one. The jet fitting, the long
// part, reports to `progress`; throws Cancelled when it asks to stop.
template <typename ConcurrencyTag>
void estimate_normals(const Neighborhood_graph& graph, std::size_t k, std::vector<Vector>& normals,
                      const Progress& progress = Progress(), const std::optional<Point>& viewpoint = std::nullopt)
{
  typedef Neighborhood_graph::Index Index;
  const std::vector<Point>& points = graph.points();
  typedef Indexed_map<Point> Point_map;
  typedef Indexed_map<Vector> Normal_map;
  const std::size_t n = points.size();
  normals.assign(n, Vector(0., 0., 0.));
  Point_map point_map(points);
  Normal_map normal_map(normals);

  std::vector<Index> indices(n);
  std::iota(indices.begin(), indices.end(), Index(0));
  // The jet fit of jet_estimate_normals() (degree 2, on the point and its k nearest
  // neighbors, as that function takes them), fed from the neighborhood graph when it holds
  // those neighbors: jet_estimate_normals() would build a second kd-tree and query it again,
  // which took 70 % of its time (callgrind, 20,000 points: 1.67 of 2.46 G instructions).
  const std::size_t degree = 2, minimum_fit = (degree + 1) * (degree + 2) / 2;
  if(k + 1 >= minimum_fit && k <= graph.k())
  {
    typedef CGAL::Monge_via_jet_fitting<Kernel, CGAL::Simple_cartesian<double>, Jet_fitting_qr_traits> Monge_fitting;
    std::atomic<std::size_t> done(0);
    std::atomic<bool> stop(false);
    CGAL::for_each<ConcurrencyTag>(indices, [&](Index i) {
      if(stop)
        return false;
      // Progress every 1024 points (the reports are serialized by Progress).
      if(progress.callback && (++done % 1024) == 0 && !progress.report(double(done) / double(n)))
      {
        stop = true;
        return false;
      }
      std::vector<std::pair<double, Index>> near;
      for(Index j : graph.neighbors(i))
        near.emplace_back(CGAL::squared_distance(points[i], points[j]), j);
      const std::size_t take = (std::min)(near.size(), k);
      std::partial_sort(near.begin(), near.begin() + std::ptrdiff_t(take), near.end());
      std::vector<Point> fit(1, points[i]);
      for(std::size_t t = 0; t < take; ++t)
        fit.push_back(points[near[t].second]);
      // Too few points, or all of them coincident (the fit would divide by a zero extent):
      // the normal is left zero and replaced below.
      if(fit.size() < minimum_fit || take == 0 || near[take - 1].first == 0.)
        return true;
      Monge_fitting monge;
      normals[i] = monge(fit.begin(), fit.end(), degree, 1).normal_direction();
      return true;
    });
  }
  else
  {
    // CGAL calls its callback at every point (from a helper thread every 10 microseconds in
    // parallel): the user's callback hears of every 1%.
    double next_report = 0.;
    std::function<bool(double)> callback;
    if(progress.callback)
      callback = [&progress, &next_report](double t) {
        if(t < next_report && t < 1.)
          return true;
        next_report = t + 0.01;
        return progress.report(t);
      };
    // By reference: CGAL 5.5's jet_estimate_normals() binds a const reference to the copy that
    // get_parameter() returns, which dies at once (ASan: stack-use-after-scope, found by the
    // fuzzer); through std::cref the reference binds to `callback` itself.
    CGAL::jet_estimate_normals<ConcurrencyTag>(
      indices, static_cast<unsigned int>(k),
      CGAL::parameters::point_map(point_map).normal_map(normal_map).degree_fitting(2).callback(std::cref(callback)));
    if(progress.stopped())
      throw Cancelled();
  }
  if(progress.stopped())
    throw Cancelled();

  // A degenerate neighborhood (collinear or coincident neighbors) can leave a normal that is
  // not finite: take the normal of the nearest neighbor that has one.
  for(std::size_t i = 0; i < n; ++i)
  {
    if(is_finite(normals[i]) && normals[i].squared_length() > 0.5)
      continue;
    Vector replacement(0., 0., 1.);
    double best = -1.;
    for(Index j : graph.neighbors(i))
    {
      const Vector& m = normals[j];
      if(!is_finite(m) || m.squared_length() < 0.5)
        continue;
      const double d = CGAL::squared_distance(points[i], points[j]);
      if(best < 0. || d < best)
      {
        best = d;
        replacement = m;
      }
    }
    normals[i] = replacement;
  }

  orient_along_spanning_tree(points, graph, normals);
  if(viewpoint)
    orient_toward(points, graph, *viewpoint, normals);
  else
    orient_outward(points, graph, normals);
}

// The neighbors of the jet fitting: `requested`, or number_of_neighbors but at least 6. A
// degree-2 jet has 6 coefficients: CGAL's fitting needs at least 6 points (with fewer its
// precondition fails, or, with assertions off, it fits garbage).
inline std::size_t number_of_normal_neighbors(const std::optional<std::size_t>& requested, std::size_t k)
{
  const std::size_t k_normals = requested ? *requested : (std::max)(std::size_t(6), k);
  if(k_normals < 6)
    throw Invalid_input_error("number_of_normal_neighbors must be at least 6 (a degree-2 jet has 6 coefficients), got " +
                              std::to_string(k_normals));
  return k_normals;
}

// The same with the setting read from `np`, for a graph of `k` neighbors.
inline std::optional<Point> viewpoint_in_frame(const CGAL::internal_np::Param_not_found&, const Position_frame&)
{
  return std::nullopt;
}

template <typename P>
std::optional<Point> viewpoint_in_frame(const P& viewpoint, const Position_frame& frame)
{
  const Point v = to_internal_point(viewpoint);
  if(!(std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z())))
    throw Invalid_input_error("the viewpoint (" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ", " +
                              std::to_string(v.z()) + ") is not finite");
  return frame(v);
}

template <typename P>
std::optional<Point> viewpoint_in_frame(const std::optional<P>& viewpoint, const Position_frame& frame)
{
  return viewpoint ? viewpoint_in_frame(*viewpoint, frame) : std::nullopt;
}

// The `viewpoint` named parameter moved into `frame`, the frame of the points, if there is one.
template <typename NamedParameters>
std::optional<Point> viewpoint(const NamedParameters& np, const Position_frame& frame)
{
  return viewpoint_in_frame(CGAL::parameters::get_parameter(np, internal_np::viewpoint), frame);
}

template <typename NamedParameters>
std::size_t number_of_normal_neighbors(const NamedParameters& np, std::size_t k)
{
  return number_of_normal_neighbors(
    stage_options(np, [](const auto& options) { return options.number_of_normal_neighbors; },
                  std::optional<std::size_t>()),
    k);
}

// Writes `normals` to the normal map of `np` (or of a Point_set_3), in the vector type of its
// geometric traits.
template <typename PointRange, typename NamedParameters>
void write_normals(PointRange& points, const std::vector<Vector>& normals, const NamedParameters& np)
{
  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  typedef typename NP_helper::Geom_traits::Vector_3 User_vector;
  write_per_point(points, NP_helper::get_normal_map(points, np), [&](std::size_t i) {
    return User_vector(normals[i].x(), normals[i].y(), normals[i].z());
  });
}

template <typename PointRange>
void prepare_normal_map(PointRange&)
{}

template <typename P, typename V>
void prepare_normal_map(CGAL::Point_set_3<P, V>& points)
{
  if(!points.has_normal_map())
    points.add_normal_map();
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationStage0

  Estimates an outward unit normal for every point: `CGAL::jet_estimate_normals()`
  (degree-2 jets over k neighbors), then a consistent orientation within each connected part
  by propagation along a minimum spanning tree of the kNN graph (BGL's Kruskal), as
  `CGAL::mst_orient_normals()` does but with edges that leave the tangent planes penalized, so
  that the orientation does not jump across thin walls; then one outward flip per connected
  component of the neighborhood graph, decided by the surface's bending: with outward normals a
  solid's surface bends away from them more than toward them, on a closed surface as on the part of
  it that a scan sees, so the relation values \f$(n_i - n_j) \cdot (p_i - p_j) / |p_i - p_j|\f$ of
  the graph's edges (stage 1's), each point's weighted by its spacing, sum to a positive number.
  The rule holds for shapes whose centroid lies outside them (a torus, a "C") and for one-sided
  views of solids; it fails on a surface seen from inside (a room, a bowl from within), for which
  the `viewpoint` is the guarantee.

  This function does not report progress: it reads no `callback`.

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
          `CGAL::Parallel_if_available_tag` (the default).
  \tparam PointRange a model of `Range`; the value type of its iterator is the key type of
          `point_map` and `normal_map`.
  \tparam NamedParameters a sequence of \ref PkgLCCHSegmentationNamedParameters "named parameters".

  \param points the input points; for a `CGAL::Point_set_3` without normals a normal map is added.
  \param np named parameters among the following ones:
  \cgalNamedParamsBegin
    \cgalParamNBegin{point_map}
      \cgalParamDescription{a property map associating points to the elements of `points`}
      \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of the
                     iterator of `PointRange` and whose value type is the `Point_3` of a CGAL kernel}
      \cgalParamDefault{`CGAL::Identity_property_map`, or the point map of a `CGAL::Point_set_3`}
    \cgalParamNEnd
    \cgalParamNBegin{normal_map}
      \cgalParamDescription{the property map that receives the unit outward normals}
      \cgalParamType{a model of `WritablePropertyMap` whose key type is the value type of the
                     iterator of `PointRange` and whose value type is `geom_traits::Vector_3`}
      \cgalParamDefault{the normal map of a `CGAL::Point_set_3`, added if it has none; required for
                        other ranges (a compile-time error without it)}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_neighbors}
      \cgalParamDescription{the k of the neighborhood graph, along which the normals are oriented
                            and whose connected components are flipped outward}
      \cgalParamType{`int`, at least 3}
      \cgalParamDefault{16}
    \cgalParamNEnd
    \cgalParamNBegin{segmentation_options}
      \cgalParamDescription{the settings of the stages; this function reads
                            `Segmentation_options::number_of_normal_neighbors`, the neighbors of
                            the jet fitting}
      \cgalParamType{`Segmentation_options`}
      \cgalParamDefault{`Segmentation_options()`: as many neighbors as `number_of_neighbors`, at least 6}
    \cgalParamNEnd
    \cgalParamNBegin{viewpoint}
      \cgalParamDescription{the position a scan was taken from: the normals of each connected part
                            point toward it instead of outward of a closed surface}
      \cgalParamType{a `Point_3` of any CGAL kernel, with finite coordinates}
      \cgalParamDefault{none: outward, by the bending vote}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{the kernel whose `Vector_3` is the type of the normals written to
                            `normal_map`; nothing is computed with it: the normals are computed in
                            double precision}
      \cgalParamType{a model of `Kernel`}
      \cgalParamDefault{the kernel of the value type of `point_map`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws Invalid_input_error on an empty range, too few points (at most the larger of k and
          the number of jet neighbors), a non-finite coordinate or one of magnitude above 1e100,
          points that all coincide, `number_of_neighbors` below 3 or
          `Segmentation_options::number_of_normal_neighbors` below 6.
*/
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters>
void estimate_normals(PointRange& points, const NamedParameters& np = parameters::default_values())
{
  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  CGAL_static_assertion_msg(NP_helper::has_normal_map(), "estimate_normals() needs a normal_map");
  internal::prepare_normal_map(points);

  std::vector<internal::Point> copy;
  internal::copy_points(points, NP_helper::get_const_point_map(points, np), copy);
  const std::size_t k = internal::number_of_neighbors(np);
  const std::size_t k_normals = internal::number_of_normal_neighbors(np, k);
  internal::check_point_count(copy, (std::max)(k, k_normals));
  const std::optional<internal::Point> viewpoint = internal::viewpoint(np, internal::position_frame(copy));
  const Neighborhood_graph graph = internal::build_neighborhood_graph<ConcurrencyTag>(std::move(copy), k);
  std::vector<internal::Vector> normals;
  internal::estimate_normals<ConcurrencyTag>(graph, k_normals, normals, internal::Progress(), viewpoint);
  internal::write_normals(points, normals, np);
}

/*!
  \ingroup PkgLCCHSegmentationStage0

  The same on the neighborhood graph of `points` (`build_neighborhood_graph()`), which it uses
  instead of building its own, as `segment_point_set()` does: the positions are the graph's, and
  the normals are oriented along it.

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
          `CGAL::Parallel_if_available_tag` (the default).
  \tparam PointRange a model of `Range`; the value type of its iterator is the key type of
          `normal_map`.
  \tparam NamedParameters a sequence of \ref PkgLCCHSegmentationNamedParameters "named parameters".

  \param points the points of `graph`, in the same order; for a `CGAL::Point_set_3` without
         normals a normal map is added.
  \param graph their neighborhood graph.
  \param np named parameters among the following ones:
  \cgalNamedParamsBegin
    \cgalParamNBegin{normal_map}
      \cgalParamDescription{the property map that receives the unit outward normals}
      \cgalParamType{a model of `WritablePropertyMap` whose key type is the value type of the
                     iterator of `PointRange` and whose value type is `geom_traits::Vector_3`}
      \cgalParamDefault{the normal map of a `CGAL::Point_set_3`, added if it has none; required for
                        other ranges (a compile-time error without it)}
    \cgalParamNEnd
    \cgalParamNBegin{segmentation_options}
      \cgalParamDescription{the settings of the stages; this function reads
                            `Segmentation_options::number_of_normal_neighbors`, the neighbors of
                            the jet fitting}
      \cgalParamType{`Segmentation_options`}
      \cgalParamDefault{`Segmentation_options()`: as many neighbors as the graph's `k`, at least 6}
      \cgalParamExtra{up to the graph's `k` the jet fitting takes its neighbors from the graph;
                      above it, `CGAL::jet_estimate_normals()` searches them}
    \cgalParamNEnd
    \cgalParamNBegin{viewpoint}
      \cgalParamDescription{the position a scan was taken from: the normals of each connected part
                            point toward it instead of outward of a closed surface}
      \cgalParamType{a `Point_3` of any CGAL kernel, with finite coordinates}
      \cgalParamDefault{none: outward, by the bending vote}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{the kernel whose `Vector_3` is the type of the normals written to
                            `normal_map`; nothing is computed with it}
      \cgalParamType{a model of `Kernel`}
      \cgalParamDefault{the kernel of the value type of `point_map`, a named parameter that this
                        function does not otherwise read}
      \cgalParamExtra{over a range whose elements are not CGAL points (indices), give
                      `point_map` or `geom_traits`, or the default does not exist}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \throws Invalid_input_error if `graph` does not have as many points as the range, has at most
          as many points as the jet fitting takes neighbors, or all its points coincide, or if
          `Segmentation_options::number_of_normal_neighbors` is below 6.
*/
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters>
void estimate_normals(PointRange& points, const Neighborhood_graph& graph,
                      const NamedParameters& np = parameters::default_values())
{
  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  CGAL_static_assertion_msg(NP_helper::has_normal_map(), "estimate_normals() needs a normal_map");
  internal::check_graph_of_range(graph, std::size_t(std::distance(points.begin(), points.end())));
  internal::prepare_normal_map(points);
  const std::size_t k_normals = internal::number_of_normal_neighbors(np, graph.k());
  internal::check_point_count(graph.points(), k_normals);
  std::optional<internal::Point> viewpoint;
  if constexpr(internal::has_parameter<NamedParameters, internal_np::viewpoint_t>())
  {
    // The graph holds the points in its own frame; the viewpoint comes in the range's.
    std::vector<internal::Point> copy;
    internal::copy_points(points, NP_helper::get_const_point_map(points, np), copy);
    viewpoint = internal::viewpoint(np, internal::position_frame(copy));
  }
  std::vector<internal::Vector> normals;
  internal::estimate_normals<ConcurrencyTag>(graph, k_normals, normals, internal::Progress(), viewpoint);
  internal::write_normals(points, normals, np);
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_ESTIMATE_NORMALS_H
