// Tests of CGAL/LCCH_segmentation/sample_shapes.h: the generator of labeled point clouds.
// The geometry below is restated from the documentation of Sample_shape, independently of the
// generator's code, so that these tests are its specification.

#include <CGAL/LCCH_segmentation/sample_shapes.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/centroid.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <fstream>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace LS = CGAL::LCCH_segmentation;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Cloud = LS::Labeled_point_cloud<Kernel>;
using Function = std::function<double(const Point&)>;

const double pi = 3.14159265358979323846;

// Implicit functions: zero on the surface, negative inside, gradient along the outward normal.
// Union = min, intersection = max, difference = max(a, -b).
Function sphere(double cx, double cy, double cz, double r)
{
  return [=](const Point& p) { return std::sqrt(CGAL::squared_distance(p, Point(cx, cy, cz))) - r; };
}

// Cylinder of radius r around the axis parallel to `axis` (0 = x, 2 = z) through (a, b) in the
// two other coordinates, spanning [lo, hi] along the axis.
Function cylinder(int axis, double a, double b, double r, double lo, double hi)
{
  return [=](const Point& p) {
    const double u = p[(axis + 1) % 3] - a, v = p[(axis + 2) % 3] - b, w = p[axis];
    return std::max(std::sqrt(u * u + v * v) - r, std::abs(w - (lo + hi) / 2.) - (hi - lo) / 2.);
  };
}

Function box(const std::array<double, 3>& lo, const std::array<double, 3>& hi)
{
  return [=](const Point& p) {
    double f = -1e300;
    for(int i = 0; i < 3; ++i)
      f = std::max(f, std::abs(p[i] - (lo[i] + hi[i]) / 2.) - (hi[i] - lo[i]) / 2.);
    return f;
  };
}

// The tube of the torus of axis z (major R, minor r), in coordinates (x, y, z) = `to_local(p)`.
Function torus(double R, double r, std::function<std::array<double, 3>(const Point&)> to_local)
{
  return [=](const Point& p) {
    const std::array<double, 3> q = to_local(p);
    const double rho = std::sqrt(q[0] * q[0] + q[1] * q[1]) - R;
    return std::sqrt(rho * rho + q[2] * q[2]) - r;
  };
}

std::array<double, 3> identity(const Point& p) { return {p.x(), p.y(), p.z()}; }

// The cup's handle: torus in the plane y = 0 centered at (0.4, 0, 0.5), so local z is world y.
std::array<double, 3> handle_local(const Point& p) { return {p.x() - 0.4, p.z() - 0.5, p.y()}; }

// One implicit function per part; the solid is their union.
std::vector<Function> parts_of(LS::Sample_shape shape)
{
  switch(shape)
  {
  case LS::Sample_shape::sphere: return {sphere(0, 0, 0, 1)};
  case LS::Sample_shape::ellipsoid:
    return {[](const Point& p) {
      return std::sqrt(CGAL::square(p.x()) + CGAL::square(p.y() / 0.6) + CGAL::square(p.z() / 0.4)) - 1.;
    }};
  case LS::Sample_shape::torus: return {torus(1., 0.35, identity)};
  case LS::Sample_shape::c_shape:
  {
    const Function tube = torus(0.7, 0.25, identity);
    return {[tube](const Point& p) {
      // The opening: the wedge x > |y|, bounded by the half-planes y = x and y = -x with x >= 0.
      const double wedge = std::max(p.y() - p.x(), -p.x() - p.y()) / std::sqrt(2.);
      return std::max(tube(p), -wedge);
    }};
  }
  case LS::Sample_shape::table:
    return {box({-0.6, -0.4, 0.7}, {0.6, 0.4, 0.8}), cylinder(2, -0.5, -0.3, 0.05, 0., 0.75),
            cylinder(2, 0.5, -0.3, 0.05, 0., 0.75), cylinder(2, -0.5, 0.3, 0.05, 0., 0.75),
            cylinder(2, 0.5, 0.3, 0.05, 0., 0.75)};
  case LS::Sample_shape::snowman:
    return {sphere(0, 0, 0, 0.5), sphere(0, 0, 0.7, 0.35), sphere(0, 0, 1.15, 0.25)};
  case LS::Sample_shape::dumbbell:
    return {sphere(-0.7, 0, 0, 0.35), cylinder(0, 0., 0., 0.12, -0.7, 0.7), sphere(0.7, 0, 0, 0.35)};
  case LS::Sample_shape::cup:
  {
    const Function outer = cylinder(2, 0., 0., 0.4, 0., 1.);
    const Function tube = torus(0.25, 0.05, handle_local);
    return {[outer](const Point& p) {
              const double hollow = std::max(std::sqrt(p.x() * p.x() + p.y() * p.y()) - 0.32, 0.08 - p.z());
              return std::max(outer(p), -hollow);
            },
            [tube](const Point& p) { return std::max(tube(p), 0.36 - p.x()); }};
  }
  }
  return {};
}

double union_value(const std::vector<Function>& parts, const Point& p)
{
  double f = 1e300;
  for(const Function& part : parts)
    f = std::min(f, part(p));
  return f;
}

Vector numerical_gradient(const std::vector<Function>& parts, const Point& p)
{
  const double h = 1e-7;
  std::array<double, 3> g;
  for(int i = 0; i < 3; ++i)
  {
    std::array<double, 3> a = {p.x(), p.y(), p.z()}, b = a;
    a[i] += h;
    b[i] -= h;
    g[i] = (union_value(parts, Point(a[0], a[1], a[2])) - union_value(parts, Point(b[0], b[1], b[2]))) / (2. * h);
  }
  return Vector(g[0], g[1], g[2]);
}

// The part whose surface p lies on.
int part_at(const std::vector<Function>& parts, const Point& p)
{
  int best = 0;
  for(int k = 1; k < int(parts.size()); ++k)
    if(std::abs(parts[k](p)) < std::abs(parts[best](p)))
      best = k;
  return best;
}

// How far a cloud is from its exact surface: the largest distance off it, the largest error of
// a normal's length and angle, and the points with another part's label.
struct Surface_errors
{
  double distance = 0., length = 0., angle = 0.;
  std::size_t wrong_labels = 0;
};

Surface_errors surface_errors(const std::vector<Function>& parts, const Cloud& cloud)
{
  Surface_errors worst;
  for(std::size_t i = 0; i < cloud.points.size(); ++i)
  {
    const Point& p = cloud.points[i];
    const Vector& n = cloud.normals[i];
    worst.distance = std::max(worst.distance, std::abs(union_value(parts, p)));
    worst.length = std::max(worst.length, std::abs(std::sqrt(n.squared_length()) - 1.));
    const Vector g = numerical_gradient(parts, p);
    const double cosine = (g * n) / std::sqrt(g.squared_length());
    worst.angle = std::max(worst.angle, std::acos(std::min(1., cosine)));
    worst.wrong_labels += cloud.labels[i] != part_at(parts, p);
  }
  return worst;
}

std::vector<int> part_counts(const Cloud& cloud)
{
  std::vector<int> counts(cloud.number_of_parts, 0);
  for(int label : cloud.labels)
    ++counts[label];
  return counts;
}

// A count of n draws that falls in a region of probability p: within 5 binomial standard
// deviations, plus `slack` (the error of the expected share).
void check_share(std::size_t count, std::size_t n, double p, double slack = 0.)
{
  const double sd = std::sqrt(p * (1. - p) / double(n));
  INFO("share " << double(count) / double(n) << ", expected " << p);
  CHECK(std::abs(double(count) / double(n) - p) <= 5. * sd + slack);
}

double cap_area(double r1, double r2, double d) // area of sphere 1 inside sphere 2
{
  const double a = (d * d + r1 * r1 - r2 * r2) / (2. * d);
  return 2. * pi * r1 * (r1 - a);
}

// Area shares of the parts, from the documented dimensions.
std::vector<double> expected_part_shares(LS::Sample_shape shape)
{
  switch(shape)
  {
  case LS::Sample_shape::table:
  {
    const double r = 0.05;
    const double top = 2. * (1.2 * 0.8 + 1.2 * 0.1 + 0.8 * 0.1) - 4. * pi * r * r;
    const double leg = 2. * pi * r * 0.7 + pi * r * r;
    const double total = top + 4. * leg;
    return {top / total, leg / total, leg / total, leg / total, leg / total};
  }
  case LS::Sample_shape::snowman:
  {
    const double b = 4. * pi * 0.25 - cap_area(0.5, 0.35, 0.7);
    const double m = 4. * pi * 0.35 * 0.35 - cap_area(0.35, 0.5, 0.7) - cap_area(0.35, 0.25, 0.45);
    const double h = 4. * pi * 0.25 * 0.25 - cap_area(0.25, 0.35, 0.45);
    const double total = b + m + h;
    return {b / total, m / total, h / total};
  }
  case LS::Sample_shape::dumbbell:
  {
    const double rs = 0.35, rb = 0.12, e = std::sqrt(rs * rs - rb * rb);
    const double ball = 4. * pi * rs * rs - 2. * pi * rs * (rs - e);
    const double bar = 2. * pi * rb * 2. * (0.7 - e);
    const double total = 2. * ball + bar;
    return {ball / total, bar / total, ball / total};
  }
  case LS::Sample_shape::cup:
  {
    // Midpoint quadrature: the visible handle (torus area element r (R + r cos v)) and its
    // footprint on the outer wall (area element 0.4 dtheta dz).
    const int n = 1500;
    const std::vector<Function> parts = parts_of(shape);
    double handle = 0., footprint = 0.;
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < n; ++j)
      {
        const double u = 2. * pi * (i + 0.5) / n, v = 2. * pi * (j + 0.5) / n;
        const double rho = 0.25 + 0.05 * std::cos(v);
        const Point p(0.4 + rho * std::cos(u), 0.05 * std::sin(v), 0.5 + rho * std::sin(u));
        if(p.x() > 0.36 && parts[0](p) > 0.)
          handle += 0.05 * rho * (2. * pi / n) * (2. * pi / n);
        const double theta = 2. * pi * (i + 0.5) / n, z = (j + 0.5) / n;
        const Point q(0.4 * std::cos(theta), 0.4 * std::sin(theta), z);
        if(parts[1](q) < 0.)
          footprint += 0.4 * (2. * pi / n) * (1. / n);
      }
    const double body = 2. * pi * 0.4 * 1. + 2. * pi * 0.32 * 0.92 + pi * 0.16 + pi * 0.1024 +
                        pi * (0.16 - 0.1024) - footprint;
    return {body / (body + handle), handle / (body + handle)};
  }
  default: return {1.};
  }
}

} // namespace

TEST_CASE("sample shapes: names round-trip and bad names are reported", "[sample_shapes]")
{
  const std::vector<LS::Sample_shape> shapes = LS::all_sample_shapes();
  REQUIRE(shapes.size() == 8);
  std::set<std::string> names;
  for(LS::Sample_shape shape : shapes)
  {
    names.insert(LS::to_string(shape));
    CHECK(LS::sample_shape_from_string(LS::to_string(shape)) == shape);
  }
  CHECK(names == std::set<std::string>{"sphere", "ellipsoid", "torus", "c_shape", "table", "snowman",
                                       "dumbbell", "cup"});
  CHECK(LS::to_string(LS::Sample_shape::table) == "table");
  CHECK(LS::to_string(LS::Sample_shape::c_shape) == "c_shape");

  try
  {
    LS::sample_shape_from_string("teapot");
    FAIL("no exception for an unknown name");
  }
  catch(const std::invalid_argument& e)
  {
    const std::string message = e.what();
    CHECK(message.find("teapot") != std::string::npos);
    for(const std::string& name : names)
      CHECK(message.find(name) != std::string::npos);
  }
  CHECK_THROWS_AS(LS::sample_shape_from_string("Table"), std::invalid_argument);
  CHECK_THROWS_AS(LS::sample_shape_from_string(""), std::invalid_argument);
}

TEST_CASE("sample shapes: bad arguments throw", "[sample_shapes]")
{
  CHECK_THROWS_AS(LS::generate_sample_shape(LS::Sample_shape::sphere, 10, 1, -0.01), std::invalid_argument);
  CHECK_THROWS_AS(LS::generate_sample_shape(LS::Sample_shape::sphere, 10, 1, std::nan("")), std::invalid_argument);
  CHECK_THROWS_AS(LS::generate_sample_shape(static_cast<LS::Sample_shape>(99), 10), std::invalid_argument);
  CHECK_THROWS_AS(LS::to_string(static_cast<LS::Sample_shape>(99)), std::invalid_argument);
}

TEST_CASE("sample shapes: exact point count", "[sample_shapes]")
{
  for(LS::Sample_shape shape : LS::all_sample_shapes())
    for(std::size_t n : {0, 1, 7, 1000})
    {
      INFO(LS::to_string(shape) << ", " << n << " points");
      const Cloud cloud = LS::generate_sample_shape(shape, n);
      CHECK(cloud.points.size() == n);
      CHECK(cloud.normals.size() == n);
      CHECK(cloud.labels.size() == n);
      CHECK(cloud.number_of_parts == int(parts_of(shape).size()));
    }
}

TEST_CASE("sample shapes: deterministic in the seed", "[sample_shapes]")
{
  for(LS::Sample_shape shape : LS::all_sample_shapes())
  {
    INFO(LS::to_string(shape));
    const Cloud a = LS::generate_sample_shape(shape, 2000, 7, 0.01);
    const Cloud b = LS::generate_sample_shape(shape, 2000, 7, 0.01);
    const Cloud c = LS::generate_sample_shape(shape, 2000, 8, 0.01);
    CHECK(a.points == b.points);
    CHECK(a.normals == b.normals);
    CHECK(a.labels == b.labels);
    std::size_t same = 0;
    for(std::size_t i = 0; i < a.points.size(); ++i)
      same += a.points[i] == c.points[i];
    CHECK(same == 0);
  }
  // The default seed is 1 and the kernel does not change the values.
  const Cloud d = LS::generate_sample_shape(LS::Sample_shape::cup, 500);
  const Cloud e = LS::generate_sample_shape(LS::Sample_shape::cup, 500, 1, 0.);
  CHECK(d.points == e.points);
  const auto f = LS::generate_sample_shape<CGAL::Simple_cartesian<double>>(LS::Sample_shape::cup, 500);
  for(std::size_t i = 0; i < d.points.size(); ++i)
    for(int j = 0; j < 3; ++j)
      REQUIRE(d.points[i][j] == f.points[i][j]);
}

TEST_CASE("sample shapes: points on the surface, exact outward unit normals, true labels", "[sample_shapes]")
{
  for(LS::Sample_shape shape : LS::all_sample_shapes())
  {
    INFO(LS::to_string(shape));
    const std::vector<Function> parts = parts_of(shape);
    const Cloud cloud = LS::generate_sample_shape(shape, 20000, 3);
    const Surface_errors worst = surface_errors(parts, cloud);
    CHECK(worst.distance < 1e-12);
    CHECK(worst.length < 1e-14);
    CHECK(worst.angle < 1e-5);
    CHECK(worst.wrong_labels == 0);
  }
}

TEST_CASE("sample shapes: every part gets its area share", "[sample_shapes]")
{
  for(LS::Sample_shape shape : LS::all_sample_shapes())
  {
    INFO(LS::to_string(shape));
    const std::size_t n = 20000;
    const Cloud cloud = LS::generate_sample_shape(shape, n, 5);
    const std::vector<double> shares = expected_part_shares(shape);
    REQUIRE(int(shares.size()) == cloud.number_of_parts);
    const std::vector<int> counts = part_counts(cloud);
    for(int k = 0; k < cloud.number_of_parts; ++k)
    {
      INFO("part " << k);
      CHECK(counts[k] > 0);
      check_share(counts[k], n, shares[k], 0.002);
    }
  }
}

TEST_CASE("sample shapes: uniform by area", "[sample_shapes]")
{
  const std::size_t n = 20000;
  SECTION("sphere: slabs of equal height have equal areas")
  {
    const Cloud cloud = LS::generate_sample_shape(LS::Sample_shape::sphere, n, 11);
    std::vector<std::size_t> slabs(10, 0);
    std::size_t cap = 0;
    for(const Point& p : cloud.points)
    {
      ++slabs[std::min(9, int((p.z() + 1.) * 5.))];
      cap += p.z() > 0.5;
    }
    check_share(cap, n, 0.25);
    for(std::size_t count : slabs)
      check_share(count, n, 0.1);
  }
  SECTION("torus: the outer half holds more than half the area")
  {
    const Cloud cloud = LS::generate_sample_shape(LS::Sample_shape::torus, n, 11);
    std::size_t outer = 0;
    for(const Point& p : cloud.points)
      outer += p.x() * p.x() + p.y() * p.y() > 1.;
    check_share(outer, n, 0.5 + 0.35 / (pi * 1.));
  }
  SECTION("ellipsoid: the caps |x| > 0.5")
  {
    // Midpoint quadrature of the area element of (sin t cos f, 0.6 sin t sin f, 0.4 cos t).
    const int m = 1000;
    double total = 0., caps = 0.;
    for(int i = 0; i < m; ++i)
      for(int j = 0; j < 2 * m; ++j)
      {
        const double t = pi * (i + 0.5) / m, f = 2. * pi * (j + 0.5) / (2 * m);
        const Vector dt(std::cos(t) * std::cos(f), 0.6 * std::cos(t) * std::sin(f), -0.4 * std::sin(t));
        const Vector df(-std::sin(t) * std::sin(f), 0.6 * std::sin(t) * std::cos(f), 0.);
        const double dA = std::sqrt(CGAL::cross_product(dt, df).squared_length());
        total += dA;
        caps += std::abs(std::sin(t) * std::cos(f)) > 0.5 ? dA : 0.;
      }
    const Cloud cloud = LS::generate_sample_shape(LS::Sample_shape::ellipsoid, n, 11);
    std::size_t count = 0;
    for(const Point& p : cloud.points)
      count += std::abs(p.x()) > 0.5;
    check_share(count, n, caps / total, 0.002);
  }
  SECTION("c_shape: the end discs get their area share")
  {
    const Cloud cloud = LS::generate_sample_shape(LS::Sample_shape::c_shape, n, 11);
    std::size_t caps = 0;
    for(const Point& p : cloud.points)
      caps += std::abs(p.y() - p.x()) < 1e-12 || std::abs(p.y() + p.x()) < 1e-12;
    const double disc = pi * 0.25 * 0.25, tube = 0.75 * 4. * pi * pi * 0.7 * 0.25;
    check_share(caps, n, 2. * disc / (2. * disc + tube));
  }
}

TEST_CASE("sample shapes: the centroid of the torus and of the C lies outside the solid", "[sample_shapes]")
{
  for(LS::Sample_shape shape : {LS::Sample_shape::torus, LS::Sample_shape::c_shape})
  {
    const Cloud cloud = LS::generate_sample_shape(shape, 5000);
    const Point centroid = CGAL::centroid(cloud.points.begin(), cloud.points.end());
    CHECK(union_value(parts_of(shape), centroid) > 0.1);
  }
}

TEST_CASE("sample shapes: noise moves points along the exact normals", "[sample_shapes]")
{
  const double noise = 0.005, diagonal = std::sqrt(1.2 * 1.2 + 0.8 * 0.8 + 0.8 * 0.8);
  const Cloud clean = LS::generate_sample_shape(LS::Sample_shape::table, 20000, 2);
  const Cloud noisy = LS::generate_sample_shape(LS::Sample_shape::table, 20000, 2, noise);
  CHECK(clean.normals == noisy.normals);
  CHECK(clean.labels == noisy.labels);
  double sum = 0., sum2 = 0., worst_tangential = 0.;
  for(std::size_t i = 0; i < clean.points.size(); ++i)
  {
    const Vector d = noisy.points[i] - clean.points[i];
    const double along = d * clean.normals[i];
    sum += along;
    sum2 += along * along;
    worst_tangential = std::max(worst_tangential, std::sqrt((d - along * clean.normals[i]).squared_length()));
  }
  const double count = double(clean.points.size());
  const double sigma = noise * diagonal;
  CHECK(std::abs(sum / count) < 5. * sigma / std::sqrt(count));
  CHECK(std::sqrt(sum2 / count) == Approx(sigma).epsilon(0.03));
  CHECK(worst_tangential < 1e-12);
}

namespace {

// The PLY file at `path` (points, normals, int label) holds `cloud`.
void check_file_holds(const std::string& path, const Cloud& cloud)
{
  INFO(path);
  CGAL::Point_set_3<Point> file;
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in);
  REQUIRE(CGAL::IO::read_PLY(in, file));
  REQUIRE(file.has_normal_map());
  auto [label, has_label] = file.property_map<int>("label");
  REQUIRE(has_label);
  REQUIRE(file.size() == cloud.points.size());
  double worst = 0.;
  std::size_t wrong_labels = 0;
  std::size_t i = 0;
  for(auto it = file.begin(); it != file.end(); ++it, ++i)
  {
    worst = std::max(worst, std::sqrt(CGAL::squared_distance(file.point(*it), cloud.points[i])));
    worst = std::max(worst, std::sqrt((file.normal(*it) - cloud.normals[i]).squared_length()));
    wrong_labels += label[*it] != cloud.labels[i];
  }
  // Not bitwise: a platform whose sqrt rounding differed would still agree to ~1e-16, while
  // a change in the stream of random numbers moves points by the size of the shape.
  CHECK(worst < 1e-9);
  CHECK(wrong_labels == 0);
}

} // namespace

TEST_CASE("sample shapes: the shipped data files are the generator's output", "[sample_shapes]")
{
  for(LS::Sample_shape shape : {LS::Sample_shape::table, LS::Sample_shape::snowman})
    check_file_holds(std::string(LCCH_SOURCE_DIR) + "/data/" + LS::to_string(shape) + ".ply",
                     LS::generate_sample_shape(shape, 20000, 1));
}

// ---- Scans: scan_sample_shape() -------------------------------------------------------------

namespace {

using Scan_options = LS::Scan_options<Kernel>;

Scan_options scan_options(std::vector<Point> viewpoints, std::size_t resolution, double noise = 0.)
{
  Scan_options options;
  options.viewpoints = std::move(viewpoints);
  options.resolution = resolution;
  options.noise = noise;
  return options;
}

// The sphere circumscribing the axis-aligned bounding box of each shape's documented dimensions.
std::pair<Point, double> bounding_sphere(LS::Sample_shape shape)
{
  std::array<double, 3> lo{}, hi{};
  switch(shape)
  {
  case LS::Sample_shape::sphere: lo = {-1, -1, -1}; hi = {1, 1, 1}; break;
  case LS::Sample_shape::ellipsoid: lo = {-1, -0.6, -0.4}; hi = {1, 0.6, 0.4}; break;
  case LS::Sample_shape::torus: lo = {-1.35, -1.35, -0.35}; hi = {1.35, 1.35, 0.35}; break;
  case LS::Sample_shape::c_shape: lo = {-0.95, -0.95, -0.25}; hi = {0.95 * std::sqrt(0.5), 0.95, 0.25}; break;
  case LS::Sample_shape::table: lo = {-0.6, -0.4, 0.}; hi = {0.6, 0.4, 0.8}; break;
  case LS::Sample_shape::snowman: lo = {-0.5, -0.5, -0.5}; hi = {0.5, 0.5, 1.4}; break;
  case LS::Sample_shape::dumbbell: lo = {-1.05, -0.35, -0.35}; hi = {1.05, 0.35, 0.35}; break;
  case LS::Sample_shape::cup: lo = {-0.4, -0.4, 0.}; hi = {0.7, 0.4, 1.}; break;
  }
  const Point a(lo[0], lo[1], lo[2]), b(hi[0], hi[1], hi[2]);
  return {CGAL::midpoint(a, b), std::sqrt(CGAL::squared_distance(a, b)) / 2.};
}

// The documented density of a scan from e: points per unit area at p (normal n) seen along
// the ray e -> p, for an image of `resolution` rays per side aimed at the bounding sphere.
double scan_density(LS::Sample_shape shape, const Point& e, std::size_t resolution, const Point& p, const Vector& n)
{
  const auto [center, radius] = bounding_sphere(shape);
  const double D2 = CGAL::squared_distance(e, center);
  const double tan2_alpha = radius * radius / (D2 - radius * radius);
  const Vector ray = p - e, axis = center - e;
  const double r = std::sqrt(ray.squared_length());
  const double cos_theta = std::abs(ray * n) / r;
  const double cos_phi = (ray * axis) / (r * std::sqrt(axis.squared_length()));
  return double(resolution * resolution) / (4. * tan2_alpha) * cos_theta / (r * r * cos_phi * cos_phi * cos_phi);
}

// Whether the segment from e to p (p on the surface) stays outside the solid, up to 1e-6 from
// p: sampled every 0.002, finer than any part's thickness (the legs and the cup's handle are 0.1
// thick, the cup's wall 0.08). A ray grazing a thin part can slip between two samples; that
// only weakens the check.
bool segment_is_free(const std::vector<Function>& parts, const Point& e, const Point& p)
{
  const Vector v = p - e;
  const double length = std::sqrt(v.squared_length());
  const int steps = int(std::ceil(length / 0.002));
  for(int k = 0; k < steps; ++k)
  {
    const double s = double(k) / double(steps);
    if((1. - s) * length < 1e-6)
      break;
    if(union_value(parts, e + s * v) < -1e-12)
      return false;
  }
  return true;
}

// Viewpoints around every shape, outside all bounding spheres (the largest has radius 1.94).
const std::vector<Point>& some_viewpoints()
{
  static const std::vector<Point> viewpoints = {Point(3., -2., 1.5), Point(-2., 2.5, -1.), Point(0.5, 0.3, 4.)};
  return viewpoints;
}

} // namespace

TEST_CASE("sample scans: bad input is reported", "[sample_shapes][scan]")
{
  const auto message_of = [](LS::Sample_shape shape, const Scan_options& options) -> std::string {
    try
    {
      LS::scan_sample_shape(shape, options);
    }
    catch(const LS::Invalid_input_error& e)
    {
      return e.what();
    }
    return "no exception";
  };
  const auto contains = [](const std::string& message, const std::string& part) {
    INFO(message);
    CHECK(message.find(part) != std::string::npos);
  };
  const LS::Sample_shape sphere = LS::Sample_shape::sphere;
  const Point far(5., 0., 0.);
  contains(message_of(sphere, scan_options({}, 16)), "no viewpoint");
  contains(message_of(sphere, scan_options({far}, 0)), "resolution must be at least 1");
  contains(message_of(sphere, scan_options({far}, 16, -0.01)), "noise must be finite and non-negative");
  contains(message_of(sphere, scan_options({far}, 16, std::nan(""))), "noise must be finite");
  contains(message_of(sphere, scan_options({far}, 16, HUGE_VAL)), "noise must be finite");
  contains(message_of(sphere, scan_options({Point(std::nan(""), 0., 0.)}, 16)),
           "viewpoint 0 (nan, 0, 0) is not finite");
  contains(message_of(sphere, scan_options({far, Point(0., HUGE_VAL, 0.)}, 16)),
           "viewpoint 1 (0, inf, 0) is not finite");
  contains(message_of(sphere, scan_options({far, Point(0.1, 0.2, 0.3)}, 16)),
           "viewpoint 1 (0.1, 0.2, 0.3) lies inside the sphere");
  contains(message_of(LS::Sample_shape::table, scan_options({Point(0.5, 0.3, 0.4)}, 16)), "lies inside the table");
  // Outside the solid, inside its bounding sphere (radius sqrt(3) for the unit sphere).
  const std::string inside_bounding_sphere = message_of(sphere, scan_options({Point(1.5, 0., 0.)}, 16));
  contains(inside_bounding_sphere, "viewpoint 0 (1.5, 0, 0) lies inside the bounding sphere of the sphere");
  contains(inside_bounding_sphere, "radius 1.73205");
  CHECK_THROWS_AS(LS::scan_sample_shape(static_cast<LS::Sample_shape>(99), scan_options({far}, 16)),
                  std::invalid_argument);
}

TEST_CASE("sample scans: a sphere seen from one viewpoint shows only its near side", "[sample_shapes][scan]")
{
  const Point e(2.5, -1.5, 2.);
  const std::size_t resolution = 128;
  const Cloud cloud = LS::scan_sample_shape(LS::Sample_shape::sphere, scan_options({e}, resolution), 3);
  REQUIRE(cloud.number_of_parts == 1);
  REQUIRE(cloud.normals.size() == cloud.points.size());
  REQUIRE(cloud.labels.size() == cloud.points.size());
  // The part of the unit sphere visible from e is the cap e . p > 1.
  const Vector to_e = e - CGAL::ORIGIN;
  double worst_radius = 0., worst_normal = 0., widest = 0.;
  std::size_t far_side = 0, facing_away = 0;
  for(std::size_t i = 0; i < cloud.points.size(); ++i)
  {
    const Vector p = cloud.points[i] - CGAL::ORIGIN;
    worst_radius = std::max(worst_radius, std::abs(std::sqrt(p.squared_length()) - 1.));
    worst_normal = std::max(worst_normal, std::sqrt((cloud.normals[i] - p).squared_length()));
    far_side += (to_e * p) < 1. - 1e-12;
    facing_away += cloud.normals[i] * (e - cloud.points[i]) < 0.;
    // The angle between the ray and the view axis, toward the center.
    const Vector ray = cloud.points[i] - e;
    const double cosine = -(ray * to_e) / std::sqrt(ray.squared_length() * to_e.squared_length());
    widest = std::max(widest, std::acos(std::min(1., cosine)));
  }
  CHECK(worst_radius < 1e-14);
  CHECK(worst_normal < 1e-14);
  CHECK(far_side == 0);
  CHECK(facing_away == 0);
  // The rays that hit are those through the sphere's image, a disc of radius tan(beta),
  // sin(beta) = 1 / |e|, in the square image of half-side tan(alpha), sin(alpha) = sqrt(3) / |e|:
  // the points reach the silhouette, up to two pixels (a pixel spans at most 2 tan(alpha) / 128).
  const double D2 = to_e.squared_length();
  const double beta = std::asin(1. / std::sqrt(D2)), pixel = 2. * std::sqrt(3. / (D2 - 3.)) / double(resolution);
  CHECK(widest <= beta + 1e-12);
  CHECK(widest > beta - 2. * pixel);
  const double expected = double(resolution * resolution) * pi * (1. / (D2 - 1.)) / (4. * 3. / (D2 - 3.));
  INFO("points " << cloud.points.size() << ", expected " << expected);
  CHECK(std::abs(double(cloud.points.size()) - expected) < 5. * std::sqrt(expected));
}

TEST_CASE("sample scans: points on the exact surface, facing their viewpoint, unoccluded, with the part they lie on",
          "[sample_shapes][scan]")
{
  for(LS::Sample_shape shape : LS::all_sample_shapes())
    for(const Point& e : some_viewpoints())
    {
      INFO(LS::to_string(shape) << " from " << e);
      const std::vector<Function> parts = parts_of(shape);
      const Cloud cloud = LS::scan_sample_shape(shape, scan_options({e}, 64), 3);
      REQUIRE(cloud.number_of_parts == int(parts.size()));
      REQUIRE(cloud.points.size() > 300);
      const Surface_errors worst = surface_errors(parts, cloud);
      double worst_facing = 0.;
      std::size_t occluded = 0;
      for(std::size_t i = 0; i < cloud.points.size(); ++i)
      {
        worst_facing = std::min(worst_facing, cloud.normals[i] * (e - cloud.points[i]));
        if(i % 3 == 0)
          occluded += !segment_is_free(parts, e, cloud.points[i]);
      }
      CHECK(worst.distance < 1e-12);
      CHECK(worst.length < 1e-14);
      CHECK(worst.angle < 1e-5);
      CHECK(worst_facing >= 0.);
      CHECK(worst.wrong_labels == 0);
      CHECK(occluded == 0);
    }
}

TEST_CASE("sample scans: every visible point of the surface is scanned", "[sample_shapes][scan]")
{
  // The converse of the test above: points sampled uniformly on the surface, visible from e
  // and not too oblique, have a scanned point within two pixels' footprint.
  const std::size_t resolution = 96;
  for(LS::Sample_shape shape : LS::all_sample_shapes())
  {
    const Point e = some_viewpoints()[0];
    INFO(LS::to_string(shape) << " from " << e);
    const std::vector<Function> parts = parts_of(shape);
    const Cloud scan = LS::scan_sample_shape(shape, scan_options({e}, resolution), 4);
    const Cloud sample = LS::generate_sample_shape(shape, 1500, 4);
    const auto [center, radius] = bounding_sphere(shape);
    const double tan_alpha = radius / std::sqrt(CGAL::squared_distance(e, center) - radius * radius);
    const double pixel = 2. * tan_alpha / double(resolution);
    std::size_t visible = 0, missed = 0;
    for(std::size_t i = 0; i < sample.points.size(); ++i)
    {
      const Point& q = sample.points[i];
      const double r = std::sqrt(CGAL::squared_distance(e, q));
      const double cos_theta = sample.normals[i] * (e - q) / r;
      if(cos_theta < 0.3 || !segment_is_free(parts, e, q))
        continue;
      ++visible;
      const double footprint = 2. * r * pixel / cos_theta;
      double nearest = 1e300;
      for(const Point& p : scan.points)
        nearest = std::min(nearest, CGAL::squared_distance(p, q));
      missed += std::sqrt(nearest) > footprint;
    }
    INFO(missed << " of " << visible << " visible samples missed");
    CHECK(visible > 200);
    // A sample next to an occluding contour may lie in a pixel whose ray hit the occluder.
    CHECK(missed <= visible / 100);
  }
}

TEST_CASE("sample scans: the density falls with the distance and the grazing angle", "[sample_shapes][scan]")
{
  // The table's top face (z = 0.8, normal +z) and its front face (x = -0.6, normal -x), seen
  // from above the front: the documented density, integrated over strips, against the counts.
  const LS::Sample_shape table = LS::Sample_shape::table;
  const Point e(-1.5, 0., 1.5);
  const std::size_t resolution = 128;
  const Cloud cloud = LS::scan_sample_shape(table, scan_options({e}, resolution), 5);
  struct Strip
  {
    Vector normal;
    double lo, hi; // the strip's range of its first coordinate: x on the top, z on the front
  };
  const Vector up(0., 0., 1.), front(-1., 0., 0.);
  const std::vector<Strip> strips = {
      {up, -0.6, -0.3}, {up, -0.3, 0.}, {up, 0., 0.3}, {up, 0.3, 0.6}, {front, 0.7, 0.8}};
  std::vector<double> counts, expected;
  for(const Strip& strip : strips)
  {
    const bool on_top = strip.normal == up;
    std::size_t count = 0;
    for(std::size_t i = 0; i < cloud.points.size(); ++i)
    {
      const Point& p = cloud.points[i];
      const double c = on_top ? p.x() : p.z();
      count += cloud.normals[i] == strip.normal && c >= strip.lo && c < strip.hi;
    }
    // Midpoint quadrature over the strip, y in [-0.4, 0.4].
    const int m = 200;
    double integral = 0.;
    const double dc = (strip.hi - strip.lo) / m, dy = 0.8 / m;
    for(int a = 0; a < m; ++a)
      for(int b = 0; b < m; ++b)
      {
        const double c = strip.lo + (a + 0.5) * dc, y = -0.4 + (b + 0.5) * dy;
        const Point p = on_top ? Point(c, y, 0.8) : Point(-0.6, y, c);
        integral += scan_density(table, e, resolution, p, strip.normal) * dc * dy;
      }
    INFO("strip [" << strip.lo << ", " << strip.hi << ") normal " << strip.normal << ": " << count
                   << " points, expected " << integral);
    CHECK(std::abs(double(count) - integral) < 5. * std::sqrt(integral) + 0.01 * integral);
    counts.push_back(double(count));
    expected.push_back(integral);
  }
  // Along the top, away from the viewpoint, the distance grows and the rays graze more.
  CHECK(counts[0] > 1.3 * counts[1]);
  CHECK(counts[1] > 1.3 * counts[2]);
  CHECK(counts[2] > 1.3 * counts[3]);
}

TEST_CASE("sample scans: noise moves points along their rays", "[sample_shapes][scan]")
{
  const LS::Sample_shape snowman = LS::Sample_shape::snowman;
  const Point e(2., -2.5, 1.8);
  const double noise = 0.01, diagonal = std::sqrt(1. + 1. + 1.9 * 1.9);
  const Cloud clean = LS::scan_sample_shape(snowman, scan_options({e}, 128), 2);
  const Cloud noisy = LS::scan_sample_shape(snowman, scan_options({e}, 128, noise), 2);
  REQUIRE(clean.points.size() == noisy.points.size());
  CHECK(clean.normals == noisy.normals);
  CHECK(clean.labels == noisy.labels);
  double sum = 0., sum2 = 0., worst_across = 0.;
  for(std::size_t i = 0; i < clean.points.size(); ++i)
  {
    Vector ray = clean.points[i] - e;
    ray = ray / std::sqrt(ray.squared_length());
    const Vector d = noisy.points[i] - clean.points[i];
    const double along = d * ray;
    sum += along;
    sum2 += along * along;
    worst_across = std::max(worst_across, std::sqrt((d - along * ray).squared_length()));
  }
  const double count = double(clean.points.size());
  const double sigma = noise * diagonal;
  INFO(count << " points, mean " << sum / count << ", rms " << std::sqrt(sum2 / count) << ", sigma " << sigma);
  CHECK(std::abs(sum / count) < 5. * sigma / std::sqrt(count));
  // The sample standard deviation has a relative standard error of 1 / sqrt(2 count).
  CHECK(std::abs(std::sqrt(sum2 / count) / sigma - 1.) < 5. / std::sqrt(2. * count));
  CHECK(worst_across < 1e-12);
}

TEST_CASE("sample scans: deterministic in the seed; several viewpoints are the union of their scans",
          "[sample_shapes][scan]")
{
  const LS::Sample_shape cup = LS::Sample_shape::cup;
  const std::vector<Point>& viewpoints = some_viewpoints();
  const Cloud a = LS::scan_sample_shape(cup, scan_options(viewpoints, 64, 0.005), 7);
  const Cloud b = LS::scan_sample_shape(cup, scan_options(viewpoints, 64, 0.005), 7);
  const Cloud c = LS::scan_sample_shape(cup, scan_options(viewpoints, 64, 0.005), 8);
  CHECK(a.points == b.points);
  CHECK(a.normals == b.normals);
  CHECK(a.labels == b.labels);
  std::size_t same = 0;
  for(std::size_t i = 0; i < std::min(a.points.size(), c.points.size()); ++i)
    same += a.points[i] == c.points[i];
  CHECK(same == 0);
  // The default seed is 1, and the kernel does not change the values.
  const Cloud d = LS::scan_sample_shape(cup, scan_options(viewpoints, 64));
  const Cloud e = LS::scan_sample_shape(cup, scan_options(viewpoints, 64), 1);
  CHECK(d.points == e.points);
  LS::Scan_options<CGAL::Simple_cartesian<double>> simple;
  for(const Point& p : viewpoints)
    simple.viewpoints.emplace_back(p.x(), p.y(), p.z());
  simple.resolution = 64;
  const auto f = LS::scan_sample_shape(cup, simple);
  REQUIRE(f.points.size() == d.points.size());
  for(std::size_t i = 0; i < d.points.size(); ++i)
    for(int j = 0; j < 3; ++j)
      REQUIRE(d.points[i][j] == f.points[i][j]);
  // The scan of the first viewpoint comes first, as scanned alone; the others follow.
  const Cloud first = LS::scan_sample_shape(cup, scan_options({viewpoints[0]}, 64, 0.005), 7);
  REQUIRE(first.points.size() < a.points.size());
  CHECK(std::equal(first.points.begin(), first.points.end(), a.points.begin()));
  CHECK(std::equal(first.labels.begin(), first.labels.end(), a.labels.begin()));
}

TEST_CASE("sample scans: a scan that misses the shape is an empty cloud", "[sample_shapes][scan]")
{
  // One ray, through a random point of the image of the torus seen along its axis: it misses
  // through the hole or beside the tube about two times in three.
  std::size_t empty = 0, single = 0;
  for(unsigned int seed = 1; seed <= 30; ++seed)
  {
    const Cloud cloud = LS::scan_sample_shape(LS::Sample_shape::torus, scan_options({Point(0., 0., 5.)}, 1), seed);
    CHECK(cloud.number_of_parts == 1);
    CHECK(cloud.points.size() <= 1);
    CHECK(cloud.normals.size() == cloud.points.size());
    CHECK(cloud.labels.size() == cloud.points.size());
    empty += cloud.points.empty();
    single += cloud.points.size() == 1;
  }
  CHECK(empty > 0);
  CHECK(single > 0);
}

TEST_CASE("sample scans: the shipped scan is the scanner's output", "[sample_shapes][scan]")
{
  // The command of data/README.md: generate_sample_shapes table --scan-from 2.5,-1.5,1.6
  // --scan-from -2.2,-1.8,1.1 --scan-from -0.5,2.6,0.5 --scan-resolution 180 --scan-noise 0.001 --seed 1
  const Scan_options options =
      scan_options({Point(2.5, -1.5, 1.6), Point(-2.2, -1.8, 1.1), Point(-0.5, 2.6, 0.5)}, 180, 0.001);
  check_file_holds(std::string(LCCH_SOURCE_DIR) + "/data/table_scan.ply",
                   LS::scan_sample_shape(LS::Sample_shape::table, options, 1));
}
