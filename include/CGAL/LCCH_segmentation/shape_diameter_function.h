// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 4 of the method, first half: the shape diameter function (SDF) of a point cloud,
// by ray shooting into a tree of small discs centred at the points, with the paper's
// order-relation weighting of the rays (eqs. 10, 11, 13) or the classic mean (eq. 12).

#ifndef CGAL_LCCH_SEGMENTATION_SHAPE_DIAMETER_FUNCTION_H
#define CGAL_LCCH_SEGMENTATION_SHAPE_DIAMETER_FUNCTION_H

#include <CGAL/LCCH_segmentation/internal/enum_names.h>
#include <CGAL/LCCH_segmentation/internal/point_cloud.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/parameters.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/for_each.h>
#include <CGAL/tags.h>

#include <boost/variant/get.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numeric>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {

/*!
  \ingroup PkgLCCHSegmentationStage4
  The value of the shape diameter function at a point that has none: no valid ray remained
  (the rays escape through an open surface, or meet only surfaces that face the wrong way),
  or the point was not sampled (see `Sdf_options::sample_stride`). Every valid value is
  positive, so `sdf < 0` tests for it.
*/
constexpr double no_sdf_value = -1.;

/*!
  \ingroup PkgLCCHSegmentationStage4
  How the lengths of the kept rays of a point are combined into its SDF value.
  Both multiply the length \f$d\f$ of a ray by the cosine of its angle \f$\theta\f$ with the
  inward normal, as the paper's eqs. (12) and (13) do: \f$\cos\theta \, d\f$ is the depth of the
  hit along the inward normal, exactly the thickness for a slab, \f$2R\cos^2\theta\f$ for a
  sphere of radius \f$R\f$.
*/
enum class Sdf_weighting
{
  /// Eq. (13): \f$\sum_k \omega_k \cos\theta_k \, d_k\f$, the rays ranked by \f$\cos\theta\f$
  /// ascending and \f$\omega_k / \omega_{k-1} = \gamma\f$, \f$\sum_k \omega_k = 1\f$ (eqs. 10, 11):
  /// the ray closest to the normal weighs most.
  order_relation,
  /// Eq. (12): the mean of \f$\cos\theta_k \, d_k\f$ over the kept rays.
  classic
};

/// \cond SKIP_IN_MANUAL
namespace internal {
inline const std::array<std::pair<Sdf_weighting, const char*>, 2>& sdf_weighting_names()
{
  static const std::array<std::pair<Sdf_weighting, const char*>, 2> names = {
      {{Sdf_weighting::order_relation, "order_relation"},
       {Sdf_weighting::classic, "classic"}}};
  return names;
}
} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationStage4
  The name of `value`: the enumerator's name.
  \throws std::invalid_argument if `value` is not one of the enumerators
*/
inline std::string to_string(Sdf_weighting value)
{
  return internal::enum_to_name(internal::sdf_weighting_names(), value, "Sdf_weighting");
}

/*!
  \ingroup PkgLCCHSegmentationStage4
  The enumerator named `name`, the inverse of `to_string()`.
  \throws std::invalid_argument if `name` names no enumerator; the message lists the valid names
*/
inline Sdf_weighting sdf_weighting_from_string(const std::string& name)
{
  return internal::enum_from_name(internal::sdf_weighting_names(), name, "sdf weighting");
}

/*!
  \ingroup PkgLCCHSegmentationStage4

  The parameters of the point-cloud shape diameter function (see
  `compute_shape_diameter_function()`). The defaults are the paper's where it gives one (cone
  apex angle \f$2\pi/18\f$, \f$\gamma = 1.2\f$); the others are ours and are explained with each
  member.
*/
struct Sdf_options
{
  /// Full apex angle of the cone of rays around the inward normal, in radians, in
  /// \f$(0, \pi)\f$. The paper's \f$2\pi/18\f$ (20 degrees): the cosine factor then costs at most
  /// \f$1 - \cos^2 10^\circ = 3\%\f$ on a sphere.
  double cone_angle = 2. * 3.14159265358979323846 / 18.;

  /// Number of rays shot per point, at least 1. Default 10, the pipeline's: enough for the
  /// histograms of regions that stage 4 compares. For the value of single points, 30 rays fill
  /// the 20-degree cone at about 3 degrees apart, and the median and the outlier test become
  /// meaningful.
  std::size_t number_of_rays = 10;

  /// How the kept rays are combined.
  Sdf_weighting weighting = Sdf_weighting::order_relation;

  /// The order-relation ratio \f$\gamma = \omega_k / \omega_{k-1}\f$ between the weights of
  /// consecutive rays ranked by \f$\cos\theta\f$, at least 1. The paper's 1.2 ("slightly more
  /// important", Table 1); 1 gives equal weights, that is the classic mean.
  double gamma = 1.2;

  /// Radius of the disc (splat) that stands for the surface around point `i`, as a multiple
  /// of `Neighborhood_graph::spacing(i)` (the mean distance to its k nearest neighbors).
  /// Default 1: for points spread at random (a Poisson process) with density \f$\rho\f$, the
  /// mean distance to the 16 nearest neighbors is \f$1.54/\sqrt\rho\f$, and discs of area
  /// \f$A\f$ leave a share \f$e^{-\rho A}\f$ of the surface uncovered whatever their shape, so
  /// hexagons of that circumradius (\f$A = 2.6 r^2\f$) leave \f$e^{-6.2} \approx 0.2\%\f$
  /// (half the factor would leave 21%, and rays would slip through). The price is an
  /// overshoot of the discs beyond the surface of \f$r^2/2R\f$ on a part of curvature radius
  /// \f$R\f$, under 1% of the thickness as soon as \f$R\f$ spans a dozen spacings.
  double disc_radius_factor = 1.;

  /// Outlier rejection: among the valid rays of a point, those whose length differs from
  /// their median by more than this many median absolute deviations (MAD) are dropped.
  /// Default 3, about two standard deviations of a normal distribution; it is wider than the
  /// whole spread of a uniform distribution (median \f$\pm\f$ 2 MAD), which is what the cone
  /// of a sphere gives, so no ray of a smooth part is lost, while rays that slipped through a
  /// gap to a farther surface are. `std::numeric_limits<double>::infinity()` keeps all rays.
  double outlier_factor = 3.;

  /// A point gets a value only when at least this share of its rays are valid (they hit a
  /// surface that faces back along the ray). Default 0.25: on a closed surface nearly all
  /// rays are valid; a point whose cone mostly escapes lies on an open part of the surface and
  /// its few hits graze a far rim. 0 keeps every point with at least one valid ray.
  double minimum_valid_ray_share = 0.25;

  /// Rays ignore the discs of the point itself and of its graph neighbors, on which they
  /// start. When this is `true` (the default), a neighbor whose normal makes more than 120
  /// degrees with the point's is not ignored: it lies on the opposite side of a part thinner
  /// than the neighborhood, and is the very surface the ray must meet. The risk: a neighbor
  /// whose normal was wrongly flipped becomes a target too, at a distance of about a spacing;
  /// the outlier test drops such rays when they are few. `false` ignores every neighbor.
  bool keep_opposite_neighbors = true;

  /// Compute the SDF of every `sample_stride`-th point only (indices `0, s, 2s, ...`); the
  /// others get `no_sdf_value`. Default 4, the pipeline's: region histograms need far fewer
  /// samples than there are points. Set 1 for a value at every point.
  std::size_t sample_stride = 4;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

inline void check_sdf_options(const Sdf_options& o)
{
  const double pi = 3.14159265358979323846;
  if(!(o.cone_angle > 0. && o.cone_angle < pi))
    throw Invalid_input_error("sdf.cone_angle must lie in (0, pi), got " + std::to_string(o.cone_angle));
  if(o.number_of_rays < 1)
    throw Invalid_input_error("sdf.number_of_rays must be at least 1");
  if(!(o.gamma >= 1.) || !std::isfinite(o.gamma))
    throw Invalid_input_error("sdf.gamma, the order-relation ratio, must be finite and at least 1, got " +
                              std::to_string(o.gamma));
  if(!(o.disc_radius_factor > 0.) || !std::isfinite(o.disc_radius_factor))
    throw Invalid_input_error("sdf.disc_radius_factor must be finite and positive, got " +
                              std::to_string(o.disc_radius_factor));
  if(!(o.outlier_factor > 0.))
    throw Invalid_input_error("sdf.outlier_factor must be positive, got " + std::to_string(o.outlier_factor));
  if(!(o.minimum_valid_ray_share >= 0. && o.minimum_valid_ray_share <= 1.))
    throw Invalid_input_error("sdf.minimum_valid_ray_share must lie in [0, 1], got " +
                              std::to_string(o.minimum_valid_ray_share));
  if(o.sample_stride < 1)
    throw Invalid_input_error("sdf.sample_stride must be at least 1");
}

// The order-relation weights of eqs. (10) and (11) for m indexes ranked by importance
// ascending: weights[k] / weights[k - 1] = gamma, sum 1, the last (most important) largest.
// Eq. (11) as printed, omega_m = (1 + sum_{k=2..m} prod_{i=k..m} gamma_i)^-1, is the weight of
// the *least* important index in the G1 method it comes from (where omega_(k-1) =
// gamma_k omega_k); combined literally with (10) the weights would not sum to 1. We keep what
// (10) and the text say (ratio gamma, growing toward the most important ray, sum 1): that is
// (11) read as the first weight, omega_1 = (1 + gamma + ... + gamma^(m-1))^-1.
// Computed from the top down so that large m underflows to 0 instead of overflowing.
inline void order_relation_weights(std::size_t m, double gamma, std::vector<double>& weights)
{
  weights.assign(m, 0.);
  if(m == 0)
    return;
  weights[m - 1] = 1.;
  for(std::size_t k = m - 1; k > 0; --k)
    weights[k - 1] = weights[k] / gamma;
  double sum = 0.;
  for(double w : weights) // smallest first: the most accurate order of summation
    sum += w;
  for(double& w : weights)
    w /= sum;
}

// A deterministic orthonormal frame (u, v) of the plane orthogonal to the unit vector n:
// u is orthogonal to n and to the coordinate axis least aligned with n.
inline void tangent_frame(const Vector& n, Vector& u, Vector& v)
{
  const double ax = std::abs(n.x()), ay = std::abs(n.y()), az = std::abs(n.z());
  Vector axis(1., 0., 0.);
  if(ay < ax && ay <= az)
    axis = Vector(0., 1., 0.);
  else if(az < ax && az < ay)
    axis = Vector(0., 0., 1.);
  u = CGAL::cross_product(n, axis);
  u = u / std::sqrt(u.squared_length());
  v = CGAL::cross_product(n, u);
}

// One direction of the fixed pattern, in the local frame (u, v, axis): (sin t cos f, sin t sin f, cos t).
struct Ray_pattern_direction
{
  double a, b, c;
};

// m directions spread evenly over the spherical cap of half-angle alpha around the axis: a
// Fibonacci spiral, cos t uniform in [cos alpha, 1] (equal solid angle per ray) and the azimuth
// turning by the golden angle. Ray k is closer to the axis than ray k + 1. One ray: the axis.
inline std::vector<Ray_pattern_direction> ray_pattern(double cone_angle, std::size_t m)
{
  const double pi = 3.14159265358979323846;
  const double golden_angle = pi * (3. - std::sqrt(5.));
  const double cos_alpha = std::cos(cone_angle / 2.);
  std::vector<Ray_pattern_direction> pattern(m);
  if(m == 1)
  {
    pattern[0] = {0., 0., 1.};
    return pattern;
  }
  for(std::size_t k = 0; k < m; ++k)
  {
    const double c = 1. - (double(k) + 0.5) / double(m) * (1. - cos_alpha);
    const double s = std::sqrt((std::max)(0., 1. - c * c));
    const double f = golden_angle * double(k);
    pattern[k] = {s * std::cos(f), s * std::sin(f), c};
  }
  return pattern;
}

// The surface the rays meet: one hexagonal disc (six triangles around the point) per point,
// in the plane orthogonal to its normal, in an AABB tree. A hexagon is the cheapest polygon
// that tiles the plane and stays within 13% of the disc's area; six triangles around the
// centre keep every bounding box small (a fan of four from one corner was slower). One
// triangle of the same area per point was 1.6 times faster, but its corners reach 1.4 times
// as far: rays from concave spots met the discs of nearby non-neighbors, and more points lost
// their value (13 and 43 of 10,000 on the generator's torus and cup, none with hexagons).
class Splat_tree
{
public:
  typedef Kernel::Triangle_3 Triangle;
  typedef std::vector<Triangle>::const_iterator Triangle_iterator;
  typedef CGAL::AABB_triangle_primitive<Kernel, Triangle_iterator> Primitive;
  typedef CGAL::AABB_traits<Kernel, Primitive> Traits;
  typedef CGAL::AABB_tree<Traits> Tree;
  static constexpr std::size_t triangles_per_splat = 6;

  Splat_tree(const std::vector<Point>& points, const std::vector<Vector>& normals,
             const Neighborhood_graph& graph, double radius_factor)
  {
    const double pi = 3.14159265358979323846;
    const std::size_t n = points.size();
    const double fallback = graph.mean_spacing() > 0. ? graph.mean_spacing() : 1.;
    m_triangles.reserve(n * triangles_per_splat);
    std::array<Point, 6> corner;
    for(std::size_t i = 0; i < n; ++i)
    {
      // A point with k exact duplicates has spacing 0: give it the mean spacing, so that no
      // triangle is degenerate.
      const double r = radius_factor * (graph.spacing(i) > 0. ? graph.spacing(i) : fallback);
      Vector u, v;
      tangent_frame(normals[i], u, v);
      for(std::size_t c = 0; c < 6; ++c)
      {
        const double angle = pi / 3. * double(c);
        corner[c] = points[i] + (r * std::cos(angle)) * u + (r * std::sin(angle)) * v;
      }
      for(std::size_t c = 0; c < 6; ++c)
        m_triangles.emplace_back(points[i], corner[c], corner[(c + 1) % 6]);
    }
    // A splat far smaller than its coordinates (a point at 1e37 whose neighbors are 1e20 away)
    // rounds to a degenerate triangle, which CGAL's ray intersection rejects: leave it out.
    for(Triangle_iterator it = m_triangles.begin(); it != m_triangles.end(); ++it)
      if(!it->is_degenerate())
        m_tree.insert(Primitive(it));
    // Built now, once: the queries that follow may run in parallel.
    m_tree.build();
  }

  // The point whose splat a primitive belongs to.
  std::size_t point_of(Triangle_iterator it) const
  {
    return std::size_t(it - m_triangles.begin()) / triangles_per_splat;
  }

  const Tree& tree() const { return m_tree; }

private:
  std::vector<Triangle> m_triangles;
  Tree m_tree;
};

// Which splats a ray from point `source` ignores: its own and those of its graph neighbors
// (the ray starts on them), except, optionally, neighbors facing the opposite way.
struct Splat_skip
{
  const Splat_tree* splats;
  const Neighborhood_graph* graph;
  const std::vector<Vector>* normals;
  std::size_t source;
  bool keep_opposite_neighbors;

  bool operator()(Splat_tree::Triangle_iterator it) const
  {
    const std::size_t q = splats->point_of(it);
    if(q == source)
      return true;
    const auto range = graph->neighbors(source);
    if(!std::binary_search(range.begin(), range.end(), Neighborhood_graph::Index(q)))
      return false;
    // cos 120 degrees = -0.5
    return !(keep_opposite_neighbors && (*normals)[source] * (*normals)[q] < -0.5);
  }
};

// A kept ray: its length d, the cosine of its angle with the inward normal, its pattern index.
struct Sdf_ray
{
  double length;
  double cosine;
  std::size_t index;
};

// Combines the valid rays of one point into its SDF value: outlier rejection on the lengths,
// then eq. (12) or eq. (13). `rays` is in pattern order; `scratch` and `weights` are reused.
inline double combine_rays(std::vector<Sdf_ray>& rays, const Sdf_options& options,
                           std::vector<double>& scratch, std::vector<double>& weights)
{
  if(rays.empty())
    return no_sdf_value;
  if(rays.size() > 1 && std::isfinite(options.outlier_factor))
  {
    scratch.clear();
    for(const Sdf_ray& r : rays)
      scratch.push_back(r.length);
    const double median = internal::median(scratch, Even_median::mean);
    for(double& s : scratch)
      s = std::abs(s - median);
    const double mad = internal::median(scratch, Even_median::mean);
    const double tolerance = options.outlier_factor * mad;
    rays.erase(std::remove_if(rays.begin(), rays.end(),
                              [&](const Sdf_ray& r) { return std::abs(r.length - median) > tolerance; }),
               rays.end());
    // The ray(s) at the median always stay, so rays is not empty.
  }
  double sdf = 0.;
  if(options.weighting == Sdf_weighting::classic)
  {
    for(const Sdf_ray& r : rays)
      sdf += r.cosine * r.length;
    sdf /= double(rays.size());
  }
  else
  {
    // Rank by cos(theta) ascending, ties by pattern index: a total, deterministic order.
    std::sort(rays.begin(), rays.end(), [](const Sdf_ray& a, const Sdf_ray& b) {
      return a.cosine < b.cosine || (a.cosine == b.cosine && a.index > b.index);
    });
    order_relation_weights(rays.size(), options.gamma, weights);
    for(std::size_t k = 0; k < rays.size(); ++k)
      sdf += weights[k] * rays[k].cosine * rays[k].length;
  }
  return std::isfinite(sdf) && sdf > 0. ? sdf : no_sdf_value;
}

// The SDF of every point (every `options.sample_stride`-th one): `sdf[i]` is the value of
// point i or `no_sdf_value`. Normals are unit and outward. Every point is computed on its own
// against a tree built beforehand, so the result does not depend on the concurrency tag.
// Throws Cancelled when `progress.report()` returns false.
template <typename ConcurrencyTag>
void shape_diameter_function(const Neighborhood_graph& graph, const std::vector<Vector>& normals,
                             const Sdf_options& options, std::vector<double>& sdf,
                             const Progress& progress = Progress())
{
  const std::vector<Point>& points = graph.points();
  check_sdf_options(options);
  const std::size_t n = points.size();
  CGAL_precondition(normals.size() == n && graph.number_of_points() == n);
  sdf.assign(n, no_sdf_value);
  if(n == 0)
    return;
  if(!progress.report(0.))
    throw Cancelled();

  const Splat_tree splats(points, normals, graph, options.disc_radius_factor);
  const std::vector<Ray_pattern_direction> pattern = ray_pattern(options.cone_angle, options.number_of_rays);
  const std::size_t m = pattern.size();
  // At least one valid ray, and at least the requested share of them.
  const std::size_t minimum_valid =
    (std::max)(std::size_t(1), std::size_t(std::ceil(options.minimum_valid_ray_share * double(m) - 1e-9)));
  const std::size_t stride = options.sample_stride;
  const std::size_t samples = (n + stride - 1) / stride;
  if(!progress.report(0.1))
    throw Cancelled();
  const Progress rays_progress = progress.window(0.1, 1.);

  typedef Kernel::Ray_3 Ray;
  typedef Splat_tree::Tree Tree;
  typedef typename Tree::template Intersection_and_primitive_id<Ray>::Type Hit;

  const std::size_t chunk = 256;
  const std::size_t chunks = (samples + chunk - 1) / chunk;
  std::vector<std::size_t> chunk_ids(chunks);
  std::iota(chunk_ids.begin(), chunk_ids.end(), std::size_t(0));
  std::atomic<std::size_t> finished(0);
  std::atomic<bool> stop(false);
  CGAL::for_each<ConcurrencyTag>(chunk_ids, [&](std::size_t c) {
    if(stop)
      return false;
    std::vector<Sdf_ray> rays;
    std::vector<double> scratch, weights;
    rays.reserve(m);
    for(std::size_t s = c * chunk; s < (std::min)(samples, (c + 1) * chunk); ++s)
    {
      const std::size_t i = s * stride;
      const Point& p = points[i];
      const Vector inward = -normals[i];
      Vector u, v;
      tangent_frame(normals[i], u, v);
      const Splat_skip skip{&splats, &graph, &normals, i, options.keep_opposite_neighbors};
      // A ray is stored as two points: with a unit direction from a point at 1e37 they would
      // coincide (a degenerate ray, a CGAL precondition; fuzzer finding). Only the direction of
      // `direction` is used below; below 1e15 it stays unit, so results do not change.
      const double magnitude = (std::max)({std::abs(p.x()), std::abs(p.y()), std::abs(p.z())});
      const double reach = magnitude > 1e15 ? magnitude : 1.;
      const double too_close = 1e-9 * graph.spacing(i);
      rays.clear();
      for(std::size_t k = 0; k < m; ++k)
      {
        const Vector direction = reach * (pattern[k].a * u + pattern[k].b * v + pattern[k].c * inward);
        const boost::optional<Hit> hit = splats.tree().first_intersection(Ray(p, direction), skip);
        if(!hit)
          continue; // escaped
        const Point* q = boost::get<Point>(&hit->first);
        if(q == nullptr)
          continue; // the ray lies in the plane of a splat: it grazes the surface
        const std::size_t j = splats.point_of(hit->second);
        // Valid only if the hit surface faces back along the ray: the ray leaves the solid.
        if(!(direction * normals[j] > 0.))
          continue;
        const double length = std::sqrt(CGAL::squared_distance(p, *q));
        if(!(length > too_close))
          continue;
        const double cosine = (direction * inward) / std::sqrt(direction.squared_length());
        rays.push_back({length, cosine, k});
      }
      if(rays.size() >= minimum_valid)
        sdf[i] = combine_rays(rays, options, scratch, weights);
    }
    // In parallel every 4th chunk reports, and the last one: a cloud of fewer than 4 chunks
    // must hear its callback too.
    const std::size_t f = ++finished;
    if(std::is_same<ConcurrencyTag, CGAL::Sequential_tag>::value || f % 4 == 0 || f == chunks)
      if(!rays_progress.report(double(f) / double(chunks)))
        stop = true;
    return true;
  });
  if(stop)
    throw Cancelled();
}

template <typename NamedParameters>
Sdf_options sdf_options(const NamedParameters& np)
{
  const Sdf_options o = stage_options(np, [](const auto& options) { return options.sdf; }, Sdf_options());
  check_sdf_options(o);
  return o;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationStage4

  Computes the shape diameter function (SDF) of a point cloud: at every point, the local
  thickness of the solid the points sample, measured by rays shot into the solid.

  The surface is the point cloud itself: each point \f$q\f$ stands for a small disc (a
  hexagon, six triangles) centred at \f$q\f$, orthogonal to its normal \f$n_q\f$, of radius
  `Sdf_options::disc_radius_factor` times its spacing `Neighborhood_graph::spacing()`, and all discs
  go into a `CGAL::AABB_tree`. From every point \f$p\f$, `Sdf_options::number_of_rays` rays leave in a
  fixed pattern (a Fibonacci spiral over the cone of apex angle `Sdf_options::cone_angle` around the
  inward normal \f$-n_p\f$, turned by a frame derived from \f$n_p\f$ alone), and each takes its
  first hit, ignoring the discs of \f$p\f$ and of its neighbors in the k-nearest-neighbor graph,
  on which it starts. A ray is valid when it meets a disc whose normal makes an acute angle
  with it (\f$\vec{pq} \cdot n_q > 0\f$: the ray leaves the solid through its far side) and,
  being a first hit, sees nothing in between. Ray lengths farther than `Sdf_options::outlier_factor`
  median absolute deviations from their median are dropped; the remaining lengths \f$d_k\f$,
  at angles \f$\theta_k\f$ from \f$-n_p\f$, give
  \f$\mathrm{SDF}_p = \sum_k \omega_k \cos\theta_k \, d_k\f$, with the paper's order-relation
  weights (rays ranked by \f$\cos\theta\f$ ascending, \f$\omega_k / \omega_{k-1} = \gamma\f$,
  \f$\sum \omega_k = 1\f$, eqs. 10, 11, 13) or equal weights \f$1/m\f$ (eq. 12), see
  `Sdf_weighting`. The factor \f$\cos\theta\f$ makes each ray count for its depth along the
  normal: a slab of thickness \f$t\f$ gives exactly \f$t\f$, a sphere of radius \f$R\f$ gives
  \f$2R\cos^2\theta\f$, within 3% of \f$2R\f$ for the default cone.

  A point whose valid rays are fewer than `Sdf_options::minimum_valid_ray_share` of its rays (rays that
  escape through an open surface are not valid), or that is skipped by `Sdf_options::sample_stride`,
  gets `no_sdf_value`. Parts thinner than the radius of the neighborhoods (the k nearest
  neighbors reach the opposite side) are measured only because opposite-facing neighbors are
  kept as targets (see `Sdf_options::keep_opposite_neighbors`); the neighborhood graph, and
  every other stage, is then unreliable there anyway.

  Every point is computed on its own, so the values are the same, bit for bit, whatever the
  concurrency tag.

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
          `CGAL::Parallel_if_available_tag` (the default).
  \tparam PointRange a model of `ConstRange`; the value type of its iterator is the key type of
          `point_map`, `normal_map` and `sdf_map`.
  \tparam SdfMap a model of `ShapeDiameterMap`.
  \tparam NamedParameters a sequence of \ref PkgLCCHSegmentationNamedParameters "named parameters".

  \param points the input points, with unit outward normals (see `estimate_normals()`).
  \param sdf_map the property map that receives the SDF value of every point, `no_sdf_value`
         for the points that get none.
         \pre `sdf_map` accepts every element of `points` as a key (its size is not checked).
  \param np named parameters among the following ones:
  \cgalNamedParamsBegin
    \cgalParamNBegin{point_map}
      \cgalParamDescription{a property map associating points to the elements of `points`}
      \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of the
                     iterator of `PointRange` and whose value type is the `Point_3` of a CGAL kernel}
      \cgalParamDefault{`CGAL::Identity_property_map`, or the point map of a `CGAL::Point_set_3`}
    \cgalParamNEnd
    \cgalParamNBegin{normal_map}
      \cgalParamDescription{a property map associating outward normals to the elements of `points`}
      \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of the
                     iterator of `PointRange` and whose value type is the `Vector_3` of a CGAL kernel}
      \cgalParamDefault{the normal map of a `CGAL::Point_set_3`; required for other ranges}
      \cgalParamExtra{normals need not be unit: they are normalized; a zero normal is an error}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_neighbors}
      \cgalParamDescription{the k of the neighborhood graph, which gives the spacing (disc
                            radii) and the neighbors whose discs rays ignore}
      \cgalParamType{`int`, at least 3} \cgalParamDefault{16}
    \cgalParamNEnd
    \cgalParamNBegin{segmentation_options}
      \cgalParamDescription{the settings of the stages; this function reads `Segmentation_options::sdf`
                            (an `Sdf_options`: the cone, the rays, their weighting, the discs)}
      \cgalParamType{`Segmentation_options`}
      \cgalParamDefault{`Segmentation_options()`: as the pipeline, 10 rays from every 4th
                        point, enough for region histograms; for the value of every point set
                        `Sdf_options::sample_stride` to 1 (and 30 rays for single values)}
    \cgalParamNEnd
    \cgalParamNBegin{callback}
      \cgalParamDescription{receives the advancement in [0,1]; returning `false` stops the
                            computation: every point then gets `no_sdf_value` and the function
                            returns 0}
      \cgalParamType{`std::function<bool(double)>`} \cgalParamDefault{none}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{unused: the rays are shot in double precision on a copy of the
                            positions and normals; only the type matters (see
                            \ref PkgLCCHSegmentationNamedParameters)}
      \cgalParamType{a model of `Kernel`}
      \cgalParamDefault{the kernel of the value type of `point_map`}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \return the number of points that got a value.
  \throws Invalid_input_error if the range is empty or has at most k points, a coordinate is
          not finite or of magnitude above 1e100, a `CGAL::Point_set_3` has no normal map, a
          normal is zero or not finite, all points coincide, or a parameter is out of range.
*/
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename PointRange,
          typename SdfMap, typename NamedParameters = parameters::Default_named_parameters>
std::size_t compute_shape_diameter_function(const PointRange& points, SdfMap sdf_map,
                                            const NamedParameters& np = parameters::default_values())
{
  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  CGAL_static_assertion_msg(NP_helper::has_normal_map(),
                            "compute_shape_diameter_function() needs a normal_map");
  const Sdf_options options = internal::sdf_options(np);
  std::vector<internal::Point> point_copy;
  std::vector<internal::Vector> normal_copy;
  internal::copy_points(points, NP_helper::get_const_point_map(points, np), point_copy);
  if(!internal::range_has_normals(points, internal::has_parameter<NamedParameters, CGAL::internal_np::normal_t>()))
    throw Invalid_input_error("the point set has no normals; call estimate_normals() first");
  internal::copy_normals(points, NP_helper::get_normal_map(points, np), normal_copy);

  const internal::Progress progress = internal::progress_from(np);
  std::vector<double> sdf;
  try
  {
    const Neighborhood_graph graph = internal::build_neighborhood_graph<ConcurrencyTag>(
      std::move(point_copy), internal::number_of_neighbors(np), progress.window(0., 0.2));
    internal::shape_diameter_function<ConcurrencyTag>(graph, normal_copy, options, sdf, progress.window(0.2, 1.));
  }
  catch(const internal::Cancelled&)
  {
    sdf.assign(normal_copy.size(), no_sdf_value);
  }
  internal::write_per_point(points, sdf_map, [&](std::size_t i) { return sdf[i]; });
  return std::size_t(std::count_if(sdf.begin(), sdf.end(), [](double s) { return s != no_sdf_value; }));
}

/*!
  \ingroup PkgLCCHSegmentationStage4

  The same on the neighborhood graph of `points` (`build_neighborhood_graph()`), which gives
  the positions, the spacing and the neighbors, as `segment_point_set()` does. The named
  parameters are those above but `point_map` and `number_of_neighbors`, which the graph fixes.

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
          `CGAL::Parallel_if_available_tag` (the default).
  \tparam PointRange a model of `ConstRange`; the value type of its iterator is the key type of
          `normal_map` and `sdf_map`.
  \tparam SdfMap a model of `ShapeDiameterMap`.
  \tparam NamedParameters a sequence of \ref PkgLCCHSegmentationNamedParameters "named parameters".

  \param points the points of `graph`, in the same order, with outward normals.
  \param graph their neighborhood graph.
  \param sdf_map the property map that receives the SDF value of every point, `no_sdf_value`
         for the points that get none.
         \pre `sdf_map` accepts every element of `points` as a key (its size is not checked).
  \param np named parameters among the following ones:
  \cgalNamedParamsBegin
    \cgalParamNBegin{normal_map}
      \cgalParamDescription{a property map associating outward normals to the elements of `points`}
      \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of the
                     iterator of `PointRange` and whose value type is the `Vector_3` of a CGAL kernel}
      \cgalParamDefault{the normal map of a `CGAL::Point_set_3`; required for other ranges}
      \cgalParamExtra{normals need not be unit: they are normalized; a zero normal is an error}
    \cgalParamNEnd
    \cgalParamNBegin{segmentation_options}
      \cgalParamDescription{the settings of the stages; this function reads `Segmentation_options::sdf`
                            (an `Sdf_options`: the cone, the rays, their weighting, the discs)}
      \cgalParamType{`Segmentation_options`}
      \cgalParamDefault{`Segmentation_options()`: as the pipeline, 10 rays from every 4th
                        point, enough for region histograms; for the value of every point set
                        `Sdf_options::sample_stride` to 1 (and 30 rays for single values)}
    \cgalParamNEnd
    \cgalParamNBegin{callback}
      \cgalParamDescription{receives the advancement in [0,1]; returning `false` stops the
                            computation: every point then gets `no_sdf_value` and the function
                            returns 0}
      \cgalParamType{`std::function<bool(double)>`} \cgalParamDefault{none}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{unused: the rays are shot in double precision; only the type matters
                            (see \ref PkgLCCHSegmentationNamedParameters)}
      \cgalParamType{a model of `Kernel`}
      \cgalParamDefault{the kernel of the value type of `point_map`, a named parameter that this
                        function does not otherwise read}
      \cgalParamExtra{over a range whose elements are not CGAL points (indices), give
                      `point_map` or `geom_traits`, or the default does not exist}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \return the number of points that got a value.
  \throws Invalid_input_error if a `CGAL::Point_set_3` has no normal map, a normal is zero or
          not finite, `graph` does not have as many points as the range, or a setting of
          `Sdf_options` is out of its range.
*/
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename PointRange,
          typename SdfMap, typename NamedParameters = parameters::Default_named_parameters>
std::size_t compute_shape_diameter_function(const PointRange& points, const Neighborhood_graph& graph, SdfMap sdf_map,
                                            const NamedParameters& np = parameters::default_values())
{
  typedef Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  CGAL_static_assertion_msg(NP_helper::has_normal_map(),
                            "compute_shape_diameter_function() needs a normal_map");
  const Sdf_options options = internal::sdf_options(np);
  const std::vector<internal::Vector> normal_copy = internal::normals_of_graph_points(points, graph, np);
  std::vector<double> sdf;
  try
  {
    internal::shape_diameter_function<ConcurrencyTag>(graph, normal_copy, options, sdf, internal::progress_from(np));
  }
  catch(const internal::Cancelled&)
  {
    sdf.assign(normal_copy.size(), no_sdf_value);
  }
  internal::write_per_point(points, sdf_map, [&](std::size_t i) { return sdf[i]; });
  return std::size_t(std::count_if(sdf.begin(), sdf.end(), [](double s) { return s != no_sdf_value; }));
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_SHAPE_DIAMETER_FUNCTION_H
