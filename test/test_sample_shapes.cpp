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
    double worst_distance = 0., worst_length = 0., worst_angle = 0.;
    std::size_t wrong_labels = 0;
    for(std::size_t i = 0; i < cloud.points.size(); ++i)
    {
      const Point& p = cloud.points[i];
      const Vector& n = cloud.normals[i];
      worst_distance = std::max(worst_distance, std::abs(union_value(parts, p)));
      worst_length = std::max(worst_length, std::abs(std::sqrt(n.squared_length()) - 1.));
      const Vector g = numerical_gradient(parts, p);
      const double cosine = (g * n) / std::sqrt(g.squared_length());
      worst_angle = std::max(worst_angle, std::acos(std::min(1., cosine)));
      wrong_labels += cloud.labels[i] != part_at(parts, p);
    }
    CHECK(worst_distance < 1e-12);
    CHECK(worst_length < 1e-14);
    CHECK(worst_angle < 1e-5);
    CHECK(wrong_labels == 0);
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

TEST_CASE("sample shapes: the shipped data files are the generator's output", "[sample_shapes]")
{
  for(LS::Sample_shape shape : {LS::Sample_shape::table, LS::Sample_shape::snowman})
  {
    const std::string path = std::string(LCCH_SOURCE_DIR) + "/data/" + LS::to_string(shape) + ".ply";
    INFO(path);
    CGAL::Point_set_3<Point> file;
    std::ifstream in(path, std::ios::binary);
    REQUIRE(in);
    REQUIRE(CGAL::IO::read_PLY(in, file));
    REQUIRE(file.has_normal_map());
    auto [label, has_label] = file.property_map<int>("label");
    REQUIRE(has_label);
    const Cloud cloud = LS::generate_sample_shape(shape, 20000, 1);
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
}
