// This file is part of the LCCH_segmentation package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Deterministic point clouds sampled on analytic solids, with the ground-truth part of every
// point: the test data of every stage of the segmentation.

#ifndef CGAL_LCCH_SEGMENTATION_SAMPLE_SHAPES_H
#define CGAL_LCCH_SEGMENTATION_SAMPLE_SHAPES_H

#include <CGAL/LCCH_segmentation/internal/enum_names.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace LCCH_segmentation {

/*!
  \ingroup PkgLCCHSegmentationUtilities
  The analytic solids that `generate_sample_shape()` samples. All dimensions are exact (the
  tests check the samples against them); `z` is up, every shape is roughly of unit size.
  Parts are numbered from 0 and meet at concave creases, as the parts of real objects do.

  - `sphere`: radius 1, centered at the origin. 1 part.
  - `ellipsoid`: semi-axes (1, 0.6, 0.4) along x, y, z, centered at the origin. 1 part.
  - `torus`: axis z, center the origin, major radius 1, minor radius 0.35. 1 part; its
    centroid lies outside the solid.
  - `c_shape`: a thick "C": the part of the torus of axis z, major radius 0.7, minor radius
    0.25 whose angle around z lies in [45, 315] degrees (the opening faces +x), closed by two
    flat discs at its ends. 1 part; its centroid lies outside the solid.
  - `table`: the box [-0.6, 0.6] x [-0.4, 0.4] x [0.7, 0.8] (part 0, the top) on four vertical
    cylinders of radius 0.05 spanning z in [0, 0.75], whose upper ends are buried in the top;
    their axes at (-0.5, -0.3), (0.5, -0.3), (-0.5, 0.3), (0.5, 0.3) are parts 1, 2, 3, 4.
    5 parts.
  - `snowman`: three fused spheres, bottom center (0, 0, 0) radius 0.5 (part 0), middle center
    (0, 0, 0.7) radius 0.35 (part 1), head center (0, 0, 1.15) radius 0.25 (part 2). Each
    sphere's visible surface is its part; parts meet at the intersection circles. 3 parts.
  - `dumbbell`: spheres of radius 0.35 centered at (-0.7, 0, 0) (part 0) and (0.7, 0, 0)
    (part 2), joined by the bar, the cylinder of axis x, radius 0.12, x in [-0.7, 0.7]
    (part 1). 3 parts.
  - `cup`: height 1, wall and bottom thickness 0.08. Body (part 0): the cylinder of axis z,
    radius 0.4, z in [0, 1], minus the hollow, radius 0.32, z in [0.08, 1]; its surface is
    the outer wall, the inner wall, the outer bottom, the inner bottom and the rim annulus.
    Handle (part 1): the tube of the torus in the plane y = 0, center (0.4, 0, 0.5), major
    radius 0.25, minor radius 0.05, cut at x = 0.36 (mid-wall), so that it is fused on the
    outer wall and does not reach the hollow. 2 parts.
*/
enum class Sample_shape { sphere, ellipsoid, torus, c_shape, table, snowman, dumbbell, cup };

/*!
  \ingroup PkgLCCHSegmentationUtilities
  A point cloud with exact normals and the ground-truth part of every point, as produced by
  `generate_sample_shape()`. The three vectors have the same size; entry `i` of each describes
  point `i`.

  \tparam Kernel a model of `Kernel`
*/
template <typename Kernel>
struct Labeled_point_cloud
{
  /// the sampled points
  std::vector<typename Kernel::Point_3> points;
  /// the exact unit outward normals of the solid at the (undisplaced) points
  std::vector<typename Kernel::Vector_3> normals;
  /// the ground-truth part of each point, in `0 .. number_of_parts - 1`
  std::vector<int> labels;
  /// the number of parts of the shape (see `Sample_shape`)
  int number_of_parts = 0;
};

/// \cond SKIP_IN_MANUAL
namespace internal {
namespace sample_shapes {

// A point or vector in double, whatever the kernel; a class of this namespace so that the
// operators below are found by argument-dependent lookup.
struct Vec
{
  std::array<double, 3> c;
  double& operator[](std::size_t i) { return c[i]; }
  double operator[](std::size_t i) const { return c[i]; }
};

inline Vec operator+(const Vec& a, const Vec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec operator-(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec operator*(double s, const Vec& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Only std::mt19937 raw outputs (whose sequence the standard fixes), +, -, *, / and sqrt go
// into the positions, so that a seed gives the same cloud on every IEEE-754 platform; std
// distributions and trigonometric functions are implementation-defined or not correctly rounded.
class Random_source
{
public:
  explicit Random_source(std::uint32_t seed) : m_generator(seed) {}

  // Uniform in [0, 1), 53 random bits.
  double uniform()
  {
    const std::uint32_t high = static_cast<std::uint32_t>(m_generator()) >> 5; // 27 bits
    const std::uint32_t low = static_cast<std::uint32_t>(m_generator()) >> 6;  // 26 bits
    return (double(high) * 67108864. + double(low)) * (1. / 9007199254740992.);
  }

  double uniform(double a, double b) { return a + (b - a) * uniform(); }

  // Uniform on the unit circle, by rejection in the square: no trigonometry.
  std::array<double, 2> unit_vector_2()
  {
    for(;;)
    {
      const double x = uniform(-1., 1.), y = uniform(-1., 1.);
      const double s = x * x + y * y;
      if(s <= 1. && s > 1e-12)
      {
        const double l = std::sqrt(s);
        return {x / l, y / l};
      }
    }
  }

  // Uniform on the unit sphere, by rejection in the cube.
  Vec unit_vector_3()
  {
    for(;;)
    {
      const Vec v = {uniform(-1., 1.), uniform(-1., 1.), uniform(-1., 1.)};
      const double s = dot(v, v);
      if(s <= 1. && s > 1e-12)
        return (1. / std::sqrt(s)) * v;
    }
  }

  // Uniform in the unit disc.
  std::array<double, 2> point_in_unit_disc()
  {
    for(;;)
    {
      const double x = uniform(-1., 1.), y = uniform(-1., 1.);
      if(x * x + y * y <= 1.)
        return {x, y};
    }
  }

  // Standard normal: the polar form of Box-Muller (no trigonometry; the second value is dropped).
  double gaussian()
  {
    for(;;)
    {
      const double x = uniform(-1., 1.), y = uniform(-1., 1.);
      const double s = x * x + y * y;
      if(s < 1. && s > 0.)
        return x * std::sqrt(-2. * std::log(s) / s);
    }
  }

private:
  std::mt19937 m_generator;
};

struct Surface_sample
{
  Vec point;
  Vec normal;
};

// A surface patch of one solid. `sample` draws a point uniformly from a proposal measure of
// total mass `proposal_area`, then keeps it with a probability that makes the kept points
// uniform by area on the patch with density 1 / proposal_area; it returns false when it drops
// the draw (a rejection, or a portion of the surface that is cut away). Choosing patches in
// proportion to `proposal_area` thus samples the union of all patches uniformly by area.
struct Surface_patch
{
  double proposal_area;
  int label;
  std::size_t solid;
  std::function<bool(Random_source&, Surface_sample&)> sample;
};

struct Shape_model
{
  std::vector<Surface_patch> patches;
  std::vector<std::function<bool(const Vec&)>> solid_interiors; // open interiors
  int number_of_parts = 0;
  Vec bbox_min = {0., 0., 0.}, bbox_max = {0., 0., 0.};
};

constexpr double pi = 3.14159265358979323846;

// An orthonormal frame: primitives are described in local coordinates (u, v, w).
struct Frame
{
  Vec origin, u, v, w;
  Vec point(double a, double b, double c) const { return origin + a * u + b * v + c * w; }
  Vec direction(double a, double b, double c) const { return a * u + b * v + c * w; }
  Vec local(const Vec& p) const
  {
    const Vec d = p - origin;
    return {dot(d, u), dot(d, v), dot(d, w)};
  }
};

inline Frame frame_z(const Vec& origin) { return {origin, {1., 0., 0.}, {0., 1., 0.}, {0., 0., 1.}}; }
inline Frame frame_x(const Vec& origin) { return {origin, {0., 1., 0.}, {0., 0., 1.}, {1., 0., 0.}}; }

inline std::function<bool(const Vec&)> sphere_interior(const Vec& center, double radius)
{
  return [=](const Vec& p) { const Vec d = p - center; return dot(d, d) < radius * radius; };
}

inline Surface_patch sphere_patch(const Vec& center, double radius, int label, std::size_t solid)
{
  return {4. * pi * radius * radius, label, solid,
          [=](Random_source& random, Surface_sample& s) {
            s.normal = random.unit_vector_3();
            s.point = center + radius * s.normal;
            return true;
          }};
}

// The lateral surface of the cylinder of radius r around the frame's w axis, w in [w0, w1].
// `outward` false turns the normals toward the axis (the wall of a hollow).
inline Surface_patch cylinder_wall_patch(const Frame& f, double r, double w0, double w1, bool outward,
                                         int label, std::size_t solid)
{
  return {2. * pi * r * (w1 - w0), label, solid,
          [=](Random_source& random, Surface_sample& s) {
            const std::array<double, 2> c = random.unit_vector_2();
            s.point = f.point(r * c[0], r * c[1], random.uniform(w0, w1));
            s.normal = f.direction(outward ? c[0] : -c[0], outward ? c[1] : -c[1], 0.);
            return true;
          }};
}

// The annulus r0 <= rho <= r1 (a disc when r0 = 0) in the plane w = w0 of the frame, normal
// +w or -w.
inline Surface_patch annulus_patch(const Frame& f, double r0, double r1, double w0, bool normal_up,
                                   int label, std::size_t solid)
{
  return {pi * r1 * r1, label, solid,
          [=](Random_source& random, Surface_sample& s) {
            const std::array<double, 2> d = random.point_in_unit_disc();
            if(d[0] * d[0] + d[1] * d[1] < (r0 * r0) / (r1 * r1))
              return false;
            s.point = f.point(r1 * d[0], r1 * d[1], w0);
            s.normal = f.direction(0., 0., normal_up ? 1. : -1.);
            return true;
          }};
}

inline std::function<bool(const Vec&)> cylinder_interior(const Frame& f, double r, double w0, double w1)
{
  return [=](const Vec& p) {
    const Vec q = f.local(p);
    return q[0] * q[0] + q[1] * q[1] < r * r && q[2] > w0 && q[2] < w1;
  };
}

// Points of the torus of the frame (axis w, major radius R, minor radius r): the angle around
// the axis has direction (cu, cv) in the (u, v) plane, the angle around the tube (cos t, sin t).
inline Vec torus_point(const Frame& f, double R, double r, const std::array<double, 2>& around_axis,
                       const std::array<double, 2>& around_tube)
{
  const double rho = R + r * around_tube[0];
  return f.point(rho * around_axis[0], rho * around_axis[1], r * around_tube[1]);
}

// The torus surface; `keep` cuts portions away (it receives the point in world coordinates
// and the direction around the axis).
inline Surface_patch torus_patch(const Frame& f, double R, double r,
                                 std::function<bool(const Vec&, const std::array<double, 2>&)> keep,
                                 int label, std::size_t solid)
{
  // The area element is r (R + r cos t): accept a uniform t with probability (R + r cos t) / (R + r).
  return {4. * pi * pi * r * (R + r), label, solid,
          [=](Random_source& random, Surface_sample& s) {
            const std::array<double, 2> a = random.unit_vector_2();
            const std::array<double, 2> t = random.unit_vector_2();
            if(random.uniform() * (R + r) >= R + r * t[0])
              return false;
            s.point = torus_point(f, R, r, a, t);
            if(keep && !keep(s.point, a))
              return false;
            s.normal = f.direction(t[0] * a[0], t[0] * a[1], t[1]);
            return true;
          }};
}

inline bool inside_torus_tube(const Frame& f, double R, double r, const Vec& p)
{
  const Vec q = f.local(p);
  const double rho = std::sqrt(q[0] * q[0] + q[1] * q[1]) - R;
  return rho * rho + q[2] * q[2] < r * r;
}

inline Shape_model sphere_model()
{
  Shape_model m;
  m.number_of_parts = 1;
  m.solid_interiors.push_back(sphere_interior({0., 0., 0.}, 1.));
  m.patches.push_back(sphere_patch({0., 0., 0.}, 1., 0, 0));
  m.bbox_min = {-1., -1., -1.};
  m.bbox_max = {1., 1., 1.};
  return m;
}

inline Shape_model ellipsoid_model()
{
  const Vec axes = {1., 0.6, 0.4};
  Shape_model m;
  m.number_of_parts = 1;
  m.solid_interiors.push_back([=](const Vec& p) {
    const double x = p[0] / axes[0], y = p[1] / axes[1], z = p[2] / axes[2];
    return x * x + y * y + z * z < 1.;
  });
  // The map u -> (a ux, b uy, c uz) from the unit sphere scales areas by
  // abc |(ux/a, uy/b, uz/c)|: accept a uniform u with probability |(ux/a, uy/b, uz/c)| c_min.
  const double c_min = std::min(axes[0], std::min(axes[1], axes[2]));
  m.patches.push_back({4. * pi * axes[0] * axes[1] * axes[2] / c_min, 0, 0,
                       [=](Random_source& random, Surface_sample& s) {
                         const Vec u = random.unit_vector_3();
                         const Vec g = {u[0] / axes[0], u[1] / axes[1], u[2] / axes[2]};
                         const double l = std::sqrt(dot(g, g));
                         if(random.uniform() >= l * c_min)
                           return false;
                         s.point = {axes[0] * u[0], axes[1] * u[1], axes[2] * u[2]};
                         s.normal = (1. / l) * g;
                         return true;
                       }});
  m.bbox_min = {-axes[0], -axes[1], -axes[2]};
  m.bbox_max = axes;
  return m;
}

inline Shape_model torus_model()
{
  const double R = 1., r = 0.35;
  const Frame f = frame_z({0., 0., 0.});
  Shape_model m;
  m.number_of_parts = 1;
  m.solid_interiors.push_back([=](const Vec& p) { return inside_torus_tube(f, R, r, p); });
  m.patches.push_back(torus_patch(f, R, r, nullptr, 0, 0));
  m.bbox_min = {-R - r, -R - r, -r};
  m.bbox_max = {R + r, R + r, r};
  return m;
}

inline Shape_model c_shape_model()
{
  const double R = 0.7, r = 0.25;
  const Frame f = frame_z({0., 0., 0.});
  const double h = std::sqrt(0.5); // cos 45 = sin 45
  Shape_model m;
  m.number_of_parts = 1;
  // The opening is the wedge of directions (x, y) with x > |y|.
  m.solid_interiors.push_back([=](const Vec& p) {
    return !(p[0] > std::abs(p[1])) && inside_torus_tube(f, R, r, p);
  });
  m.patches.push_back(torus_patch(
      f, R, r, [](const Vec&, const std::array<double, 2>& a) { return !(a[0] > std::abs(a[1])); }, 0, 0));
  // End discs in the planes of angle +45 and -45 degrees, normals toward the opening.
  for(const double sign : {1., -1.})
  {
    const Vec radial = {h, sign * h, 0.};
    const Frame cap = {R * radial, radial, {0., 0., 1.}, {h, -sign * h, 0.}};
    m.patches.push_back(annulus_patch(cap, 0., r, 0., true, 0, 0));
  }
  // The arc spans angles 45..315 degrees: x is largest at the end caps' outer edge.
  m.bbox_min = {-R - r, -R - r, -r};
  m.bbox_max = {(R + r) * h, R + r, r};
  return m;
}

inline Shape_model table_model()
{
  const Vec top_min = {-0.6, -0.4, 0.7}, top_max = {0.6, 0.4, 0.8};
  const double leg_radius = 0.05, leg_top = 0.75;
  Shape_model m;
  m.number_of_parts = 5;
  m.solid_interiors.push_back([=](const Vec& p) {
    for(int i = 0; i < 3; ++i)
      if(!(p[i] > top_min[i] && p[i] < top_max[i]))
        return false;
    return true;
  });
  // The six faces of the top, each with its outward normal.
  for(int axis = 0; axis < 3; ++axis)
    for(const bool upper : {false, true})
    {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      const double area = (top_max[a] - top_min[a]) * (top_max[b] - top_min[b]);
      m.patches.push_back({area, 0, 0, [=](Random_source& random, Surface_sample& s) {
                             s.point[axis] = upper ? top_max[axis] : top_min[axis];
                             s.point[a] = random.uniform(top_min[a], top_max[a]);
                             s.point[b] = random.uniform(top_min[b], top_max[b]);
                             s.normal = {0., 0., 0.};
                             s.normal[axis] = upper ? 1. : -1.;
                             return true;
                           }});
    }
  const std::array<std::array<double, 2>, 4> legs = {{{-0.5, -0.3}, {0.5, -0.3}, {-0.5, 0.3}, {0.5, 0.3}}};
  for(std::size_t i = 0; i < legs.size(); ++i)
  {
    const Frame f = frame_z({legs[i][0], legs[i][1], 0.});
    const int label = int(i) + 1;
    m.solid_interiors.push_back(cylinder_interior(f, leg_radius, 0., leg_top));
    m.patches.push_back(cylinder_wall_patch(f, leg_radius, 0., leg_top, true, label, i + 1));
    m.patches.push_back(annulus_patch(f, 0., leg_radius, 0., false, label, i + 1));
    m.patches.push_back(annulus_patch(f, 0., leg_radius, leg_top, true, label, i + 1));
  }
  m.bbox_min = {top_min[0], top_min[1], 0.};
  m.bbox_max = top_max;
  return m;
}

inline Shape_model snowman_model()
{
  const std::array<Vec, 3> centers = {{{0., 0., 0.}, {0., 0., 0.7}, {0., 0., 1.15}}};
  const std::array<double, 3> radii = {0.5, 0.35, 0.25};
  Shape_model m;
  m.number_of_parts = 3;
  for(std::size_t i = 0; i < 3; ++i)
  {
    m.solid_interiors.push_back(sphere_interior(centers[i], radii[i]));
    m.patches.push_back(sphere_patch(centers[i], radii[i], int(i), i));
  }
  m.bbox_min = {-0.5, -0.5, -0.5};
  m.bbox_max = {0.5, 0.5, 1.4};
  return m;
}

inline Shape_model dumbbell_model()
{
  const double sphere_radius = 0.35, bar_radius = 0.12, half_length = 0.7;
  const Frame bar = frame_x({0., 0., 0.});
  Shape_model m;
  m.number_of_parts = 3;
  m.solid_interiors.push_back(sphere_interior({-half_length, 0., 0.}, sphere_radius));
  m.patches.push_back(sphere_patch({-half_length, 0., 0.}, sphere_radius, 0, 0));
  m.solid_interiors.push_back(cylinder_interior(bar, bar_radius, -half_length, half_length));
  m.patches.push_back(cylinder_wall_patch(bar, bar_radius, -half_length, half_length, true, 1, 1));
  m.patches.push_back(annulus_patch(bar, 0., bar_radius, -half_length, false, 1, 1));
  m.patches.push_back(annulus_patch(bar, 0., bar_radius, half_length, true, 1, 1));
  m.solid_interiors.push_back(sphere_interior({half_length, 0., 0.}, sphere_radius));
  m.patches.push_back(sphere_patch({half_length, 0., 0.}, sphere_radius, 2, 2));
  const double e = half_length + sphere_radius;
  m.bbox_min = {-e, -sphere_radius, -sphere_radius};
  m.bbox_max = {e, sphere_radius, sphere_radius};
  return m;
}

inline Shape_model cup_model()
{
  const double height = 1., outer = 0.4, thickness = 0.08, inner = outer - thickness;
  const Frame body = frame_z({0., 0., 0.});
  // The handle's torus lies in the plane y = 0: its axis is y.
  const Frame handle = {{outer, 0., 0.5}, {1., 0., 0.}, {0., 0., 1.}, {0., 1., 0.}};
  const double handle_R = 0.25, handle_r = 0.05, handle_cut = outer - thickness / 2.;
  Shape_model m;
  m.number_of_parts = 2;
  m.solid_interiors.push_back([=](const Vec& p) {
    const double rho2 = p[0] * p[0] + p[1] * p[1];
    const bool in_cylinder = rho2 < outer * outer && p[2] > 0. && p[2] < height;
    const bool in_hollow = rho2 <= inner * inner && p[2] >= thickness;
    return in_cylinder && !in_hollow;
  });
  m.patches.push_back(cylinder_wall_patch(body, outer, 0., height, true, 0, 0));
  m.patches.push_back(cylinder_wall_patch(body, inner, thickness, height, false, 0, 0));
  m.patches.push_back(annulus_patch(body, 0., outer, 0., false, 0, 0));
  m.patches.push_back(annulus_patch(body, 0., inner, thickness, true, 0, 0));
  m.patches.push_back(annulus_patch(body, inner, outer, height, true, 0, 0));
  m.solid_interiors.push_back([=](const Vec& p) {
    return p[0] > handle_cut && inside_torus_tube(handle, handle_R, handle_r, p);
  });
  m.patches.push_back(torus_patch(
      handle, handle_R, handle_r, [=](const Vec& p, const std::array<double, 2>&) { return p[0] > handle_cut; },
      1, 1));
  m.bbox_min = {-outer, -outer, 0.};
  m.bbox_max = {outer + handle_R + handle_r, outer, height};
  return m;
}

inline Shape_model shape_model(Sample_shape shape)
{
  switch(shape)
  {
  case Sample_shape::sphere: return sphere_model();
  case Sample_shape::ellipsoid: return ellipsoid_model();
  case Sample_shape::torus: return torus_model();
  case Sample_shape::c_shape: return c_shape_model();
  case Sample_shape::table: return table_model();
  case Sample_shape::snowman: return snowman_model();
  case Sample_shape::dumbbell: return dumbbell_model();
  case Sample_shape::cup: return cup_model();
  }
  throw std::invalid_argument("generate_sample_shape(): unknown Sample_shape value " +
                              std::to_string(static_cast<int>(shape)));
}

inline const std::vector<std::pair<Sample_shape, const char*>>& shape_names()
{
  static const std::vector<std::pair<Sample_shape, const char*>> names = {
      {Sample_shape::sphere, "sphere"}, {Sample_shape::ellipsoid, "ellipsoid"},
      {Sample_shape::torus, "torus"},   {Sample_shape::c_shape, "c_shape"},
      {Sample_shape::table, "table"},   {Sample_shape::snowman, "snowman"},
      {Sample_shape::dumbbell, "dumbbell"}, {Sample_shape::cup, "cup"}};
  return names;
}

} // namespace sample_shapes
} // namespace internal
/// \endcond

/*!
  \ingroup PkgLCCHSegmentationUtilities
  Samples `number_of_points` points uniformly by area on the surface of the solid `shape`
  (see `Sample_shape` for the dimensions and the parts), with the exact outward unit normal
  and the ground-truth part of each point.

  A solid made of several primitives is their union: each primitive's surface is sampled in
  proportion to its area, a sample lying inside another primitive is rejected, and sampling
  goes on until exactly `number_of_points` points are kept. The result depends only on
  `shape`, `number_of_points`, `seed` and `noise`: the random numbers are the raw outputs of
  `std::mt19937`, converted by this function (not by the implementation-defined standard
  distributions), and the noise-free positions and normals use only the four operations and
  `std::sqrt` (no trigonometry), so that a seed gives the same cloud on every IEEE-754
  platform; the noise adds one `std::log` per point (polar Box-Muller). The noise has its own
  random stream: the same seed with and without noise gives the same surface points, normals
  and labels, displaced or not.

  \tparam Kernel a model of `Kernel`; computations are done in `double` and converted to
          `Kernel::Point_3` and `Kernel::Vector_3`

  \param shape the solid to sample
  \param number_of_points the exact number of points of the result (0 gives an empty cloud
         whose `number_of_parts` is still set)
  \param seed the seed of the random numbers
  \param noise the standard deviation of a Gaussian displacement of each point along its normal,
         as a fraction of the diagonal of the shape's exact bounding box; the normals stay
         those of the undisplaced points

  \return the cloud, its `labels` in `0 .. number_of_parts - 1`

  \throws std::invalid_argument if `noise` is negative or not finite, or if `shape` is not one
          of the enumerators of `Sample_shape`
*/
template <typename Kernel = CGAL::Exact_predicates_inexact_constructions_kernel>
Labeled_point_cloud<Kernel> generate_sample_shape(Sample_shape shape, std::size_t number_of_points,
                                                  unsigned int seed = 1, double noise = 0.)
{
  namespace ss = internal::sample_shapes;
  if(!(std::isfinite(noise) && noise >= 0.))
    throw std::invalid_argument("generate_sample_shape(): noise must be finite and non-negative, got " +
                                std::to_string(noise));
  const ss::Shape_model model = ss::shape_model(shape);

  std::vector<double> cumulative_area;
  double total_area = 0.;
  for(const ss::Surface_patch& patch : model.patches)
    cumulative_area.push_back(total_area += patch.proposal_area);

  const ss::Vec diagonal = model.bbox_max - model.bbox_min;
  const double sigma = noise * std::sqrt(ss::dot(diagonal, diagonal));

  ss::Random_source random(static_cast<std::uint32_t>(seed));
  ss::Random_source noise_random(static_cast<std::uint32_t>(seed) ^ 0x9e3779b9u);

  Labeled_point_cloud<Kernel> cloud;
  cloud.number_of_parts = model.number_of_parts;
  cloud.points.reserve(number_of_points);
  cloud.normals.reserve(number_of_points);
  cloud.labels.reserve(number_of_points);
  while(cloud.points.size() < number_of_points)
  {
    const double t = random.uniform() * total_area;
    const std::size_t p = std::min<std::size_t>(
        std::upper_bound(cumulative_area.begin(), cumulative_area.end(), t) - cumulative_area.begin(),
        model.patches.size() - 1);
    const ss::Surface_patch& patch = model.patches[p];
    ss::Surface_sample s;
    if(!patch.sample(random, s))
      continue;
    bool hidden = false;
    for(std::size_t j = 0; j < model.solid_interiors.size() && !hidden; ++j)
      hidden = j != patch.solid && model.solid_interiors[j](s.point);
    if(hidden)
      continue;
    const ss::Vec point = sigma > 0. ? s.point + (sigma * noise_random.gaussian()) * s.normal : s.point;
    cloud.points.emplace_back(point[0], point[1], point[2]);
    cloud.normals.emplace_back(s.normal[0], s.normal[1], s.normal[2]);
    cloud.labels.push_back(patch.label);
  }
  return cloud;
}

/*!
  \ingroup PkgLCCHSegmentationUtilities
  The name of `shape`: the enumerator's name, e.g. `"table"` or `"c_shape"`.

  \throws std::invalid_argument if `shape` is not one of the enumerators of `Sample_shape`
*/
inline std::string to_string(Sample_shape shape)
{
  return internal::enum_to_name(internal::sample_shapes::shape_names(), shape, "Sample_shape");
}

/*!
  \ingroup PkgLCCHSegmentationUtilities
  The shape named `name`, the inverse of `to_string()`.

  \throws std::invalid_argument if `name` names no shape; the message quotes `name` and lists
          the valid names
*/
inline Sample_shape sample_shape_from_string(const std::string& name)
{
  return internal::enum_from_name(internal::sample_shapes::shape_names(), name, "sample shape");
}

/*!
  \ingroup PkgLCCHSegmentationUtilities
  All shapes, in the order of the enumerators of `Sample_shape`.
*/
inline std::vector<Sample_shape> all_sample_shapes()
{
  std::vector<Sample_shape> shapes;
  for(const auto& entry : internal::sample_shapes::shape_names())
    shapes.push_back(entry.first);
  return shapes;
}

} // namespace LCCH_segmentation
} // namespace CGAL

#endif // CGAL_LCCH_SEGMENTATION_SAMPLE_SHAPES_H
