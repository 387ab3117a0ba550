// This file is part of the LCCH_segmentation package.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Deterministic point clouds sampled on analytic solids, or scanned from viewpoints, with the
// ground-truth part of every point: the test data of every stage of the segmentation.

#ifndef CGAL_LCCH_SEGMENTATION_SAMPLE_SHAPES_H
#define CGAL_LCCH_SEGMENTATION_SAMPLE_SHAPES_H

#include <CGAL/LCCH_segmentation/internal/enum_names.h>
#include <CGAL/LCCH_segmentation/parameters.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <sstream>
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
  `generate_sample_shape()` and `scan_sample_shape()`. The three vectors have the same size;
  entry `i` of each describes point `i`.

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
inline Vec cross(const Vec& a, const Vec& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline Vec normalized(const Vec& a) { return (1. / std::sqrt(dot(a, a))) * a; }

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

// A point where a ray origin + t direction (direction of unit length) crosses a patch.
struct Ray_hit
{
  double t;
  Vec point;
  Vec normal; // the patch's outward unit normal there
};

using Ray_intersection = std::function<void(const Vec& origin, const Vec& direction, std::vector<Ray_hit>&)>;

// A surface patch of one solid. `sample` draws a point uniformly from a proposal measure of
// total mass `proposal_area`, then keeps it with a probability that makes the kept points
// uniform by area on the patch with density 1 / proposal_area; it returns false when it drops
// the draw (a rejection, or a portion of the surface that is cut away). Choosing patches in
// proportion to `proposal_area` thus samples the union of all patches uniformly by area.
// `intersect` appends every crossing at t > 0 of a ray with the same portion of the surface
// (exactly: a quadric or a plane in closed form, a torus as the roots of its quartic).
struct Surface_patch
{
  double proposal_area;
  int label;
  std::size_t solid;
  std::function<bool(Random_source&, Surface_sample&)> sample;
  Ray_intersection intersect;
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
  Vec local(const Vec& p) const { return local_direction(p - origin); }
  Vec local_direction(const Vec& d) const { return {dot(d, u), dot(d, v), dot(d, w)}; }
};

inline Frame frame_z(const Vec& origin) { return {origin, {1., 0., 0.}, {0., 1., 0.}, {0., 0., 1.}}; }
inline Frame frame_x(const Vec& origin) { return {origin, {0., 1., 0.}, {0., 0., 1.}, {1., 0., 0.}}; }

// The real roots of a t^2 + 2 b t + c, increasing (none when a = 0: the rays that need the
// degenerate case, along a cylinder's axis, cross the caps instead). The product form avoids
// the cancellation of the textbook formula.
inline std::vector<double> quadratic_roots(double a, double b, double c)
{
  const double discriminant = b * b - a * c;
  if(!(a != 0.) || discriminant < 0.)
    return {};
  const double q = -(b + (b < 0. ? -1. : 1.) * std::sqrt(discriminant));
  if(q == 0.)
    return {0.};
  const double t0 = q / a, t1 = c / q;
  return t0 < t1 ? std::vector<double>{t0, t1} : std::vector<double>{t1, t0};
}

template <std::size_t N>
double evaluate_polynomial(const std::array<double, N>& c, double x) // c[0] + c[1] x + ...
{
  double value = 0.;
  for(std::size_t i = N; i-- > 0;)
    value = value * x + c[i];
  return value;
}

// The roots in [lo, hi] of the polynomial of degree N - 1 with coefficients c (c[0] first),
// increasing, each where the polynomial changes sign: between consecutive roots of the
// derivative it is monotone, so each such interval holds at most one root, found by bisection
// to the last bit. Roots of even multiplicity (a ray tangent to a surface) are not reported.
// Only the four operations are used, so the roots are the same on every IEEE-754 platform.
template <std::size_t N>
std::vector<double> polynomial_roots(const std::array<double, N>& c, double lo, double hi)
{
  static_assert(N >= 2, "a polynomial of degree at least 1");
  std::vector<double> roots;
  if constexpr(N == 2)
  {
    if(c[1] != 0.)
    {
      const double x = -c[0] / c[1];
      if(x >= lo && x <= hi)
        roots.push_back(x);
    }
  }
  else
  {
    std::array<double, N - 1> derivative;
    for(std::size_t i = 1; i < N; ++i)
      derivative[i - 1] = double(i) * c[i];
    std::vector<double> ends = {lo};
    for(const double x : polynomial_roots(derivative, lo, hi))
      if(x > ends.back())
        ends.push_back(x);
    if(hi > ends.back())
      ends.push_back(hi);
    for(std::size_t k = 0; k + 1 < ends.size(); ++k)
    {
      double a = ends[k], b = ends[k + 1];
      double fa = evaluate_polynomial(c, a);
      const double fb = evaluate_polynomial(c, b);
      if(fa == 0. || fb == 0.)
      {
        const double x = fa == 0. ? a : b;
        if(roots.empty() || roots.back() != x)
          roots.push_back(x);
        if(fa == 0. && fb == 0.)
          roots.push_back(b);
        continue;
      }
      if((fa < 0.) == (fb < 0.))
        continue;
      for(int iteration = 0; iteration < 200; ++iteration) // about 60 for an interval of unit size
      {
        const double m = a + 0.5 * (b - a);
        if(!(m > a && m < b))
          break;
        const double fm = evaluate_polynomial(c, m);
        if(fm == 0.)
        {
          a = b = m;
          break;
        }
        if((fm < 0.) == (fa < 0.))
        {
          a = m;
          fa = fm;
        }
        else
          b = m;
      }
      roots.push_back(a);
    }
  }
  return roots;
}

// The crossings of the ray o + t d (d of unit length) with the sphere.
inline void intersect_sphere(const Vec& center, double radius, const Vec& o, const Vec& d,
                             std::vector<Ray_hit>& hits)
{
  const Vec q = o - center;
  for(const double t : quadratic_roots(1., dot(q, d), dot(q, q) - radius * radius))
    if(t > 0.)
    {
      const Vec p = o + t * d;
      hits.push_back({t, p, normalized(p - center)});
    }
}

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
          },
          [=](const Vec& o, const Vec& d, std::vector<Ray_hit>& hits) {
            intersect_sphere(center, radius, o, d, hits);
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
          },
          [=](const Vec& o, const Vec& d, std::vector<Ray_hit>& hits) {
            const Vec q = f.local(o), e = f.local_direction(d);
            for(const double t : quadratic_roots(e[0] * e[0] + e[1] * e[1], q[0] * e[0] + q[1] * e[1],
                                                 q[0] * q[0] + q[1] * q[1] - r * r))
            {
              const Vec p = q + t * e;
              if(!(t > 0. && p[2] >= w0 && p[2] <= w1))
                continue;
              const double rho = std::sqrt(p[0] * p[0] + p[1] * p[1]) * (outward ? 1. : -1.);
              hits.push_back({t, o + t * d, f.direction(p[0] / rho, p[1] / rho, 0.)});
            }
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
          },
          [=](const Vec& o, const Vec& d, std::vector<Ray_hit>& hits) {
            const Vec q = f.local(o), e = f.local_direction(d);
            if(e[2] == 0.)
              return;
            const double t = (w0 - q[2]) / e[2];
            const Vec p = q + t * e;
            const double rho2 = p[0] * p[0] + p[1] * p[1];
            if(t > 0. && rho2 >= r0 * r0 && rho2 <= r1 * r1)
              hits.push_back({t, f.point(p[0], p[1], w0), f.direction(0., 0., normal_up ? 1. : -1.)});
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
          },
          [=](const Vec& o, const Vec& d, std::vector<Ray_hit>& hits) {
            const Vec q = f.local(o), e = f.local_direction(d);
            // The quartic is solved from where the ray enters the torus' bounding sphere, so
            // that its coefficients are of the torus' size whatever the distance of o.
            const double t_closest = -dot(q, e);
            const Vec m = q + t_closest * e;
            const double outer2 = (R + r) * (R + r);
            if(dot(m, m) >= outer2)
              return;
            const double half_chord = std::sqrt(outer2 - dot(m, m));
            const double start = t_closest - half_chord;
            const Vec s0 = q + start * e;
            // |s0 + x e|^2 = x^2 + 2 b x + c; the torus is (|p|^2 + R^2 - r^2)^2 = 4 R^2 (p_u^2 + p_v^2).
            const double b = dot(s0, e), c = dot(s0, s0) + R * R - r * r, R4 = 4. * R * R;
            const std::array<double, 5> quartic = {c * c - R4 * (s0[0] * s0[0] + s0[1] * s0[1]),
                                                   4. * b * c - 2. * R4 * (s0[0] * e[0] + s0[1] * e[1]),
                                                   4. * b * b + 2. * c - R4 * (e[0] * e[0] + e[1] * e[1]), 4. * b, 1.};
            for(const double x : polynomial_roots(quartic, std::max(0., -start), 2. * half_chord))
            {
              const double t = start + x;
              const Vec p = s0 + x * e;
              const double rho = std::sqrt(p[0] * p[0] + p[1] * p[1]);
              if(!(t > 0. && rho > 0.))
                continue;
              const std::array<double, 2> around_axis = {p[0] / rho, p[1] / rho};
              const Vec point = o + t * d;
              if(keep && !keep(point, around_axis))
                continue;
              const Vec n = {p[0] - R * around_axis[0], p[1] - R * around_axis[1], p[2]};
              const double length = std::sqrt(dot(n, n));
              hits.push_back({t, point, f.direction(n[0] / length, n[1] / length, n[2] / length)});
            }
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
                       },
                       [=](const Vec& o, const Vec& d, std::vector<Ray_hit>& hits) {
                         // In the coordinates divided by the semi-axes the ellipsoid is the unit sphere.
                         const Vec q = {o[0] / axes[0], o[1] / axes[1], o[2] / axes[2]};
                         const Vec e = {d[0] / axes[0], d[1] / axes[1], d[2] / axes[2]};
                         for(const double t : quadratic_roots(dot(e, e), dot(q, e), dot(q, q) - 1.))
                           if(t > 0.)
                           {
                             const Vec p = o + t * d;
                             const Vec gradient = {p[0] / (axes[0] * axes[0]), p[1] / (axes[1] * axes[1]),
                                                   p[2] / (axes[2] * axes[2])};
                             hits.push_back({t, p, normalized(gradient)});
                           }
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
                           },
                           [=](const Vec& o, const Vec& d, std::vector<Ray_hit>& hits) {
                             if(d[axis] == 0.)
                               return;
                             const double t = ((upper ? top_max[axis] : top_min[axis]) - o[axis]) / d[axis];
                             Vec p = o + t * d;
                             p[axis] = upper ? top_max[axis] : top_min[axis];
                             if(!(t > 0. && p[a] >= top_min[a] && p[a] <= top_max[a] && p[b] >= top_min[b] &&
                                  p[b] <= top_max[b]))
                               return;
                             Vec n = {0., 0., 0.};
                             n[axis] = upper ? 1. : -1.;
                             hits.push_back({t, p, n});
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

inline Shape_model shape_model(Sample_shape shape, const char* function = "generate_sample_shape()")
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
  throw std::invalid_argument(std::string(function) + ": unknown Sample_shape value " +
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

// The first point where the ray o + t d enters the solid: the nearest crossing of a patch that
// is not hidden inside another primitive, the same rule as the sampler's.
inline bool first_hit(const Shape_model& model, const Vec& o, const Vec& d, std::vector<Ray_hit>& hits,
                      Ray_hit& hit, int& label)
{
  bool found = false;
  for(const Surface_patch& patch : model.patches)
  {
    hits.clear();
    patch.intersect(o, d, hits);
    for(const Ray_hit& h : hits)
    {
      if(found && !(h.t < hit.t))
        continue;
      bool hidden = false;
      for(std::size_t j = 0; j < model.solid_interiors.size() && !hidden; ++j)
        hidden = j != patch.solid && model.solid_interiors[j](h.point);
      if(hidden)
        continue;
      found = true;
      hit = h;
      label = patch.label;
    }
  }
  return found;
}

inline std::string point_text(const Vec& p)
{
  std::ostringstream text;
  text << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return text.str();
}

struct Scan_point
{
  Vec point, normal;
  int label;
};

// The scan of scan_sample_shape(), in double: validates the input, then one pinhole camera per
// viewpoint.
inline std::vector<Scan_point> scan(Sample_shape shape, const std::vector<Vec>& viewpoints,
                                    std::size_t resolution, double noise, std::uint32_t seed, int& number_of_parts)
{
  const std::string function = "scan_sample_shape(): ";
  const Shape_model model = shape_model(shape, "scan_sample_shape()");
  const std::string name = enum_to_name(shape_names(), shape, "Sample_shape");
  number_of_parts = model.number_of_parts;
  if(viewpoints.empty())
    throw Invalid_input_error(function + "no viewpoint: Scan_options::viewpoints is empty");
  if(resolution == 0)
    throw Invalid_input_error(function +
                              "Scan_options::resolution must be at least 1 (rays per side of the image), got 0");
  if(!(std::isfinite(noise) && noise >= 0.))
  {
    std::ostringstream text;
    text << noise;
    throw Invalid_input_error(function + "Scan_options::noise must be finite and non-negative, got " + text.str());
  }
  const Vec center = 0.5 * (model.bbox_min + model.bbox_max);
  const Vec diagonal = model.bbox_max - model.bbox_min;
  const double radius = 0.5 * std::sqrt(dot(diagonal, diagonal));
  for(std::size_t i = 0; i < viewpoints.size(); ++i)
  {
    const Vec& e = viewpoints[i];
    const std::string which = function + "viewpoint " + std::to_string(i) + " " + point_text(e);
    if(!(std::isfinite(e[0]) && std::isfinite(e[1]) && std::isfinite(e[2])))
      throw Invalid_input_error(which + " is not finite");
    for(const auto& inside : model.solid_interiors)
      if(inside(e))
        throw Invalid_input_error(which + " lies inside the " + name);
    if(!(dot(e - center, e - center) > radius * radius))
    {
      std::ostringstream text;
      text << which << " lies inside the bounding sphere of the " << name << ", center " << point_text(center)
           << ", radius " << radius << ": the scanner must see the whole shape";
      throw Invalid_input_error(text.str());
    }
  }

  const double sigma = noise * 2. * radius;
  Random_source random(seed);
  Random_source noise_random(seed ^ 0x9e3779b9u);
  std::vector<Scan_point> points;
  std::vector<Ray_hit> hits;
  for(const Vec& e : viewpoints)
  {
    // The image plane at distance 1 along the axis toward the center; its square image
    // [-s, s]^2 holds the disc that the bounding sphere's tangent cone cuts in it.
    const Vec to_center = center - e;
    const double distance2 = dot(to_center, to_center);
    const Vec forward = (1. / std::sqrt(distance2)) * to_center;
    const double s = radius / std::sqrt(distance2 - radius * radius);
    // The image's up: z made orthogonal to the view axis, or x when the view is nearly vertical.
    const Vec reference = std::abs(forward[2]) > 0.9 ? Vec{1., 0., 0.} : Vec{0., 0., 1.};
    const Vec right = normalized(cross(forward, reference));
    const Vec up = cross(right, forward);
    const double pixel = 2. * s / double(resolution);
    for(std::size_t row = 0; row < resolution; ++row)
      for(std::size_t column = 0; column < resolution; ++column)
      {
        // One ray through a uniform point of each pixel (stratified jitter).
        const double x = -s + (double(column) + random.uniform()) * pixel;
        const double y = -s + (double(row) + random.uniform()) * pixel;
        const Vec d = normalized(forward + x * right + y * up);
        Ray_hit hit;
        int label = 0;
        if(!first_hit(model, e, d, hits, hit, label))
          continue;
        const Vec point = sigma > 0. ? hit.point + (sigma * noise_random.gaussian()) * d : hit.point;
        points.push_back({point, hit.normal, label});
      }
  }
  return points;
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
  The scanner of `scan_sample_shape()`: where it stands, how many rays it shoots, how noisy its
  depths are.

  \tparam Kernel a model of `Kernel`
*/
template <typename Kernel = CGAL::Exact_predicates_inexact_constructions_kernel>
struct Scan_options
{
  /// The positions of the scanner, at least one. Each must be finite and lie outside the
  /// shape's bounding sphere, the sphere circumscribing the axis-aligned box of the dimensions
  /// given with `Sample_shape` (for the `table`: center (0, 0, 0.4), radius
  /// \f$\sqrt{0.68} \approx 0.82\f$). No default.
  std::vector<typename Kernel::Point_3> viewpoints;

  /// Rays per side of each viewpoint's square image, at least 1: each viewpoint shoots
  /// `resolution`\f$^2\f$ rays, of which those that miss the shape give no point. Default 128.
  std::size_t resolution = 128;

  /// The standard deviation of a Gaussian displacement of each point along its ray, as a
  /// fraction of the diagonal of the shape's exact bounding box (the unit of the `noise` of
  /// `generate_sample_shape()`); finite, non-negative. Default 0: the points lie on the surface.
  double noise = 0.;
};

/*!
  \ingroup PkgLCCHSegmentationUtilities
  Scans the solid `shape` (see `Sample_shape`) from each of `options.viewpoints` with a virtual
  depth camera, with the exact outward unit normal and the ground-truth part of each point: a
  point cloud with occlusions, holes and uneven density, as a scanner sees the solid.

  From each viewpoint \f$e\f$, a pinhole camera looks at the center of the shape's bounding
  sphere; its square image, at distance 1, just holds the disc that the sphere's tangent cone
  cuts in it (half-side \f$\tan\alpha = \rho / \sqrt{D^2 - \rho^2}\f$, with \f$\rho\f$ the
  radius of the sphere and \f$D\f$ the distance of \f$e\f$ to its center), so that the whole
  shape is in view whatever the distance. The image is cut into `resolution` \f$\times\f$
  `resolution` square pixels, and one ray is shot from \f$e\f$ through a uniformly random point
  of each pixel (stratified jitter). Each ray gives the first point where it enters the solid,
  computed exactly on the analytic surfaces (a quadric or a plane in closed form; a torus as
  the first root of its quartic, by bisection to the last bit): the surface hidden behind
  another part, or behind the shape itself, gets no point. That point is moved along the ray by
  a Gaussian of standard deviation `options.noise` times the bounding-box diagonal; its normal
  and label are those of the surface where the ray entered.

  There is no dropping of points: the density falls with the distance and the grazing angle
  because the rays do, as a depth camera's. On the surface, seen from a viewpoint at distance
  \f$r\f$ under the angle \f$\theta\f$ between the ray and the normal, there are
  \f[ \frac{\mathtt{resolution}^2}{4 \tan^2\alpha} \; \frac{\cos\theta}{r^2 \cos^3\varphi} \f]
  points per unit area on average, \f$\varphi\f$ the angle between the ray and the camera's axis
  (the pinhole's factor \f$1/\cos^3\varphi\f$ is at most \f$(1 + \tan^2\alpha)^{3/2}\f$).

  The scans of several viewpoints are concatenated in their order, each in the order of its
  pixels; points where scans overlap are kept from each. The result depends only on `shape`,
  `options` and `seed`, and is the same on every IEEE-754 platform: as for
  `generate_sample_shape()`, the rays and their hits use only the four operations and
  `std::sqrt`, the random numbers are converted from `std::mt19937`'s raw outputs, and the noise
  (one `std::log` per point) has its own random stream, so that the same seed with and without
  noise gives the same points, displaced or not, with the same normals and labels.

  \tparam Kernel a model of `Kernel`; computations are done in `double` and converted to
          `Kernel::Point_3` and `Kernel::Vector_3`

  \param shape the solid to scan
  \param options the viewpoints, the resolution and the noise of the scanner
  \param seed the seed of the random numbers (the jitter of the rays and the noise)

  \return the cloud: `points`, `normals` the exact outward unit normals at the undisplaced
          points (they face the viewpoint that saw the point: \f$n \cdot (e - p) \ge 0\f$, the
          ray entering the solid there), `labels` in `0 .. number_of_parts - 1`. A scan whose
          rays all miss the shape (possible only at a very low `resolution`) gives an empty cloud
          whose `number_of_parts` is still set.

  \throws Invalid_input_error naming the problem if `options.viewpoints` is empty, if a
          viewpoint is not finite, lies inside the solid or inside its bounding sphere, if
          `options.resolution` is 0, or if `options.noise` is negative or not finite
  \throws std::invalid_argument if `shape` is not one of the enumerators of `Sample_shape`
*/
template <typename Kernel>
Labeled_point_cloud<Kernel> scan_sample_shape(Sample_shape shape, const Scan_options<Kernel>& options,
                                              unsigned int seed = 1)
{
  namespace ss = internal::sample_shapes;
  std::vector<ss::Vec> viewpoints;
  for(const typename Kernel::Point_3& e : options.viewpoints)
    viewpoints.push_back({CGAL::to_double(e.x()), CGAL::to_double(e.y()), CGAL::to_double(e.z())});
  Labeled_point_cloud<Kernel> cloud;
  const std::vector<ss::Scan_point> points =
      ss::scan(shape, viewpoints, options.resolution, options.noise, static_cast<std::uint32_t>(seed),
               cloud.number_of_parts);
  cloud.points.reserve(points.size());
  cloud.normals.reserve(points.size());
  cloud.labels.reserve(points.size());
  for(const ss::Scan_point& p : points)
  {
    cloud.points.emplace_back(p.point[0], p.point[1], p.point[2]);
    cloud.normals.emplace_back(p.normal[0], p.normal[1], p.normal[2]);
    cloud.labels.push_back(p.label);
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
