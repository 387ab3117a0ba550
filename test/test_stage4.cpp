// Stage 4: the point-cloud shape diameter function (order-relation and classic weights) on
// solids of known thickness and on open surfaces, its public entry point, and the remerging of
// regions by SDF histograms.

#include <catch2/catch.hpp>

#include <CGAL/LCCH_segmentation/sample_shapes.h>
#include <CGAL/LCCH_segmentation/sdf_merging.h>
#include <CGAL/LCCH_segmentation/segmentation_options.h>
#include <CGAL/LCCH_segmentation/shape_diameter_function.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace LS = CGAL::LCCH_segmentation;
namespace LP = CGAL::LCCH_segmentation::parameters;
namespace LI = CGAL::LCCH_segmentation::internal;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef std::pair<Point, Vector> Point_with_normal;
typedef std::vector<Point_with_normal> Pwn_vector;
typedef CGAL::First_of_pair_property_map<Point_with_normal> Point_map;
typedef CGAL::Second_of_pair_property_map<Point_with_normal> Normal_map;

namespace {

const double pi = 3.14159265358979323846;

// A cloud in the package's internal types, with exact unit outward normals.
struct Cloud
{
  std::vector<LI::Point> points;
  std::vector<LI::Vector> normals;
  std::vector<int> labels;

  void add(double x, double y, double z, double nx, double ny, double nz, int label = 0)
  {
    const double l = std::sqrt(nx * nx + ny * ny + nz * nz);
    points.emplace_back(x, y, z);
    normals.emplace_back(nx / l, ny / l, nz / l);
    labels.push_back(label);
  }
  std::size_t size() const { return points.size(); }
};

Cloud from_sample_shape(LS::Sample_shape shape, std::size_t n, unsigned int seed = 1)
{
  const LS::Labeled_point_cloud<K> c = LS::generate_sample_shape<K>(shape, n, seed);
  Cloud out;
  for(std::size_t i = 0; i < n; ++i)
    out.add(c.points[i].x(), c.points[i].y(), c.points[i].z(), c.normals[i].x(), c.normals[i].y(),
            c.normals[i].z(), c.labels[i]);
  return out;
}

// Uniform by area on the surface of the box [-a,a] x [-b,b] x [-c,c]; label 0 on the two faces
// z = +-c, 1 on the rim.
Cloud sample_box(double a, double b, double c, std::size_t n, unsigned int seed = 3)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1., 1.), pick(0., 1.);
  const double area_z = 4. * a * b, area_x = 4. * b * c, area_y = 4. * a * c;
  const double total = area_z + area_x + area_y;
  Cloud out;
  while(out.size() < n)
  {
    const double t = pick(rng) * total;
    const double s = u(rng) < 0. ? -1. : 1.;
    const double p = u(rng), q = u(rng);
    if(t < area_z)
      out.add(a * p, b * q, s * c, 0., 0., s, 0);
    else if(t < area_z + area_x)
      out.add(s * a, b * p, c * q, s, 0., 0., 1);
    else
      out.add(a * p, s * b, c * q, 0., s, 0., 1);
  }
  return out;
}

// Uniform by area on the closed cylinder of axis z, radius r, z in [-h, h]; label 0 on the
// side, 1 on the caps.
Cloud sample_closed_cylinder(double r, double h, std::size_t n, unsigned int seed = 5)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1., 1.), pick(0., 1.);
  const double side = 2. * pi * r * 2. * h, cap = pi * r * r;
  Cloud out;
  while(out.size() < n)
  {
    const double t = pick(rng) * (side + 2. * cap);
    if(t < side)
    {
      const double angle = pi * u(rng);
      out.add(r * std::cos(angle), r * std::sin(angle), h * u(rng), std::cos(angle), std::sin(angle), 0., 0);
    }
    else
    {
      double x, y;
      do
      {
        x = u(rng);
        y = u(rng);
      } while(x * x + y * y > 1.);
      const double s = t < side + cap ? 1. : -1.;
      out.add(r * x, r * y, s * h, 0., 0., s, 1);
    }
  }
  return out;
}

// The open square [-1,1]^2 in the plane z = 0, normal +z.
Cloud sample_plane(std::size_t n, unsigned int seed = 7)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1., 1.);
  Cloud out;
  while(out.size() < n)
    out.add(u(rng), u(rng), 0., 0., 0., 1.);
  return out;
}

// The open upper hemisphere of radius 1 (z >= 0), outward normals.
Cloud sample_hemisphere(std::size_t n, unsigned int seed = 9)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0., 1.);
  Cloud out;
  while(out.size() < n)
  {
    const double x = g(rng), y = g(rng), z = std::abs(g(rng));
    const double l = std::sqrt(x * x + y * y + z * z);
    if(l > 1e-9)
      out.add(x / l, y / l, z / l, x, y, z);
  }
  return out;
}

// An output map keyed by the elements of a vector of pairs: writes at the element's position.
struct Position_map
{
  typedef Point_with_normal key_type;
  typedef double value_type;
  typedef double& reference;
  typedef boost::writable_property_map_tag category;
  const Pwn_vector* range;
  std::vector<double>* out;
  friend void put(const Position_map& m, const key_type& k, double v)
  {
    (*m.out)[std::size_t(&k - m.range->data())] = v;
  }
};

// The settings for the value of every point: 30 rays, about 3 degrees apart, from every point
// (the defaults, the pipeline's, shoot 10 rays from every 4th point, for region histograms).
LS::Sdf_options per_point()
{
  LS::Sdf_options options;
  options.number_of_rays = 30;
  options.sample_stride = 1;
  return options;
}

template <typename Tag = CGAL::Parallel_if_available_tag>
std::vector<double> sdf_of(const Cloud& cloud, const LS::Sdf_options& options = per_point(),
                           LS::Neighborhood_graph* graph_out = nullptr)
{
  const LS::Neighborhood_graph graph = LI::build_neighborhood_graph<Tag>(cloud.points, 16);
  std::vector<double> sdf;
  LI::shape_diameter_function<Tag>(graph, cloud.normals, options, sdf);
  if(graph_out != nullptr)
    *graph_out = graph;
  return sdf;
}

double median(std::vector<double> v)
{
  REQUIRE(!v.empty());
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Checks the SDF values of the selected points against `truth`: all selected points have a
// value, the median is within `tolerance` (relative), and at least `share` of the points are.
void check_thickness(const std::vector<double>& sdf, const std::vector<char>& selected, double truth,
                     double tolerance = 0.05, double share = 0.95)
{
  std::vector<double> values;
  std::size_t within = 0, missing = 0;
  for(std::size_t i = 0; i < sdf.size(); ++i)
  {
    if(!selected[i])
      continue;
    if(sdf[i] == LS::no_sdf_value)
    {
      ++missing;
      continue;
    }
    values.push_back(sdf[i]);
    if(std::abs(sdf[i] - truth) <= tolerance * truth)
      ++within;
  }
  const std::size_t total = values.size() + missing;
  INFO("truth " << truth << ", median " << median(values) << ", within " << within << " of " << total
                << ", without value " << missing);
  CHECK(median(values) == Approx(truth).epsilon(tolerance));
  CHECK(double(within) >= share * double(total));
  CHECK(double(missing) <= 0.01 * double(total));
}

void check_no_garbage(const std::vector<double>& sdf, double upper_bound)
{
  for(double s : sdf)
  {
    REQUIRE(std::isfinite(s));
    if(s != LS::no_sdf_value)
    {
      REQUIRE(s > 0.);
      REQUIRE(s <= upper_bound);
    }
  }
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Order-relation weights (eqs. 10, 11) and the ray pattern
// ---------------------------------------------------------------------------------------------

TEST_CASE("order-relation weights: sum 1, ratio gamma, the largest on the most important rank", "[stage4][sdf]")
{
  std::vector<double> w;
  for(const std::size_t m : {std::size_t(2), std::size_t(7), std::size_t(30), std::size_t(5000)})
    for(const double gamma : {1., 1.2, 1.8})
    {
      LI::order_relation_weights(m, gamma, w);
      REQUIRE(w.size() == m);
      double sum = 0.;
      for(double x : w)
        sum += x;
      CHECK(sum == Approx(1.).epsilon(1e-12));
      for(std::size_t k = 1; k < m; ++k)
        if(w[k - 1] > 1e-300)
          CHECK(w[k] / w[k - 1] == Approx(gamma).epsilon(1e-12));
      if(gamma > 1.)
        CHECK(std::max_element(w.begin(), w.end()) == w.end() - 1);
      // Eq. (11): the first weight is (1 + sum_{k=2..m} prod_{i=k..m} gamma)^-1.
      if(m <= 30)
      {
        double denominator = 1.;
        for(std::size_t k = 2; k <= m; ++k)
          denominator += std::pow(gamma, double(m - k + 1));
        CHECK(w.front() == Approx(1. / denominator).epsilon(1e-12));
      }
    }
  LI::order_relation_weights(1, 1.2, w);
  REQUIRE(w.size() == 1);
  CHECK(w[0] == 1.);
  // gamma = 1: equal weights, the classic mean.
  LI::order_relation_weights(4, 1., w);
  for(double x : w)
    CHECK(x == Approx(0.25));
}

TEST_CASE("order-relation SDF gives the largest weight to the ray closest to the normal", "[stage4][sdf]")
{
  // Three rays at angles whose cosines are 0.9, 1, 0.95, of lengths 1, 2, 3.
  std::vector<LI::Sdf_ray> rays = {{1., 0.9, 0}, {2., 1., 1}, {3., 0.95, 2}};
  LS::Sdf_options options = per_point();
  options.outlier_factor = std::numeric_limits<double>::infinity();
  std::vector<double> scratch, weights;
  const double g = options.gamma, s = 1. + g + g * g;
  // Ranked by cosine ascending: 0.9 (weight 1/s), 0.95 (g/s), 1 (g^2/s).
  const double expected = (0.9 * 1. + g * 0.95 * 3. + g * g * 1. * 2.) / s;
  CHECK(LI::combine_rays(rays, options, scratch, weights) == Approx(expected).epsilon(1e-14));
  rays = {{1., 0.9, 0}, {2., 1., 1}, {3., 0.95, 2}};
  options.weighting = LS::Sdf_weighting::classic;
  CHECK(LI::combine_rays(rays, options, scratch, weights) == Approx((0.9 + 2. + 2.85) / 3.).epsilon(1e-14));
}

TEST_CASE("ray pattern: inside the cone, unit, ranked from the axis outward", "[stage4][sdf]")
{
  const double cone = 2. * pi / 18.;
  const std::vector<LI::Ray_pattern_direction> pattern = LI::ray_pattern(cone, 30);
  REQUIRE(pattern.size() == 30);
  for(std::size_t k = 0; k < pattern.size(); ++k)
  {
    const LI::Ray_pattern_direction& d = pattern[k];
    CHECK(d.a * d.a + d.b * d.b + d.c * d.c == Approx(1.).epsilon(1e-14));
    CHECK(d.c >= std::cos(cone / 2.));
    if(k > 0)
      CHECK(d.c < pattern[k - 1].c);
  }
  CHECK(LI::ray_pattern(cone, 1)[0].c == 1.);
}

// ---------------------------------------------------------------------------------------------
// Solids of known thickness
// ---------------------------------------------------------------------------------------------

TEST_CASE("SDF of a sphere of radius R is 2R", "[stage4][sdf]")
{
  const Cloud sphere = from_sample_shape(LS::Sample_shape::sphere, 5000); // radius 1
  const std::vector<char> all(sphere.size(), 1);
  const std::vector<double> improved = sdf_of(sphere);
  check_thickness(improved, all, 2.);
  LS::Sdf_options options = per_point();
  options.weighting = LS::Sdf_weighting::classic;
  const std::vector<double> classic = sdf_of(sphere, options);
  check_thickness(classic, all, 2.);
  // The cosine factor makes the classic mean 2R E[cos^2] (about 1.5% short); the order
  // relation, leaning on the rays nearest the normal, comes closer.
  CHECK(std::abs(median(improved) - 2.) < std::abs(median(classic) - 2.));
  // gamma = 1 is the classic mean.
  options.weighting = LS::Sdf_weighting::order_relation;
  options.gamma = 1.;
  const std::vector<double> flat = sdf_of(sphere, options);
  for(std::size_t i = 0; i < sphere.size(); i += 97)
    CHECK(flat[i] == Approx(classic[i]).epsilon(1e-12));
}

TEST_CASE("SDF on the side of a long closed cylinder of radius r is 2r", "[stage4][sdf]")
{
  const double r = 0.25, h = 1.5;
  const Cloud cylinder = sample_closed_cylinder(r, h, 8000);
  std::vector<char> side(cylinder.size(), 0);
  for(std::size_t i = 0; i < cylinder.size(); ++i)
    side[i] = cylinder.labels[i] == 0 && std::abs(cylinder.points[i].z()) < h - 2. * r;
  check_thickness(sdf_of(cylinder), side, 2. * r);
}

TEST_CASE("SDF on the big faces of a slab of thickness t is t", "[stage4][sdf]")
{
  SECTION("thicker than the neighborhoods")
  {
    const double t = 0.1;
    const Cloud slab = sample_box(1., 1., t / 2., 10000);
    std::vector<char> inner(slab.size(), 0);
    for(std::size_t i = 0; i < slab.size(); ++i)
      inner[i] = slab.labels[i] == 0 && std::abs(slab.points[i].x()) < 1. - 2. * t &&
                 std::abs(slab.points[i].y()) < 1. - 2. * t;
    check_thickness(sdf_of(slab), inner, t);
  }
  SECTION("thinner than the neighborhoods: opposite neighbors are the target")
  {
    // The 16th nearest neighbor is about 0.07 away here: the two faces are neighbors.
    const double t = 0.03;
    const Cloud slab = sample_box(1., 1., t / 2., 8000);
    std::vector<char> inner(slab.size(), 0);
    for(std::size_t i = 0; i < slab.size(); ++i)
      inner[i] = slab.labels[i] == 0 && std::abs(slab.points[i].x()) < 0.8 && std::abs(slab.points[i].y()) < 0.8;
    LS::Neighborhood_graph graph;
    const std::vector<double> sdf = sdf_of(slab, per_point(), &graph);
    std::size_t across = 0;
    for(std::size_t i = 0; i < slab.size(); ++i)
      for(auto j : graph.neighbors(i))
        across += slab.normals[i] * slab.normals[j] < -0.5;
    REQUIRE(across > slab.size()); // the premise: the graph spans the slab
    check_thickness(sdf, inner, t);
    // Ignoring every neighbor, rays pass through the far face where it is nearest.
    LS::Sdf_options ignore_all = per_point();
    ignore_all.keep_opposite_neighbors = false;
    const std::vector<double> blind = sdf_of(slab, ignore_all);
    std::size_t good = 0, total = 0;
    for(std::size_t i = 0; i < slab.size(); ++i)
      if(inner[i])
      {
        ++total;
        good += blind[i] != LS::no_sdf_value && std::abs(blind[i] - t) <= 0.05 * t;
      }
    CHECK(double(good) < 0.9 * double(total));
  }
}

TEST_CASE("SDF of the generator's solids: the dumbbell's bar and spheres", "[stage4][sdf]")
{
  const Cloud dumbbell = from_sample_shape(LS::Sample_shape::dumbbell, 6000);
  const std::vector<double> sdf = sdf_of(dumbbell);
  std::vector<char> bar(dumbbell.size(), 0), spheres(dumbbell.size(), 0);
  for(std::size_t i = 0; i < dumbbell.size(); ++i)
  {
    const LI::Point& p = dumbbell.points[i];
    // bar radius 0.12 between x = -0.7 and 0.7, inside spheres of radius 0.35 at x = +-0.7
    bar[i] = dumbbell.labels[i] == 1 && std::abs(p.x()) < 0.2;
    spheres[i] = dumbbell.labels[i] != 1 && std::abs(p.x()) > 0.7;
  }
  check_thickness(sdf, bar, 0.24);
  check_thickness(sdf, spheres, 0.70);
}

// ---------------------------------------------------------------------------------------------
// Open surfaces: rays escape, no value, never garbage
// ---------------------------------------------------------------------------------------------

TEST_CASE("SDF of open surfaces: escaping rays give no_sdf_value", "[stage4][sdf]")
{
  SECTION("plane patch")
  {
    const Cloud plane = sample_plane(4000);
    const std::vector<double> sdf = sdf_of(plane);
    for(double s : sdf)
      CHECK(s == LS::no_sdf_value);
  }
  SECTION("hemisphere shell")
  {
    const Cloud shell = sample_hemisphere(6000);
    const std::vector<double> sdf = sdf_of(shell);
    check_no_garbage(sdf, 2.);
    // Above 15 degrees of latitude, the cone (half-angle 10 degrees) around the inward
    // normal points below the rim: every ray escapes.
    std::size_t high = 0;
    for(std::size_t i = 0; i < shell.size(); ++i)
      if(shell.points[i].z() > std::sin(15. * pi / 180.))
      {
        ++high;
        CHECK(sdf[i] == LS::no_sdf_value);
      }
    CHECK(high > shell.size() / 2);
  }
}

// A scan of the generator sees only the side of a solid facing its viewpoint: the rays of most
// points leave through the missing far side. They get no value rather than the length of a ray
// that slipped out; the few that get one (their cone meets the far side where it was seen) read
// the thickness of the closed solid.
TEST_CASE("SDF of one-sided scans: points whose rays escape get no value; the others read the closed solid's",
          "[stage4][sdf][scan]")
{
  for(const LS::Sample_shape shape : {LS::Sample_shape::torus, LS::Sample_shape::snowman})
  {
    const Cloud closed = from_sample_shape(shape, 20000);
    const std::vector<double> closed_sdf = sdf_of(closed);
    for(const Point& eye : {Point(2.5, -1.5, 1.6), Point(0.3, -0.2, -3.5)})
    {
      INFO(LS::to_string(shape) << " seen from " << eye);
      LS::Scan_options<K> options;
      options.viewpoints = {eye};
      const LS::Labeled_point_cloud<K> scan = LS::scan_sample_shape(shape, options, 1);
      Cloud one_side;
      for(std::size_t i = 0; i < scan.points.size(); ++i)
        one_side.add(scan.points[i].x(), scan.points[i].y(), scan.points[i].z(), scan.normals[i].x(),
                     scan.normals[i].y(), scan.normals[i].z(), scan.labels[i]);
      const std::vector<double> sdf = sdf_of(one_side);
      check_no_garbage(sdf, 4.);
      std::size_t valued = 0;
      for(std::size_t i = 0; i < sdf.size(); ++i)
      {
        if(sdf[i] == LS::no_sdf_value)
          continue;
        ++valued;
        // The closed solid's value at its sample nearest to the scanned point.
        std::size_t nearest = 0;
        double best = std::numeric_limits<double>::infinity();
        for(std::size_t j = 0; j < closed.size(); ++j)
          if(closed_sdf[j] != LS::no_sdf_value && CGAL::squared_distance(closed.points[j], one_side.points[i]) < best)
          {
            best = CGAL::squared_distance(closed.points[j], one_side.points[i]);
            nearest = j;
          }
        CHECK(sdf[i] == Approx(closed_sdf[nearest]).epsilon(0.15));
      }
      CHECK(valued < one_side.size() / 20);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Determinism, sampling, the public entry point
// ---------------------------------------------------------------------------------------------

TEST_CASE("SDF: sequential and parallel runs give bit-identical values", "[stage4][sdf]")
{
  const Cloud shape = from_sample_shape(LS::Sample_shape::cup, 3000);
  for(const LS::Sdf_weighting weighting : {LS::Sdf_weighting::order_relation, LS::Sdf_weighting::classic})
  {
    LS::Sdf_options options = per_point();
    options.weighting = weighting;
    const std::vector<double> sequential = sdf_of<CGAL::Sequential_tag>(shape, options);
    // Parallel_tag where TBB is linked (the test is then trivial without it).
    const std::vector<double> parallel = sdf_of<CGAL::Parallel_if_available_tag>(shape, options);
    REQUIRE(sequential.size() == parallel.size());
    std::size_t different = 0;
    for(std::size_t i = 0; i < sequential.size(); ++i)
      different += !(sequential[i] == parallel[i]);
    CHECK(different == 0);
  }
}

TEST_CASE("SDF sample stride computes every s-th point only", "[stage4][sdf]")
{
  const Cloud sphere = from_sample_shape(LS::Sample_shape::sphere, 3000);
  LS::Sdf_options options = per_point();
  const std::vector<double> full = sdf_of(sphere, options);
  options.sample_stride = 7;
  const std::vector<double> sampled = sdf_of(sphere, options);
  for(std::size_t i = 0; i < sphere.size(); ++i)
  {
    if(i % 7 == 0)
      CHECK(sampled[i] == full[i]);
    else
      CHECK(sampled[i] == LS::no_sdf_value);
  }
}

TEST_CASE("compute_shape_diameter_function: ranges, maps, parameters, errors", "[stage4][sdf]")
{
  const LS::Labeled_point_cloud<K> cloud = LS::generate_sample_shape<K>(LS::Sample_shape::dumbbell, 3000, 2);
  const std::size_t n = cloud.points.size();

  SECTION("Point_set_3 with normals and a double property")
  {
    CGAL::Point_set_3<Point> set;
    set.add_normal_map();
    for(std::size_t i = 0; i < n; ++i)
      set.insert(cloud.points[i], cloud.normals[i]);
    auto sdf_map = set.add_property_map<double>("sdf", 0.).first;
    const std::size_t count = LS::compute_shape_diameter_function(set, sdf_map);
    // The defaults are the pipeline's: every 4th point.
    CHECK(count == (n + 3) / 4);
    std::vector<double> values;
    for(auto index : set)
      values.push_back(sdf_map[index]);
    Cloud internal_cloud;
    for(std::size_t i = 0; i < n; ++i)
      internal_cloud.add(cloud.points[i].x(), cloud.points[i].y(), cloud.points[i].z(), cloud.normals[i].x(),
                         cloud.normals[i].y(), cloud.normals[i].z());
    const std::vector<double> expected = sdf_of(internal_cloud, LS::Sdf_options());
    for(std::size_t i = 0; i < n; i += 31)
      CHECK(values[i] == Approx(expected[i]).epsilon(1e-9));
  }

  SECTION("on the graph of stage 0: the same values, without a second graph")
  {
    CGAL::Point_set_3<Point> set;
    set.add_normal_map();
    for(std::size_t i = 0; i < n; ++i)
      set.insert(cloud.points[i], cloud.normals[i]);
    std::vector<double> alone(n), on_graph(n);
    const auto np = LP::segmentation_options(LS::Segmentation_options());
    LS::compute_shape_diameter_function(set, CGAL::make_property_map(alone), np);
    const LS::Neighborhood_graph graph = LS::build_neighborhood_graph(set);
    CHECK(LS::compute_shape_diameter_function(set, graph, CGAL::make_property_map(on_graph), np) == (n + 3) / 4);
    CHECK(on_graph == alone);
    CGAL::Point_set_3<Point> fewer;
    fewer.add_normal_map();
    for(std::size_t i = 0; i + 1 < n; ++i)
      fewer.insert(cloud.points[i], cloud.normals[i]);
    CHECK_THROWS_WITH(LS::compute_shape_diameter_function(fewer, graph, CGAL::make_property_map(on_graph)),
                      Catch::Contains("the neighborhood graph has"));
  }

  SECTION("Point_set_3 without normals is an error")
  {
    CGAL::Point_set_3<Point> set;
    for(std::size_t i = 0; i < n; ++i)
      set.insert(cloud.points[i]);
    auto sdf_map = set.add_property_map<double>("sdf", 0.).first;
    CHECK_THROWS_AS(LS::compute_shape_diameter_function(set, sdf_map), LS::Invalid_input_error);
  }

  Pwn_vector pwn;
  for(std::size_t i = 0; i < n; ++i)
    pwn.emplace_back(cloud.points[i], cloud.normals[i]);
  std::vector<double> values(n, 0.);
  const auto np = CGAL::parameters::point_map(Point_map()).normal_map(Normal_map());
  const Position_map sdf_map{&pwn, &values};

  SECTION("vector of pairs, stride and classic weighting")
  {
    LS::Segmentation_options o;
    o.sdf.sample_stride = 4;
    o.sdf.weighting = LS::Sdf_weighting::classic;
    o.sdf.number_of_rays = 20;
    const std::size_t count = LS::compute_shape_diameter_function<CGAL::Sequential_tag>(
      pwn, sdf_map, LP::combine(np, LP::segmentation_options(o), LP::number_of_neighbors(12)));
    CHECK(count == (n + 3) / 4);
    for(std::size_t i = 0; i < n; ++i)
      CHECK((i % 4 == 0) == (values[i] != LS::no_sdf_value));
  }

  SECTION("a callback that stops leaves no value")
  {
    const std::function<bool(double)> stop = [](double advancement) { return advancement < 0.5; };
    const std::size_t count = LS::compute_shape_diameter_function(pwn, sdf_map, np.callback(stop));
    CHECK(count == 0);
    for(double v : values)
      CHECK(v == LS::no_sdf_value);
  }

  SECTION("progress reaches 1")
  {
    double last = -1.;
    bool monotone = true;
    const std::function<bool(double)> watch = [&](double a) {
      monotone = monotone && a >= last;
      last = a;
      return true;
    };
    CHECK(LS::compute_shape_diameter_function<CGAL::Sequential_tag>(pwn, sdf_map, np.callback(watch)) == (n + 3) / 4);
    CHECK(monotone);
    CHECK(last == Approx(1.));
  }

  SECTION("bad parameters")
  {
    const auto with = [&](const auto& change) {
      LS::Segmentation_options o;
      change(o.sdf);
      return LP::combine(np, LP::segmentation_options(o));
    };
    CHECK_THROWS_WITH(LS::compute_shape_diameter_function(pwn, sdf_map, with([](LS::Sdf_options& o) { o.cone_angle = 0.; })),
                      Catch::Matchers::Contains("sdf.cone_angle"));
    CHECK_THROWS_WITH(
      LS::compute_shape_diameter_function(pwn, sdf_map, with([](LS::Sdf_options& o) { o.number_of_rays = 0; })),
      Catch::Matchers::Contains("sdf.number_of_rays"));
    CHECK_THROWS_WITH(LS::compute_shape_diameter_function(pwn, sdf_map, with([](LS::Sdf_options& o) { o.gamma = 0.5; })),
                      Catch::Matchers::Contains("sdf.gamma"));
    CHECK_THROWS_WITH(
      LS::compute_shape_diameter_function(pwn, sdf_map, with([](LS::Sdf_options& o) { o.sample_stride = 0; })),
      Catch::Matchers::Contains("sdf.sample_stride"));
    Pwn_vector few(pwn.begin(), pwn.begin() + 10);
    CHECK_THROWS_AS(LS::compute_shape_diameter_function(few, sdf_map, np), LS::Invalid_input_error);
  }
}

// ---------------------------------------------------------------------------------------------
// Remerging by SDF histograms
// ---------------------------------------------------------------------------------------------

namespace {

// The number of distinct ids, after checking that ids are contiguous in order of first appearance.
std::size_t check_contiguous(const std::vector<std::size_t>& ids)
{
  std::size_t next = 0;
  for(std::size_t id : ids)
  {
    REQUIRE(id <= next);
    if(id == next)
      ++next;
  }
  return next;
}

// Whether two points are in the same region in `a` exactly when they are in `b`.
bool same_partition(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b)
{
  std::set<std::pair<std::size_t, std::size_t>> pairs;
  std::set<std::size_t> left, right;
  for(std::size_t i = 0; i < a.size(); ++i)
  {
    pairs.insert(std::make_pair(a[i], b[i]));
    left.insert(a[i]);
    right.insert(b[i]);
  }
  return pairs.size() == left.size() && pairs.size() == right.size();
}

struct Merging_fixture
{
  Cloud cloud;
  LS::Neighborhood_graph graph;
  std::vector<double> sdf;
  std::vector<std::size_t> regions; // 2 * label + (y > 0): every part cut in two halves
  std::vector<std::size_t> labels;

  explicit Merging_fixture(LS::Sample_shape shape, std::size_t n = 4000)
    : cloud(from_sample_shape(shape, n))
  {
    sdf = sdf_of(cloud, per_point(), &graph);
    for(std::size_t i = 0; i < cloud.size(); ++i)
    {
      regions.push_back(2 * std::size_t(cloud.labels[i]) + (cloud.points[i].y() > 0. ? 1 : 0));
      labels.push_back(std::size_t(cloud.labels[i]));
    }
  }
  std::size_t number_of_regions() const { return *std::max_element(regions.begin(), regions.end()) + 1; }

  // The concave-convex features of the cloud, from its exact normals (turned inward: every
  // convex relation becomes concave and conversely).
  LS::Concave_convex_features features(bool inward = false) const
  {
    std::vector<LI::Point> points;
    std::vector<LI::Vector> normals;
    for(std::size_t i = 0; i < cloud.size(); ++i)
    {
      points.push_back(LI::to_internal_point(cloud.points[i]));
      const LI::Vector n = LI::to_internal_vector(cloud.normals[i]);
      normals.push_back(inward ? -n : n);
    }
    return LI::compute_features<CGAL::Sequential_tag>(graph, normals, LS::Concave_convex_options());
  }
};

// The regions of the table's parts, its top (part 0) cut into its six faces by the dominant
// axis of the normal: regions 5..10.
std::vector<std::size_t> top_faces(const Merging_fixture& f)
{
  std::vector<std::size_t> faces = f.labels;
  for(std::size_t i = 0; i < faces.size(); ++i)
    if(f.labels[i] == 0)
    {
      const LI::Vector n = LI::to_internal_vector(f.cloud.normals[i]);
      const double a[3] = {std::abs(n.x()), std::abs(n.y()), std::abs(n.z())};
      const int axis = int(std::max_element(a, a + 3) - a);
      const double s = axis == 0 ? n.x() : (axis == 1 ? n.y() : n.z());
      faces[i] = 5 + std::size_t(2 * axis + (s > 0. ? 1 : 0));
    }
  return faces;
}

} // namespace

TEST_CASE("earth mover's distance of SDF histograms", "[stage4][merging]")
{
  const std::vector<double> a = LI::cumulative_sdf_histogram({0., 0.1, 0.2}, 0., 1., 10);
  CHECK(a.back() == Approx(1.));
  CHECK(LI::earth_movers_distance(a, a) == 0.);
  const std::vector<double> low = LI::cumulative_sdf_histogram({0., 0., 0.}, 0., 1., 10);
  const std::vector<double> high = LI::cumulative_sdf_histogram({1., 1.5, 1.}, 0., 1., 10); // clamped
  CHECK(LI::earth_movers_distance(low, high) == Approx(0.9));
  CHECK(LI::earth_movers_distance(high, low) == LI::earth_movers_distance(low, high));
  // Half the mass moved by 5 bins of 10: 0.25.
  const std::vector<double> half = LI::cumulative_sdf_histogram({0., 0.55}, 0., 1., 10);
  CHECK(LI::earth_movers_distance(low, half) == Approx(0.25));
}

TEST_CASE("the thickness of a region is the upper median of its SDF values; a point's SDF takes the mean of the middle rays",
          "[stage4][merging]")
{
  CHECK(LI::median({}) == 0.);
  CHECK(LI::median({0.3}) == 0.3);
  CHECK(LI::median({0.5, 0.1, 0.3}) == 0.3);
  // Of an even count, the larger middle value, not their mean.
  CHECK(LI::median({0.4, 0.1, 0.2, 0.3}) == 0.3);
  CHECK(LI::median({0.2, 0.2, 0.9, 0.9}) == 0.9);
  // The SDF's rule differs only for an even count.
  CHECK(LI::median({0.5, 0.1, 0.3}, LI::Even_median::mean) == 0.3);
  CHECK(LI::median({0.4, 0.1, 0.2, 0.3}, LI::Even_median::mean) == Approx(0.25));
  CHECK(LI::median({0.2, 0.2, 0.9, 0.9}, LI::Even_median::mean) == Approx(0.55));
  CHECK(LI::median({}, LI::Even_median::mean) == 0.);
}

TEST_CASE("SDF merging: equal thickness merges, different thickness does not", "[stage4][merging]")
{
  const LS::Sdf_merging_options options;
  SECTION("dumbbell: the halves of each part merge, the bar stays apart from the spheres")
  {
    const Merging_fixture f(LS::Sample_shape::dumbbell);
    const std::vector<char> mergeable(f.number_of_regions(), 1);
    const std::vector<std::size_t> merged =
      LI::merge_regions_by_sdf(f.regions, f.number_of_regions(), mergeable, f.graph, f.sdf, options);
    CHECK(check_contiguous(merged) == 3);
    CHECK(same_partition(merged, f.labels));
  }
  SECTION("snowman: spheres of radii 0.5, 0.35, 0.25 stay apart")
  {
    const Merging_fixture f(LS::Sample_shape::snowman);
    const std::vector<char> mergeable(f.number_of_regions(), 1);
    const std::vector<std::size_t> merged =
      LI::merge_regions_by_sdf(f.regions, f.number_of_regions(), mergeable, f.graph, f.sdf, options);
    CHECK(check_contiguous(merged) == 3);
    CHECK(same_partition(merged, f.labels));
  }
  SECTION("threshold 0 merges nothing, threshold 1 merges every adjacent pair")
  {
    const Merging_fixture f(LS::Sample_shape::dumbbell, 3000);
    const std::vector<char> mergeable(f.number_of_regions(), 1);
    LS::Sdf_merging_options o;
    o.threshold = 0.;
    CHECK(same_partition(LI::merge_regions_by_sdf(f.regions, f.number_of_regions(), mergeable, f.graph, f.sdf, o),
                         f.regions));
    o.threshold = 1.;
    CHECK(check_contiguous(LI::merge_regions_by_sdf(f.regions, f.number_of_regions(), mergeable, f.graph, f.sdf, o)) ==
          1);
  }
}

TEST_CASE("SDF merging: boundary regions, regions without values, non-adjacent regions", "[stage4][merging]")
{
  static const Merging_fixture f(LS::Sample_shape::dumbbell); // once for all sections
  const std::size_t R = f.number_of_regions(); // 0,1: sphere at x < 0; 2,3: bar; 4,5: sphere at x > 0
  LS::Sdf_merging_options options;
  options.threshold = 1.; // merge whatever may merge

  SECTION("non-mergeable regions never merge, and separate the spheres")
  {
    std::vector<char> mergeable(R, 1);
    mergeable[2] = mergeable[3] = 0;
    const std::vector<std::size_t> merged = LI::merge_regions_by_sdf(f.regions, R, mergeable, f.graph, f.sdf, options);
    CHECK(check_contiguous(merged) == 4);
    std::vector<std::size_t> expected = f.regions;
    for(std::size_t& r : expected)
      r = r == 1 ? 0 : (r == 5 ? 4 : r);
    CHECK(same_partition(merged, expected));
  }
  SECTION("a region without any SDF value does not merge by thickness")
  {
    std::vector<double> sdf = f.sdf;
    for(std::size_t i = 0; i < sdf.size(); ++i)
      if(f.regions[i] == 0)
        sdf[i] = LS::no_sdf_value;
    const std::vector<char> mergeable(R, 1);
    const std::vector<std::size_t> merged = LI::merge_regions_by_sdf(f.regions, R, mergeable, f.graph, sdf, options);
    CHECK(check_contiguous(merged) == 2);
    std::vector<std::size_t> expected(f.regions.size());
    for(std::size_t i = 0; i < expected.size(); ++i)
      expected[i] = f.regions[i] == 0 ? 0 : 1;
    CHECK(same_partition(merged, expected));
  }
  SECTION("ids are contiguous in the order of first appearance, the result deterministic")
  {
    // Region ids given in a scrambled order, some unused.
    std::vector<std::size_t> scrambled = f.regions;
    for(std::size_t& r : scrambled)
      r = 10 - 2 * r;
    const std::vector<char> mergeable(11, 1);
    LS::Sdf_merging_options defaults;
    const std::vector<std::size_t> merged = LI::merge_regions_by_sdf(scrambled, 11, mergeable, f.graph, f.sdf, defaults);
    CHECK(merged.front() == 0);
    CHECK(check_contiguous(merged) == 3);
    CHECK(same_partition(merged, f.labels));
    CHECK(merged == LI::merge_regions_by_sdf(scrambled, 11, mergeable, f.graph, f.sdf, defaults));
  }
  SECTION("per-region normalization (eq. 14) compares only the shapes of the distributions")
  {
    // The paper's normalization: every region spans [0, 1] whatever its thickness; the
    // halves still merge, and no region is lost or split.
    LS::Sdf_merging_options o;
    o.normalization = LS::Sdf_histogram_normalization::per_region;
    // The global default (0.08) is tuned for the global normalization; per region, the
    // shapes of two halves' distributions differ more, up to 0.15.
    o.threshold = 0.15;
    const std::vector<char> mergeable(R, 1);
    const std::vector<std::size_t> merged = LI::merge_regions_by_sdf(f.regions, R, mergeable, f.graph, f.sdf, o);
    CHECK(check_contiguous(merged) <= 3);
  }
}

TEST_CASE("SDF merging does not merge across a concave border, even at equal thickness", "[stage4][merging]")
{
  // The table's legs are as thick (0.1) as its top: by SDF alone they are one part. Their
  // border with the top is a concave crease, which the features see.
  Merging_fixture f(LS::Sample_shape::table, 6000);
  const LS::Concave_convex_features features = f.features();
  const std::vector<char> mergeable(5, 1);
  LS::Sdf_merging_options options;
  options.threshold = 1.;      // merge whatever may merge
  options.minimum_neck = 0.;   // the legs also meet the top through narrow necks: only the veto here
  const auto without_veto = LI::merge_regions_by_sdf(f.labels, 5, mergeable, f.graph, f.sdf, options);
  CHECK(check_contiguous(without_veto) < 5);
  const auto with_veto = LI::merge_regions_by_sdf(f.labels, 5, mergeable, f.graph, f.sdf, options, &features);
  CHECK(check_contiguous(with_veto) == 5);
  CHECK(same_partition(with_veto, f.labels));
  // Above 1 the veto is off.
  options.maximum_concave_border_share = 1.5;
  CHECK(LI::merge_regions_by_sdf(f.labels, 5, mergeable, f.graph, f.sdf, options, &features) == without_veto);
}

TEST_CASE("SDF merging joins regions across a convex crease, whatever their thickness", "[stage4][merging]")
{
  // The table's top is a box: its faces meet at convex creases. The SDF of a face measures the
  // box across it (0.1 on the big faces, 0.8 or 1.2 on the sides), so by thickness the faces
  // are different parts; by the minima rule they are one. The legs meet the top at a concave
  // crease and stay apart.
  Merging_fixture f(LS::Sample_shape::table, 6000);
  const LS::Concave_convex_features features = f.features();
  const std::vector<std::size_t> faces = top_faces(f);
  REQUIRE(check_contiguous(LI::relabel_by_first_appearance(faces, 11)) == 10);
  const std::vector<char> mergeable(11, 1);
  LS::Sdf_merging_options options;
  options.threshold = 0.; // no merging by thickness: only the convex creases join regions
  const auto joined = LI::merge_regions_by_sdf(faces, 11, mergeable, f.graph, f.sdf, options, &features);
  CHECK(check_contiguous(joined) == 5);
  CHECK(same_partition(joined, f.labels));
  // Without the features, or with the rule off, the faces stay apart.
  CHECK(check_contiguous(LI::merge_regions_by_sdf(faces, 11, mergeable, f.graph, f.sdf, options)) == 10);
  options.minimum_convex_border_share = 1.5;
  CHECK(check_contiguous(LI::merge_regions_by_sdf(faces, 11, mergeable, f.graph, f.sdf, options, &features)) == 10);
  // Without a value (the rays of a one-sided view escape), faces still join across the convex
  // creases, but not with the legs: the top has no thickness to compare.
  std::vector<double> escaped = f.sdf;
  for(std::size_t i = 0; i < escaped.size(); ++i)
    if(f.labels[i] == 0)
      escaped[i] = LS::no_sdf_value;
  options.threshold = 1.; // merge whatever may merge
  options.minimum_convex_border_share = LS::Sdf_merging_options().minimum_convex_border_share;
  const auto top_escaped = LI::merge_regions_by_sdf(faces, 11, mergeable, f.graph, escaped, options, &features);
  CHECK(check_contiguous(top_escaped) == 5);
  CHECK(same_partition(top_escaped, f.labels));
  // Nor when no point has a value at all.
  const std::vector<double> none(escaped.size(), LS::no_sdf_value);
  const auto all_escaped = LI::merge_regions_by_sdf(faces, 11, mergeable, f.graph, none, options, &features);
  CHECK(same_partition(all_escaped, f.labels));
  options.threshold = 0.;
  // A boundary region never merges, not even across a convex crease.
  std::vector<char> frozen = mergeable;
  frozen[5] = 0;
  const auto partly = LI::merge_regions_by_sdf(faces, 11, frozen, f.graph, f.sdf, options, &features);
  CHECK(check_contiguous(partly) == 6);
}

TEST_CASE("SDF merging: a convex crease holds at most maximum_concave_per_convex concave relations per convex one",
          "[stage4][merging]")
{
  // The table's top cut into its faces, whose creases are convex, with one convex relation in
  // seven across each crease turned concave, as noise leaves some: a sixth as many concave as
  // convex ones, more than the default tolerance of a tenth and less than twice it.
  Merging_fixture f(LS::Sample_shape::table, 6000);
  const LS::Concave_convex_features exact = f.features();
  const std::vector<std::size_t> faces = top_faces(f);
  const double planar = exact.thresholds().planar;
  std::vector<float> relations(f.graph.number_of_entries());
  std::vector<LS::Relation_class> classes(relations.size());
  std::vector<LS::Concave_convex_features::Histogram> histograms;
  std::map<std::pair<std::size_t, std::size_t>, std::array<std::size_t, 2>> crease; // convex, concave
  for(std::size_t i = 0; i < f.graph.number_of_points(); ++i)
  {
    histograms.push_back(exact.histogram(i));
    std::size_t e = f.graph.entry_begin(i);
    for(const auto j : f.graph.neighbors(i))
    {
      relations[e] = float(exact.relation(e));
      classes[e] = exact.relation_class(e);
      const std::size_t a = faces[i], b = faces[std::size_t(j)];
      if(a >= 5 && b >= 5 && a != b && exact.relation(e) >= planar)
      {
        std::array<std::size_t, 2>& count = crease[std::minmax(a, b)];
        if((count[0] + count[1]) % 7 == 0)
        {
          relations[e] = float(-2. * planar);
          ++count[1];
        }
        else
          ++count[0];
      }
      ++e;
    }
  }
  const LS::Concave_convex_features noisy(relations, classes, histograms, exact.thresholds());
  const LS::Sdf_merging_options defaults;
  for(const auto& [pair, count] : crease)
    if(count[0] >= 60) // the creases between faces that meet along an edge
    {
      INFO("faces " << pair.first << " and " << pair.second);
      CHECK(double(count[1]) > defaults.maximum_concave_per_convex * double(count[0]));
      CHECK(double(count[1]) <= 2. * defaults.maximum_concave_per_convex * double(count[0]));
    }
  const std::vector<char> mergeable(11, 1);
  LS::Sdf_merging_options options;
  options.threshold = 0.; // no merging by thickness: only the convex creases join regions
  REQUIRE(check_contiguous(LI::merge_regions_by_sdf(faces, 11, mergeable, f.graph, f.sdf, options, &exact)) == 5);
  // At the default tolerance the faces stay apart; at twice it they join, and the legs, across
  // their concave creases, do not.
  CHECK(check_contiguous(LI::merge_regions_by_sdf(faces, 11, mergeable, f.graph, f.sdf, options, &noisy)) == 10);
  options.maximum_concave_per_convex = 2. * defaults.maximum_concave_per_convex;
  const auto joined = LI::merge_regions_by_sdf(faces, 11, mergeable, f.graph, f.sdf, options, &noisy);
  CHECK(check_contiguous(joined) == 5);
  CHECK(same_partition(joined, f.labels));
  // A bad tolerance names the parameter, and the name reaches the options.
  options.maximum_concave_per_convex = 1.5;
  CHECK_THROWS_WITH(LI::merge_regions_by_sdf(faces, 11, mergeable, f.graph, f.sdf, options, &noisy),
                    Catch::Matchers::Contains("sdf_merging.maximum_concave_per_convex"));
  options.maximum_concave_per_convex = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(LI::merge_regions_by_sdf(faces, 11, mergeable, f.graph, f.sdf, options, &noisy),
                    Catch::Matchers::Contains("sdf_merging.maximum_concave_per_convex"));
  LS::Segmentation_options all;
  LS::set_option(all, "sdf_merging.maximum_concave_per_convex", "0.25");
  CHECK(all.sdf_merging.maximum_concave_per_convex == 0.25);
}

TEST_CASE("SDF merging: a narrow neck keeps two parts of equal thickness apart", "[stage4][merging]")
{
  // The dumbbell with one SDF value everywhere: by thickness everything is one part. The bar
  // meets each sphere along its cross-section, a short border beside the bar's extent; the
  // halves of every part (cut at y = 0) share a long one. With the concave and convex border
  // rules off, only the neck tells them apart.
  const Merging_fixture f(LS::Sample_shape::dumbbell);
  const LS::Concave_convex_features features = f.features();
  const std::vector<double> flat(f.sdf.size(), 1.);
  const std::vector<char> mergeable(f.number_of_regions(), 1);
  LS::Sdf_merging_options options;
  options.maximum_concave_border_share = 1.5;
  options.minimum_convex_border_share = 1.5;
  options.minimum_neck = 0.;
  const auto without = LI::merge_regions_by_sdf(f.regions, f.number_of_regions(), mergeable, f.graph, flat, options,
                                                &features);
  CHECK(check_contiguous(without) == 1);
  options.minimum_neck = LS::Sdf_merging_options().minimum_neck;
  REQUIRE(options.minimum_neck > 0.);
  const auto with = LI::merge_regions_by_sdf(f.regions, f.number_of_regions(), mergeable, f.graph, flat, options,
                                             &features);
  CHECK(check_contiguous(with) == 3);
  CHECK(same_partition(with, f.labels));
  // The neck applies to merges by thickness only: without the features there is none.
  CHECK(check_contiguous(LI::merge_regions_by_sdf(f.regions, f.number_of_regions(), mergeable, f.graph, flat,
                                                  options)) == 1);
}

TEST_CASE("SDF merging: a convex border through a narrow neck does not join parts of unlike thickness",
          "[stage4][merging]")
{
  // The dumbbell's features from its normals turned inward: the bar (SDF 0.24) now meets each
  // sphere (SDF 0.7) along a convex crease, as a fin's rim meets a fish's body, through the
  // bar's cross-section, a narrow neck (the narrow-neck test). The SDF is the true one. With
  // the concave veto off and any pair allowed to merge by thickness, the halves of each part
  // merge (their border is long), the bar and the spheres only on their convex borders.
  const Merging_fixture f(LS::Sample_shape::dumbbell);
  const LS::Concave_convex_features features = f.features(true);
  const std::vector<char> mergeable(f.number_of_regions(), 1);
  LS::Sdf_merging_options options;
  options.maximum_concave_border_share = 1.5;
  options.threshold = 1.;
  const auto merge = [&](const LS::Sdf_merging_options& o) {
    return LI::merge_regions_by_sdf(f.regions, f.number_of_regions(), mergeable, f.graph, f.sdf, o, &features);
  };
  // The defaults: the bar stays apart from the spheres.
  REQUIRE(options.maximum_convex_thickness_ratio < 0.7 / 0.24);
  const auto with = merge(options);
  CHECK(check_contiguous(with) == 3);
  CHECK(same_partition(with, f.labels));
  // A ratio above the parts' own, or infinite (the rule as it was), or no neck at all: the
  // convex borders join everything.
  LS::Sdf_merging_options o = options;
  o.maximum_convex_thickness_ratio = 4.;
  CHECK(check_contiguous(merge(o)) == 1);
  o.maximum_convex_thickness_ratio = std::numeric_limits<double>::infinity();
  CHECK(check_contiguous(merge(o)) == 1);
  o = options;
  o.minimum_neck = 0.;
  CHECK(check_contiguous(merge(o)) == 1);
  // With the convex rule off, the bar stays apart too: the neck alone holds it.
  o = options;
  o.minimum_convex_border_share = 1.5;
  CHECK(same_partition(merge(o), f.labels));
  // A bad ratio names the parameter.
  o = options;
  o.maximum_convex_thickness_ratio = 0.5;
  CHECK_THROWS_WITH(merge(o), Catch::Matchers::Contains("sdf_merging.maximum_convex_thickness_ratio"));
  o.maximum_convex_thickness_ratio = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(merge(o), Catch::Matchers::Contains("sdf_merging.maximum_convex_thickness_ratio"));
  // The option's name reaches the options.
  LS::Segmentation_options all;
  LS::set_option(all, "sdf_merging.maximum_convex_thickness_ratio", "3");
  CHECK(all.sdf_merging.maximum_convex_thickness_ratio == 3.);
}
