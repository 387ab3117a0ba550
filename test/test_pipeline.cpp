// Stage 5 and the whole pipeline: segment_point_set on the generator's shapes, determinism,
// invariance, cancellation and bad input.

#include <catch2/catch.hpp>

// The manual's example of the stages chained by hand, without its main().
#define LCCH_SEGMENT_STAGE_BY_STAGE_NO_MAIN
#include "segment_stage_by_stage.cpp"

#include <CGAL/LCCH_segmentation/rand_index.h>
#include <CGAL/LCCH_segmentation/sample_shapes.h>
#include <CGAL/LCCH_segmentation/segment_point_set.h>

#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/boost/graph/alpha_expansion_graphcut.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/remove_outliers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace LS = CGAL::LCCH_segmentation;
namespace LP = CGAL::LCCH_segmentation::parameters;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;

namespace {

struct Result
{
  std::size_t segments = 0;
  std::vector<int> labels;
  LS::Segmentation_report report;
};

template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag>
Result segment(const std::vector<Point>& points, int last_stage = 5,
               const LS::Segmentation_options& options = LS::Segmentation_options())
{
  Result r;
  std::vector<std::size_t> indices(points.size());
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  r.labels.assign(points.size(), -1);
  r.segments = LS::segment_point_set<ConcurrencyTag>(
    indices, CGAL::make_property_map(r.labels),
    LP::combine(CGAL::parameters::point_map(CGAL::make_property_map(const_cast<std::vector<Point>&>(points))),
                LP::segmentation_report(&r.report), LP::last_stage(last_stage), LP::segmentation_options(options)));
  return r;
}

// A generated shape and segment_point_set over it: run(np, labels) writes the labels with the
// named parameters np and returns the number of segments.
struct Shape_run
{
  LS::Labeled_point_cloud<K> cloud;
  std::vector<std::size_t> indices;

  Shape_run(LS::Sample_shape shape, std::size_t n, unsigned int seed)
    : cloud(LS::generate_sample_shape<K>(shape, n, seed)), indices(cloud.points.size())
  {
    std::iota(indices.begin(), indices.end(), std::size_t(0));
  }

  template <typename NamedParameters>
  std::size_t operator()(const NamedParameters& np, std::vector<int>& labels) const
  {
    labels.assign(cloud.points.size(), -1);
    return LS::segment_point_set(
      indices, CGAL::make_property_map(labels),
      LP::combine(CGAL::parameters::point_map(CGAL::make_property_map(const_cast<std::vector<Point>&>(cloud.points))),
                  np));
  }
};

// The message of the Invalid_input_error that run(np, labels) throws, or "no error".
template <typename Run, typename NamedParameters>
std::string error_message(const Run& run, const NamedParameters& np)
{
  std::vector<int> unused;
  try
  {
    run(np, unused);
  }
  catch(const LS::Invalid_input_error& e)
  {
    return e.what();
  }
  return "no error";
}

// The settings given by name, as `--option name=value` gives them.
typedef std::initializer_list<std::pair<const char*, const char*> > Settings;

LS::Segmentation_options options_of(Settings settings)
{
  LS::Segmentation_options o;
  for(const auto& s : settings)
    LS::set_option(o, s.first, s.second);
  return o;
}

auto with(Settings settings) { return LP::segmentation_options(options_of(settings)); }

// The message of the Invalid_input_error that naming or using `settings` throws, or "no error".
template <typename Run>
std::string error_message(const Run& run, Settings settings)
{
  try
  {
    return error_message(run, with(settings));
  }
  catch(const LS::Invalid_input_error& e)
  {
    return e.what();
  }
}

// The default options with another simplification method.
LS::Segmentation_options simplified_by(LS::Simplification_method method)
{
  LS::Segmentation_options o;
  o.simplification_method = method;
  return o;
}

// Every id in 0..K-1 is used, and the points of one id are connected in the kNN graph.
void check_segments(const std::vector<Point>& points, const Result& r)
{
  REQUIRE(r.labels.size() == points.size());
  std::set<int> used(r.labels.begin(), r.labels.end());
  REQUIRE(!used.empty());
  CHECK(*used.begin() == 0);
  CHECK(std::size_t(*used.rbegin()) + 1 == r.segments);
  CHECK(used.size() == r.segments);
  const auto graph = LS::build_neighborhood_graph(points);
  std::vector<char> seen(points.size(), 0);
  std::set<int> started;
  for(std::size_t s = 0; s < points.size(); ++s)
  {
    if(seen[s])
      continue;
    // A second component of an id already met is a split segment.
    CHECK(started.insert(r.labels[s]).second);
    std::vector<std::size_t> stack(1, s);
    seen[s] = 1;
    while(!stack.empty())
    {
      const std::size_t i = stack.back();
      stack.pop_back();
      for(auto j : graph.neighbors(i))
        if(!seen[j] && r.labels[j] == r.labels[i])
        {
          seen[j] = 1;
          stack.push_back(j);
        }
    }
  }
}

} // namespace

TEST_CASE("End to end on clean samples: one part per sphere, bar and body", "[pipeline]")
{
  struct Expectation
  {
    LS::Sample_shape shape;
    std::size_t segments;
    double rand_index;
  };
  for(const Expectation& e : {Expectation{LS::Sample_shape::snowman, 3, 0.97},
                              Expectation{LS::Sample_shape::dumbbell, 3, 0.97},
                              Expectation{LS::Sample_shape::cup, 2, 0.97},
                              Expectation{LS::Sample_shape::sphere, 1, 1.},
                              Expectation{LS::Sample_shape::ellipsoid, 1, 1.}})
  {
    INFO(LS::to_string(e.shape));
    const auto cloud = LS::generate_sample_shape<K>(e.shape, 6000, 1);
    const Result r = segment(cloud.points);
    check_segments(cloud.points, r);
    CHECK(r.segments == e.segments);
    CHECK(LS::rand_index(r.labels, cloud.labels) >= e.rand_index);
    CHECK(r.report.normals_estimated);
  }
}

TEST_CASE("End to end with Gaussian noise of 0.5 % of the bounding-box diagonal", "[pipeline][noise]")
{
  for(LS::Sample_shape shape : {LS::Sample_shape::snowman, LS::Sample_shape::dumbbell})
  {
    INFO(LS::to_string(shape));
    const auto cloud = LS::generate_sample_shape<K>(shape, 6000, 1, 0.005);
    const Result r = segment(cloud.points);
    check_segments(cloud.points, r);
    CHECK(r.segments == 3);
    CHECK(LS::rand_index(r.labels, cloud.labels) >= 0.93);
  }
}

TEST_CASE("The report measures the noise: about 0.89 sigma per spacing at the median, 0.77 at the lower quartile, "
          "and near 0 on clean samples",
          "[pipeline][noise]")
{
  // A point and its 16 neighbors off their least-squares plane by Gaussian noise of standard
  // deviation sigma: 14 degrees of freedom of 17 remain, and the median of chi-square(14) is
  // 13.34, so the median RMS distance is sqrt(13.34 / 17) sigma = 0.886 sigma; its lower
  // quartile is 10.17, so sqrt(10.17 / 17) sigma = 0.773 sigma.
  const std::size_t n = 8000;
  struct Measured
  {
    double median, lower_quartile, spacing;
  };
  const auto measured = [&](double noise) {
    const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::sphere, n, 2, noise);
    const Result r = segment(cloud.points, 2);
    const LS::Neighborhood_graph graph = LS::build_neighborhood_graph(cloud.points);
    CHECK(r.report.lower_quartile_noise_level <= r.report.noise_level);
    return Measured{r.report.noise_level, r.report.lower_quartile_noise_level, graph.mean_spacing()};
  };
  const double diagonal = 2. * std::sqrt(3.); // of the unit sphere's box
  const Measured clean_sample = measured(0.);
  const double clean = clean_sample.median, spacing = clean_sample.spacing;
  double last = clean, last_quartile = clean_sample.lower_quartile;
  for(double sigma : {0.125, 0.25, 0.5, 1.})
  {
    INFO("sigma " << sigma << " spacings");
    const Measured noisy = measured(sigma * spacing / diagonal);
    const double expected = 0.886 * sigma * spacing / noisy.spacing;
    const double expected_quartile = 0.773 * sigma * spacing / noisy.spacing;
    // At a spacing of noise, the nearest neighbors found are those nearest the plane too: the
    // level still grows, but falls short.
    if(sigma < 1.)
    {
      CHECK(noisy.median == Approx(expected).epsilon(0.1));
      CHECK(noisy.lower_quartile == Approx(expected_quartile).epsilon(0.1));
    }
    else
    {
      CHECK(noisy.median < expected);
      CHECK(noisy.lower_quartile < expected_quartile);
    }
    CHECK(noisy.median > last);
    CHECK(noisy.lower_quartile > last_quartile);
    last = noisy.median;
    last_quartile = noisy.lower_quartile;
  }
  // Clean, only the curvature term: a paraboloid of curvature kappa over a disc of radius rho
  // is off its plane by kappa rho^2 / (4 sqrt(3)) RMS; with neighbors within rho = 2 spacings
  // and kappa = 1, at most 0.58 spacing^2, 0.58 spacing relative to the spacing.
  CHECK(clean < 0.58 * spacing);
  CHECK(clean < 0.886 * 0.125);
}

namespace {

// The generator's unit sphere, n points (seed 2), with Gaussian noise of `sigma` times the mean
// spacing of its clean sample.
std::vector<Point> noisy_sphere(std::size_t n, double sigma)
{
  const LS::Neighborhood_graph clean =
    LS::build_neighborhood_graph(LS::generate_sample_shape<K>(LS::Sample_shape::sphere, n, 2).points);
  const double diagonal = 2. * std::sqrt(3.); // of the unit sphere's box
  return LS::generate_sample_shape<K>(LS::Sample_shape::sphere, n, 2, sigma * clean.mean_spacing() / diagonal).points;
}

} // namespace

TEST_CASE("Smoothing repeats until the noise measured on the smoothed points is at most half the level, what "
          "clean samples read, at most three passes; a clean cloud is not smoothed",
          "[pipeline][noise]")
{
  const LS::Segmentation_options defaults;
  const double level = *defaults.smoothing_noise_level;
  const auto passes = [&](double sigma, const LS::Segmentation_options& options) {
    const Result r = segment(noisy_sphere(8000, sigma), 2, options);
    CHECK(r.report.smoothed == (r.report.smoothing_passes > 0));
    if(!r.report.smoothed)
      CHECK(r.report.smoothed_noise_level == r.report.noise_level);
    else if(r.report.smoothing_passes < 3)
      CHECK(r.report.smoothed_noise_level <= level / 2.);
    return r.report.smoothing_passes;
  };
  CHECK(passes(0., defaults) == 0);
  std::size_t last = 0;
  for(double sigma : {0.25, 0.5, 1.})
  {
    INFO("sigma " << sigma << " spacings");
    const std::size_t p = passes(sigma, defaults);
    CHECK(p >= 1);
    CHECK(p <= 3);
    CHECK(p >= last);
    last = p;
  }
  CHECK(last > 1); // a spacing of noise is not smoothed away in one pass
  LS::Segmentation_options never;
  never.smoothing_noise_level.reset();
  CHECK(passes(1., never) == 0);
  LS::Segmentation_options above_any;
  above_any.smoothing_noise_level = 10.;
  CHECK(passes(1., above_any) == 0);
}

TEST_CASE("Smoothing starts only when the quietest quarter of the neighborhoods is noisy: the thin top of a "
          "sparse table is not smoothed",
          "[pipeline][noise]")
{
  // At 2,000 points the top's two sides, 0.1 apart, share neighborhoods: their points lie off
  // any one plane by half the thickness. The legs and the rest of the top read clean.
  const auto table = LS::generate_sample_shape<K>(LS::Sample_shape::table, 2000, 1);
  const LS::Segmentation_options defaults;
  const Result r = segment(table.points, 5, defaults);
  CHECK(r.report.noise_level > *defaults.smoothing_noise_level);
  CHECK(r.report.lower_quartile_noise_level < *defaults.smoothing_noise_level);
  CHECK(r.report.smoothing_passes == 0);
  CHECK_FALSE(r.report.smoothed);
  CHECK(r.segments == 5);
  // Smoothed anyway (a level of 0), the top's two sides are drawn together and its parts blur.
  LS::Segmentation_options always;
  always.smoothing_noise_level = 0.;
  const Result worn = segment(table.points, 5, always);
  CHECK(worn.report.smoothing_passes == 3);
  CHECK(LS::rand_index(r.labels, table.labels) > LS::rand_index(worn.labels, table.labels));
  // Noise on the same table raises the quiet quarter too, and it is smoothed.
  const auto noisy = LS::generate_sample_shape<K>(LS::Sample_shape::table, 2000, 1, 0.01);
  const Result rn = segment(noisy.points, 2, defaults);
  CHECK(rn.report.lower_quartile_noise_level > *defaults.smoothing_noise_level);
  CHECK(rn.report.smoothing_passes >= 1);
}

TEST_CASE("On a smoothed cloud the normals take neighbors in proportion to the noise", "[pipeline][noise]")
{
  const auto sphere = [](double sigma) { return noisy_sphere(8000, sigma); };
  const LS::Segmentation_options defaults;
  const double level = *defaults.smoothing_noise_level;
  // Clean, the jets take the graph's 16 neighbors.
  CHECK(segment(sphere(0.), 2).report.normal_neighbors == 16);
  std::size_t last = 16;
  for(double sigma : {0.25, 0.5, 1.})
  {
    INFO("sigma " << sigma << " spacings");
    const Result r = segment(sphere(sigma), 2);
    REQUIRE(r.report.smoothed);
    // 16 neighbors at the level, in proportion to the noise measured before smoothing.
    const double ratio = r.report.noise_level / level;
    CHECK(double(r.report.normal_neighbors) == Approx(std::round(16. * ratio)).margin(0.5));
    CHECK(r.report.normal_neighbors > last);
    last = r.report.normal_neighbors;
  }
  // A number given is used as it is, and a cloud that is not smoothed keeps the graph's.
  LS::Segmentation_options given;
  given.number_of_normal_neighbors = 20;
  CHECK(segment(sphere(1.), 2, given).report.normal_neighbors == 20);
  LS::Segmentation_options never;
  never.smoothing_noise_level.reset();
  CHECK(segment(sphere(1.), 2, never).report.normal_neighbors == 16);
  // A small cloud: the neighbors are at most all the other points.
  const auto small = LS::generate_sample_shape<K>(LS::Sample_shape::sphere, 60, 1, 0.08);
  const Result r = segment(small.points);
  REQUIRE(r.report.smoothed);
  CHECK(r.report.normal_neighbors == 59);
  CHECK(std::count(r.labels.begin(), r.labels.end(), -1) == 0);
}

TEST_CASE("On a smoothed cloud a convex border of stage 4 may hold twice the concave relations", "[pipeline][noise]")
{
  const auto sphere = [](double sigma) { return noisy_sphere(8000, sigma); };
  const double tolerance = LS::Sdf_merging_options().maximum_concave_per_convex;
  REQUIRE(tolerance > 0.);
  // Clean, stage 4 takes the setting as it is; smoothed, twice it.
  const Result clean = segment(sphere(0.), 4);
  REQUIRE_FALSE(clean.report.smoothed);
  CHECK(clean.report.concave_per_convex == tolerance);
  const Result noisy = segment(sphere(0.5), 4);
  REQUIRE(noisy.report.smoothed);
  CHECK(noisy.report.concave_per_convex == 2. * tolerance);
  // A setting of its own is doubled too, up to every relation, and not when smoothing is off.
  LS::Segmentation_options given;
  given.sdf_merging.maximum_concave_per_convex = 0.3;
  CHECK(segment(sphere(0.5), 4, given).report.concave_per_convex == 0.6);
  given.sdf_merging.maximum_concave_per_convex = 0.7;
  CHECK(segment(sphere(0.5), 4, given).report.concave_per_convex == 1.);
  LS::Segmentation_options never;
  never.smoothing_noise_level.reset();
  CHECK(segment(sphere(0.5), 4, never).report.concave_per_convex == tolerance);
}

TEST_CASE("Noise does not read as relief: with the widened normals the noisy table and C shape keep their parts",
          "[pipeline][noise]")
{
  // Normals fitted over the graph's 16 neighbors on noisy points tilt from neighbor to
  // neighbor, and the tilts read as concave and convex relations that cut smooth parts into
  // patches. Noise of 1 % of the diagonal, 6,000 points. On a smoothed cloud stage 4 also
  // joins patches across convex creases with twice the concave relations of a clean cloud's
  // (on the table, most of those that 16 neighbors cut); at a clean cloud's tolerance the
  // comparison shows what the normals alone do.
  LS::Segmentation_options clean_tolerance;
  clean_tolerance.sdf_merging.maximum_concave_per_convex = LS::Sdf_merging_options().maximum_concave_per_convex / 2.;
  LS::Segmentation_options fixed = clean_tolerance;
  fixed.number_of_normal_neighbors = 16;
  const auto noisy = [](LS::Sample_shape shape) { return LS::generate_sample_shape<K>(shape, 6000, 1, 0.01); };
  for(LS::Sample_shape shape : {LS::Sample_shape::table, LS::Sample_shape::c_shape})
  {
    INFO(LS::to_string(shape));
    const auto cloud = noisy(shape);
    const Result widened = segment(cloud.points);
    CHECK(widened.report.normal_neighbors > 16);
    check_segments(cloud.points, widened);
    CHECK(LS::rand_index(widened.labels, cloud.labels) >= 0.85);
    const Result widened_alone = segment(cloud.points, 5, clean_tolerance);
    const Result narrow = segment(cloud.points, 5, fixed);
    REQUIRE(narrow.report.concave_per_convex == LS::Sdf_merging_options().maximum_concave_per_convex);
    CHECK(narrow.report.normal_neighbors == 16);
    CHECK(LS::rand_index(widened_alone.labels, cloud.labels) > LS::rand_index(narrow.labels, cloud.labels) + 0.1);
    CHECK(widened_alone.segments < narrow.segments);
  }
  // Shapes that 16 neighbors already keep whole are kept whole. (The noisy cup falls into
  // patches with 16 neighbors and with the widened ones alike. Neighbors growing as the square
  // of the noise, about 200 here, keep it whole, but on the Princeton models they reach across
  // thin walls and lose more than they gain.)
  for(LS::Sample_shape shape : {LS::Sample_shape::snowman, LS::Sample_shape::dumbbell, LS::Sample_shape::torus})
  {
    INFO(LS::to_string(shape));
    const auto cloud = noisy(shape);
    const Result widened = segment(cloud.points);
    CHECK(widened.segments == std::size_t(cloud.number_of_parts));
    CHECK(LS::rand_index(widened.labels, cloud.labels) >= 0.95);
  }
}

// Stray points far from the surface have their neighbors on several parts. With
// `stray_distance`, they are set apart before the stages, get the label of their nearest surface
// point, and the surface keeps its clean labels.
TEST_CASE("Stray points far from the surface are set apart and take their nearest point's label; a clean "
          "cloud loses none",
          "[pipeline][scan]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::table, 6000, 1);
  const std::size_t n = cloud.points.size();
  const LS::Segmentation_options setting; // stray_distance = 5 by default
  REQUIRE(setting.stray_distance);
  LS::Segmentation_options keep_all;
  keep_all.stray_distance.reset();
  const Result clean = segment(cloud.points, 5, keep_all);
  const Result clean_set = segment(cloud.points, 5, setting);
  CHECK(clean_set.report.stray_points == 0);
  CHECK(clean_set.labels == clean.labels);

  // Isolated stray points, 0.5 % of the cloud, uniform around the shape where it is 10
  // spacings or more (twice the setting) from every surface point and every other stray point,
  // with the nearest surface point of each. (Stray points close enough together to be each
  // other's neighbors are a sparse surface of their own, and are kept.)
  std::vector<Point> points = cloud.points;
  const CGAL::Bbox_3 box = CGAL::bbox_3(points.begin(), points.end());
  const double spacing = LS::build_neighborhood_graph(cloud.points).mean_spacing();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0., 1.);
  std::vector<std::size_t> nearest_surface;
  for(std::size_t tries = 0; nearest_surface.size() < n / 200 && tries < 100000; ++tries)
  {
    // In the box twice the bounding box's size, around it.
    const auto draw = [&](double lo, double hi) { return lo + (2. * u(rng) - 0.5) * (hi - lo); };
    const Point p(draw(box.xmin(), box.xmax()), draw(box.ymin(), box.ymax()), draw(box.zmin(), box.zmax()));
    const auto far_from = [&](std::size_t begin, std::size_t end, std::size_t& nearest) {
      for(std::size_t i = begin; i < end; ++i)
        if(CGAL::squared_distance(p, points[i]) < CGAL::squared_distance(p, points[nearest]))
          nearest = i;
      return CGAL::squared_distance(p, points[nearest]) > CGAL::square(10. * spacing);
    };
    std::size_t nearest = 0, nearest_stray = n;
    if(far_from(1, n, nearest) && (points.size() == n || far_from(n, points.size(), nearest_stray)))
    {
      points.push_back(p);
      nearest_surface.push_back(nearest);
    }
  }
  REQUIRE(nearest_surface.size() == n / 200);

  const Result with_strays = segment<CGAL::Sequential_tag>(points, 5, setting);
  check_segments(points, with_strays);
  CHECK(with_strays.report.stray_points == nearest_surface.size());
  CHECK(with_strays.report.working_points == n);
  for(std::size_t s = 0; s < nearest_surface.size(); ++s)
    CHECK(with_strays.labels[n + s] == with_strays.labels[nearest_surface[s]]);
  const std::vector<int> surface(with_strays.labels.begin(), with_strays.labels.begin() + std::ptrdiff_t(n));
  CHECK(LS::rand_index(surface, clean.labels) >= 0.99);
  // The same labels whatever the thread count.
  CHECK(segment(points, 5, setting).labels == with_strays.labels);
}

// A stray point a few spacings off the surface has its k neighbors near enough for
// CGAL::remove_outliers(), but its nearest neighbor is farther than its neighbors' own k-th
// nearest typically are: it lies beyond the reach of their neighborhoods, which a sample of the
// surface almost never does.
TEST_CASE("Stray points near the surface, beyond the reach of their neighbors' neighborhoods, are set apart "
          "too and take their nearest point's label",
          "[pipeline][scan]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::table, 6000, 1);
  const std::size_t n = cloud.points.size();
  const double spacing = LS::build_neighborhood_graph(cloud.points).mean_spacing();
  LS::Segmentation_options keep_all;
  keep_all.stray_distance.reset();
  const Result clean = segment(cloud.points, 5, keep_all);

  // Stray points twice the mean spacing above the table's top, 10 spacings or more apart: well
  // within the distance of stray_distance (5 mean spacings, RMS over the neighbors).
  std::vector<Point> points = cloud.points;
  double top = -std::numeric_limits<double>::infinity();
  for(const Point& p : cloud.points)
    top = (std::max)(top, p.z());
  std::vector<std::size_t> below;
  for(std::size_t i = 0; i < n && below.size() < 5; ++i)
  {
    if(cloud.points[i].z() < top - 0.1 * spacing)
      continue;
    const Point p = cloud.points[i] + Vector(0., 0., 2. * spacing);
    bool apart = true;
    for(std::size_t s = n; s < points.size(); ++s)
      apart = apart && CGAL::squared_distance(p, points[s]) > CGAL::square(10. * spacing);
    if(apart)
    {
      points.push_back(p);
      below.push_back(i);
    }
  }
  REQUIRE(below.size() == 5);
  // CGAL::remove_outliers() alone keeps them all.
  {
    std::vector<Point> copy = points;
    const double average = CGAL::compute_average_spacing<CGAL::Sequential_tag>(copy, 16);
    const auto first_removed = CGAL::remove_outliers<CGAL::Sequential_tag>(
      copy, 16, CGAL::parameters::threshold_percent(10.).threshold_distance(5. * average));
    CHECK(first_removed == copy.end());
  }

  const Result with_strays = segment(points);
  check_segments(points, with_strays);
  CHECK(with_strays.report.stray_points == below.size());
  CHECK(with_strays.report.working_points == n);
  for(std::size_t s = 0; s < below.size(); ++s)
  {
    // The nearest surface point of a stray point is the one it was raised from, or as near.
    std::size_t nearest = 0;
    for(std::size_t i = 1; i < n; ++i)
      if(CGAL::squared_distance(points[n + s], points[i]) < CGAL::squared_distance(points[n + s], points[nearest]))
        nearest = i;
    CHECK(with_strays.labels[n + s] == with_strays.labels[nearest]);
  }
  const std::vector<int> surface(with_strays.labels.begin(), with_strays.labels.begin() + std::ptrdiff_t(n));
  CHECK(surface == clean.labels);
}

TEST_CASE("Scans: one-sided views, large empty regions and viewpoints inside the shape are labelled; "
          "a viewpoint that is not finite is an error",
          "[pipeline][scan][bad_input]")
{
  const auto run = [](const std::vector<Point>& points, const std::optional<Point>& viewpoint) {
    Result r;
    std::vector<std::size_t> indices(points.size());
    std::iota(indices.begin(), indices.end(), std::size_t(0));
    r.labels.assign(points.size(), -1);
    r.segments = LS::segment_point_set(
      indices, CGAL::make_property_map(r.labels),
      LP::combine(CGAL::parameters::point_map(CGAL::make_property_map(const_cast<std::vector<Point>&>(points))),
                  LP::segmentation_report(&r.report), LP::viewpoint(viewpoint)));
    return r;
  };
  const Point eye(2.5, -1.5, 1.6);
  LS::Scan_options<K> options;
  options.viewpoints = {eye};
  // One side only, from the scanner's position or without it.
  options.resolution = 100;
  const auto one_side = LS::scan_sample_shape(LS::Sample_shape::snowman, options, 1);
  for(const std::optional<Point>& viewpoint : {std::optional<Point>(eye), std::optional<Point>()})
  {
    const Result r = run(one_side.points, viewpoint);
    check_segments(one_side.points, r);
    CHECK(r.report.normals_estimated);
  }
  // A coarse scan of the table from below its top: the top's underside, the legs' inner sides
  // and nothing between them.
  options.viewpoints = {Point(0.3, -0.2, -1.5)};
  options.resolution = 60;
  const auto sparse = LS::scan_sample_shape(LS::Sample_shape::table, options, 2);
  check_segments(sparse.points, run(sparse.points, options.viewpoints.front()));
  // A viewpoint inside the shape turns every normal inward: a valid labelling of an inside-out
  // surface, whose quality is not promised.
  const auto sphere = LS::generate_sample_shape<K>(LS::Sample_shape::sphere, 3000, 1);
  check_segments(sphere.points, run(sphere.points, Point(0., 0., 0.)));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CGAL::Point_set_3<Point> set;
  for(const Point& p : sphere.points)
    set.insert(p);
  auto untouched = set.add_property_map<int>("label", -7).first;
  CHECK_THROWS_WITH(LS::segment_point_set(set, untouched, LP::viewpoint(Point(nan, 0., 0.))),
                    Catch::Contains("the viewpoint") && Catch::Contains("is not finite"));
  CHECK(std::all_of(set.begin(), set.end(), [&](auto i) { return untouched[i] == -7; }));
}

// The table's box top is one part across its sharp convex edges (the minima rule), its legs
// meet it at concave creases; a torus and a C shape (a tube with flat caps) are one part.
TEST_CASE("End to end: the table is its top and four legs; a torus and a C shape are one part",
          "[pipeline]")
{
  const auto table = LS::generate_sample_shape<K>(LS::Sample_shape::table, 6000, 1);
  const Result t = segment(table.points);
  check_segments(table.points, t);
  CHECK(t.segments == 5);
  CHECK(LS::rand_index(t.labels, table.labels) >= 0.97);
  // The C shape's best cut, across its middle, is short against the tube's length: on several
  // samplings it is kept whole because it is no neck (the splitting's neck rule).
  const std::pair<LS::Sample_shape, unsigned int> whole[] = {{LS::Sample_shape::torus, 1u},
                                                             {LS::Sample_shape::c_shape, 1u},
                                                             {LS::Sample_shape::c_shape, 2u},
                                                             {LS::Sample_shape::c_shape, 3u}};
  for(const auto& shape_seed : whole)
  {
    INFO(LS::to_string(shape_seed.first) << ", seed " << shape_seed.second);
    const auto cloud = LS::generate_sample_shape<K>(shape_seed.first, 6000, shape_seed.second);
    CHECK(segment(cloud.points).segments == 1);
  }
}

TEST_CASE("Every stage can be the last one; each later stage has at most as many regions", "[pipeline]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::snowman, 4000, 2);
  std::size_t previous = std::numeric_limits<std::size_t>::max();
  for(int stage = 2; stage <= 5; ++stage)
  {
    const Result r = segment(cloud.points, stage);
    INFO("stage " << stage);
    CHECK(r.segments == r.report.regions[std::size_t(stage)]);
    CHECK(r.segments <= previous);
    CHECK(*std::min_element(r.labels.begin(), r.labels.end()) == 0);
    previous = r.segments;
  }
}

TEST_CASE("Every setting has a name: values print and parse back, bad names and values are errors naming them",
          "[pipeline][options]")
{
  const std::vector<std::string> names = LS::option_names();
  REQUIRE(!names.empty());
  CHECK(std::set<std::string>(names.begin(), names.end()).size() == names.size());
  const LS::Segmentation_options defaults;
  LS::Segmentation_options o;
  for(const std::string& name : names)
  {
    INFO(name);
    const std::string text = LS::option_value(defaults, name);
    LS::set_option(o, name, text);
    CHECK(LS::option_value(o, name) == text);
  }
  // A setting set by name is the member of that name.
  LS::set_option(o, "graph_cut.smoothness", "2.5");
  CHECK(o.graph_cut.smoothness == 2.5);
  LS::set_option(o, "splitting.enabled", "false");
  CHECK_FALSE(o.splitting.enabled);
  LS::set_option(o, "graph_cut.minimum_segment_size", "40");
  CHECK(o.graph_cut.minimum_segment_size == std::size_t(40));
  LS::set_option(o, "graph_cut.minimum_segment_size", "none");
  CHECK_FALSE(o.graph_cut.minimum_segment_size.has_value());
  LS::set_option(o, "features.normalization", "mean_spacing");
  CHECK(o.features.normalization == LS::Relation_normalization::mean_spacing);
  LS::set_option(o, "weak_cut_merging.minimum_normalized_cut", "inf");
  CHECK(std::isinf(o.weak_cut_merging.minimum_normalized_cut));
  // Errors name the setting, or say the name is unknown.
  CHECK_THROWS_WITH(LS::set_option(o, "graph_cut.smoothnes", "2"), Catch::Contains("unknown option 'graph_cut.smoothnes'"));
  CHECK_THROWS_WITH(LS::option_value(o, "no_such_setting"), Catch::Contains("unknown option"));
  for(const char* bad : {"", "two", "2x", "nan"})
    CHECK_THROWS_WITH(LS::set_option(o, "graph_cut.smoothness", bad), Catch::Contains("graph_cut.smoothness"));
  for(const char* bad : {"-1", "1.5", "+2", "many"})
    CHECK_THROWS_WITH(LS::set_option(o, "graph_cut.rounds", bad), Catch::Contains("graph_cut.rounds"));
  CHECK_THROWS_WITH(LS::set_option(o, "splitting.enabled", "yes"), Catch::Contains("splitting.enabled"));
  CHECK_THROWS_WITH(LS::set_option(o, "features.normalization", "by_density"),
                    Catch::Contains("features.normalization") && Catch::Contains("mean_spacing"));
}

TEST_CASE("Granularity: lower values give fewer segments, higher values more; 0.5 is the defaults",
          "[pipeline][granularity]")
{
  const std::array<double, 5> levels = {{0., 0.25, 0.5, 0.75, 1.}};
  const std::array<LS::Sample_shape, 8> shapes = {
    {LS::Sample_shape::sphere, LS::Sample_shape::ellipsoid, LS::Sample_shape::torus, LS::Sample_shape::c_shape,
     LS::Sample_shape::table, LS::Sample_shape::snowman, LS::Sample_shape::dumbbell, LS::Sample_shape::cup}};
  std::array<double, 5> mean{};
  for(LS::Sample_shape shape : shapes)
  {
    const Shape_run run(shape, 4000, 2);
    std::vector<int> defaults, labels;
    run(with({}), defaults);
    for(std::size_t l = 0; l < levels.size(); ++l)
    {
      const std::size_t K = run(LP::granularity(levels[l]), labels);
      INFO(LS::to_string(shape) << " at granularity " << levels[l] << ": " << K << " segments");
      if(levels[l] == 0.5)
        CHECK(labels == defaults);
      mean[l] += double(K) / double(shapes.size());
    }
  }
  for(std::size_t l = 0; l + 1 < levels.size(); ++l)
  {
    INFO("mean segments " << mean[l] << " at " << levels[l] << ", " << mean[l + 1] << " at " << levels[l + 1]);
    CHECK(mean[l] <= mean[l + 1]);
  }
  CHECK(mean.front() < mean[2]);
  CHECK(mean[2] < mean.back());
  // Outside [0, 1] it is an error that names it.
  const Shape_run run(LS::Sample_shape::sphere, 1000, 1);
  for(double bad : {-0.1, 1.5, std::numeric_limits<double>::quiet_NaN()})
    CHECK_THAT(error_message(run, LP::granularity(bad)), Catch::Contains("granularity"));
}

TEST_CASE("Labels are identical with one thread and with all threads, and across runs", "[pipeline][determinism]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::cup, 5000, 3);
  const Result a = segment<CGAL::Sequential_tag>(cloud.points);
  const Result b = segment<CGAL::Parallel_if_available_tag>(cloud.points);
  const Result c = segment<CGAL::Parallel_if_available_tag>(cloud.points);
  CHECK(a.labels == b.labels);
  CHECK(b.labels == c.labels);
  // The smoothing of noisy clouds (CGAL::jet_smooth_point_set()) too.
  const auto noisy = LS::generate_sample_shape<K>(LS::Sample_shape::snowman, 5000, 2, 0.005);
  LS::Segmentation_options smoothing;
  smoothing.smoothing_noise_level = 0.;
  const Result d = segment<CGAL::Sequential_tag>(noisy.points, 5, smoothing);
  const Result e = segment<CGAL::Parallel_if_available_tag>(noisy.points, 5, smoothing);
  REQUIRE(d.report.smoothed);
  CHECK(d.labels == e.labels);
}

TEST_CASE("The public stages chained by hand give segment_point_set()'s labels", "[pipeline][api]")
{
  // Every generator shape, at the defaults and at another granularity, whose options reach
  // each stage through Segmentation_options. The shapes are far from the origin, so both paths
  // work in the frame of the neighborhood graph.
  const CGAL::Aff_transformation_3<K> far_away(CGAL::TRANSLATION, Vector(1e6, -2e6, 5e5));
  for(const LS::Sample_shape shape : LS::all_sample_shapes())
    for(const double granularity : {0.5, 0.8})
      for(const bool moved : {false, true})
      {
        INFO(LS::to_string(shape) << " at granularity " << granularity << (moved ? ", moved by 1e6" : ""));
        const auto cloud = LS::generate_sample_shape<K>(shape, 3000, 5);
        CGAL::Point_set_3<Point> points;
        points.add_normal_map();
        for(std::size_t i = 0; i < cloud.points.size(); ++i)
          points.insert(moved ? far_away(cloud.points[i]) : cloud.points[i], cloud.normals[i]);
        // segment_point_set() also sets stray points apart and smooths a noisy cloud before
        // the stages (the clean table and cup read as noisy at 3000 points: their thin legs and
        // wall put both sides in one neighborhood); the example chains the stages alone.
        LS::Segmentation_options scan_handling_off;
        scan_handling_off.smoothing_noise_level.reset();
        scan_handling_off.stray_distance.reset();
        LS::Segmentation_options options = scan_handling_off;
        LS::apply_granularity(options, granularity);
        std::vector<std::size_t> whole(points.size());
        const std::size_t K_whole =
          LS::segment_point_set(points, CGAL::make_property_map(whole),
                                LP::combine(LP::granularity(granularity), LP::segmentation_options(scan_handling_off)));
        const std::vector<std::size_t> by_hand = segment_stage_by_stage(points, options);
        CHECK(by_hand == whole);
        // The shapes of several parts have borders to place.
        if(std::set<int>(cloud.labels.begin(), cloud.labels.end()).size() > 1)
          CHECK(K_whole > 1);
      }
}

TEST_CASE("Any CGAL kernel: exact constructions, float coordinates; the labels are those of the same "
          "coordinates as doubles",
          "[pipeline][kernel]")
{
  typedef CGAL::Simple_cartesian<float> Float_kernel;
  typedef CGAL::Exact_predicates_exact_constructions_kernel Exact_kernel;
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::table, 3000, 6);
  const std::size_t n = cloud.points.size();
  std::vector<std::size_t> indices(n);
  std::iota(indices.begin(), indices.end(), std::size_t(0));

  std::vector<Float_kernel::Point_3> floats;
  std::vector<Point> rounded;
  for(const Point& p : cloud.points)
  {
    floats.emplace_back(float(p.x()), float(p.y()), float(p.z()));
    rounded.emplace_back(double(floats.back().x()), double(floats.back().y()), double(floats.back().z()));
  }
  std::vector<int> from_floats(n, -1);
  LS::segment_point_set(indices, CGAL::make_property_map(from_floats),
                        CGAL::parameters::point_map(CGAL::make_property_map(floats)));
  const Result base = segment(rounded);
  CHECK(base.segments > 1);
  CHECK(from_floats == base.labels);

  // A Point_set_3 of the exact kernel, with normals estimated into its map of exact vectors.
  CGAL::Point_set_3<Exact_kernel::Point_3> exact;
  for(const Point& p : cloud.points)
    exact.insert(Exact_kernel::Point_3(p.x(), p.y(), p.z()));
  std::vector<int> from_exact(n, -1);
  LS::segment_point_set(exact, CGAL::make_property_map(from_exact));
  CHECK(from_exact == segment(cloud.points).labels);
  LS::estimate_normals(exact);
  REQUIRE(exact.has_normal_map());
  CHECK(CGAL::to_double(exact.normal(*exact.begin()).squared_length()) == Approx(1.));
}

TEST_CASE("Translating, scaling or rotating the input leaves the segmentation unchanged", "[pipeline][invariance]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::dumbbell, 5000, 4);
  const Result base = segment(cloud.points);
  const double c = std::cos(0.7), s = std::sin(0.7);
  const std::vector<CGAL::Aff_transformation_3<K> > transforms = {
    CGAL::Aff_transformation_3<K>(CGAL::TRANSLATION, Vector(100., -50., 20.)),
    CGAL::Aff_transformation_3<K>(CGAL::SCALING, 1000.),
    CGAL::Aff_transformation_3<K>(CGAL::SCALING, 0.001),
    CGAL::Aff_transformation_3<K>(c, -s, 0., s, c, 0., 0., 0., 1.)};
  for(const auto& t : transforms)
  {
    std::vector<Point> moved;
    for(const Point& p : cloud.points)
      moved.push_back(t(p));
    const Result r = segment(moved);
    CHECK(r.segments == base.segments);
    CHECK(LS::rand_index(r.labels, base.labels) > 0.99);
  }
}

TEST_CASE("The callback reports progress in [0,1]; returning false stops and leaves the output untouched",
          "[pipeline][cancel]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::snowman, 3000, 1);
  CGAL::Point_set_3<Point> ps;
  for(const Point& p : cloud.points)
    ps.insert(p);
  auto label = ps.add_property_map<int>("label", -7).first;
  for(double stop_at : {0.0, 0.2, 0.45, 0.95})
  {
    double last = -1.;
    bool monotone = true;
    const std::function<bool(double)> callback = [&](double t) {
      monotone = monotone && t >= last && t >= 0. && t <= 1.;
      last = t;
      return t < stop_at;
    };
    const std::size_t K_segments = LS::segment_point_set(ps, label, LP::callback(callback));
    INFO("stop at " << stop_at);
    CHECK(K_segments == 0);
    CHECK(monotone);
    for(auto idx : ps)
      CHECK(label[idx] == -7);
  }
  // Without stopping, the last advancement reported is 1 and every point gets a label.
  double last = 0.;
  const std::size_t K_segments =
    LS::segment_point_set(ps, label, LP::callback(std::function<bool(double)>([&](double t) {
                            last = t;
                            return true;
                          })));
  CHECK(K_segments > 0);
  CHECK(last == 1.);
  for(auto idx : ps)
    CHECK(label[idx] >= 0);
}

TEST_CASE("Duplicates share labels, every input point is labelled, bad input names the problem", "[pipeline][bad_input]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::dumbbell, 3000, 5);
  std::vector<Point> pts = cloud.points;
  for(std::size_t i = 0; i < 500; ++i)
    pts.push_back(cloud.points[i * 3]);
  const Result r = segment(pts);
  for(std::size_t i = 0; i < 500; ++i)
    CHECK(r.labels[3000 + i] == r.labels[i * 3]);
  CHECK(std::count(r.labels.begin(), r.labels.end(), -1) == 0);
  CHECK(r.report.distinct_points == 3000);

  const auto message_of = [](const std::vector<Point>& input) -> std::string {
    try
    {
      segment(input);
    }
    catch(const LS::Invalid_input_error& e)
    {
      return e.what();
    }
    return "no error";
  };
  CHECK(message_of({}).find("empty") != std::string::npos);
  CHECK(message_of(std::vector<Point>(50, Point(1, 1, 1))).find("distinct points") != std::string::npos);
  std::vector<Point> with_nan = cloud.points;
  with_nan[10] = Point(0., std::numeric_limits<double>::quiet_NaN(), 0.);
  CHECK(message_of(with_nan).find("point 10") != std::string::npos);

  // A zero normal in a given normal map is an error, not a silent NaN.
  CGAL::Point_set_3<Point> ps;
  ps.add_normal_map();
  for(std::size_t i = 0; i < cloud.points.size(); ++i)
    ps.insert(cloud.points[i], cloud.normals[i]);
  ps.normal(*(ps.begin() + 5)) = CGAL::NULL_VECTOR;
  auto label = ps.add_property_map<int>("label", -1).first;
  CHECK_THROWS_WITH(LS::segment_point_set(ps, label), Catch::Contains("normal of point 5 is zero"));
  for(auto idx : ps)
    CHECK(label[idx] == -1);
}

TEST_CASE("The graph cut's options reach it; bad values name the option", "[pipeline][stage5]")
{
  const Shape_run run(LS::Sample_shape::snowman, 4000, 3);
  std::vector<int> labels;
  const std::size_t K_default = run(with({}), labels);
  REQUIRE(K_default == 3);
  std::vector<std::size_t> count(K_default, 0);
  for(int l : labels)
    ++count[std::size_t(l)];
  const std::size_t smallest = *std::min_element(count.begin(), count.end());
  // A minimum segment size above the smallest segment gives that segment to a neighbor.
  std::vector<int> fewer;
  const std::string above = std::to_string(smallest + 1);
  CHECK(run(with({{"graph_cut.minimum_segment_size", above.c_str()}}), fewer) == K_default - 1);
  CHECK(std::count(fewer.begin(), fewer.end(), -1) == 0);

  const auto message_of = [&](Settings settings) { return error_message(run, settings); };
  CHECK_THAT(message_of({{"graph_cut.band_rings", "-1"}}), Catch::Contains("graph_cut.band_rings"));
  CHECK_THAT(message_of({{"graph_cut.smoothness", "-1"}}), Catch::Contains("graph_cut.smoothness"));
  CHECK_THAT(message_of({{"graph_cut.concavity_scale", "0"}}), Catch::Contains("graph_cut.concavity_scale"));
  CHECK_THAT(message_of({{"graph_cut.data_cap", "nan"}}), Catch::Contains("graph_cut.data_cap"));
  CHECK_THAT(message_of({{"graph_cut.minimum_segment_size", "-5"}}), Catch::Contains("graph_cut.minimum_segment_size"));
  CHECK_THAT(message_of({{"graph_cut.sdf_weight", "-1"}}), Catch::Contains("graph_cut.sdf_weight"));
  CHECK_THAT(message_of({{"graph_cut.sdf_ratio", "1"}}), Catch::Contains("graph_cut.sdf_ratio"));
  CHECK_THAT(message_of({{"graph_cut.sdf_ratio", "inf"}}), Catch::Contains("graph_cut.sdf_ratio"));
  CHECK_THAT(message_of({{"graph_cut.rounds", "0"}}), Catch::Contains("graph_cut.rounds"));
}

namespace {

// Stages 0 and 1 on a generated shape, for the stage-5 building blocks.
struct Stages_01
{
  std::vector<LS::internal::Point> points;
  std::vector<int> truth;
  LS::Neighborhood_graph graph;
  std::vector<LS::internal::Vector> normals;
  LS::Concave_convex_features features;
};

// Stages 0 and 1 on `n` samples of `shape`, less the samples within `hole_radius` of a point of
// `holes`.
Stages_01 stages_01(LS::Sample_shape shape, std::size_t n, const std::vector<K::Point_3>& holes = {},
                    double hole_radius = 0.)
{
  namespace LI = LS::internal;
  Stages_01 s;
  const auto cloud = LS::generate_sample_shape<K>(shape, n, 1);
  for(std::size_t i = 0; i < cloud.points.size(); ++i)
  {
    const bool in_hole = std::any_of(holes.begin(), holes.end(), [&](const K::Point_3& h) {
      return CGAL::squared_distance(cloud.points[i], h) < hole_radius * hole_radius;
    });
    if(in_hole)
      continue;
    s.points.push_back(LI::to_internal_point(cloud.points[i]));
    s.truth.push_back(cloud.labels[i]);
  }
  s.graph = LI::build_neighborhood_graph<CGAL::Sequential_tag>(s.points, 16);
  LI::estimate_normals<CGAL::Sequential_tag>(s.graph, 16, s.normals);
  s.features = LI::compute_features<CGAL::Sequential_tag>(s.graph, s.normals, LS::Concave_convex_options());
  return s;
}

// The number of distinct segments of a labelling.
std::size_t segment_count(const std::vector<std::size_t>& labels)
{
  return std::set<std::size_t>(labels.begin(), labels.end()).size();
}

// Part regions (`Region_kind::unclassified`), one per label `0..max`.
LS::Regions part_regions(std::vector<std::size_t> labels)
{
  LS::Regions regions;
  regions.region_kind.assign(LS::internal::number_of_ids(labels), LS::Region_kind::unclassified);
  regions.region_of_point = std::move(labels);
  return regions;
}

// The C shape in two part regions split across the tube at y = 0 (label 1 where y > 0).
LS::Regions halves_at_y0(const Stages_01& c)
{
  std::vector<std::size_t> labels(c.points.size());
  for(std::size_t i = 0; i < labels.size(); ++i)
    labels[i] = c.points[i].y() > 0. ? 1 : 0;
  return part_regions(std::move(labels));
}

// Shape diameters of two thicknesses: 0.1 on the points of part 0, `ratio` times that on the others.
std::vector<double> two_thickness_sdf(const std::vector<std::size_t>& halves, double ratio)
{
  std::vector<double> sdf(halves.size());
  for(std::size_t i = 0; i < halves.size(); ++i)
    sdf[i] = halves[i] ? 0.1 * ratio : 0.1;
  return sdf;
}

// The settings of stage 5's rounds that refine_segments() reads.
LS::Segmentation_options stage5_options(const LS::Graph_cut_options& cut, const LS::Weak_cut_merging_options& merging,
                                        const LS::Concave_split_options& split = LS::Concave_split_options())
{
  LS::Segmentation_options options;
  options.graph_cut = cut;
  options.weak_cut_merging = merging;
  options.splitting = split;
  return options;
}

// The edges of a side x side grid of points numbered row by row, with or without one diagonal
// per cell.
std::vector<std::pair<std::size_t, std::size_t> > grid_edges(std::size_t side, bool diagonals)
{
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  for(std::size_t y = 0; y < side; ++y)
    for(std::size_t x = 0; x < side; ++x)
    {
      if(x + 1 < side)
        edges.emplace_back(y * side + x, y * side + x + 1);
      if(y + 1 < side)
        edges.emplace_back(y * side + x, (y + 1) * side + x);
      if(diagonals && x + 1 < side && y + 1 < side)
        edges.emplace_back(y * side + x, (y + 1) * side + x + 1);
    }
  return edges;
}

} // namespace

TEST_CASE("Concave splitting cuts one segment over the table into its top and legs, and leaves a sphere, "
          "a torus and a C shape whole", "[pipeline][split]")
{
  const Stages_01 table = stages_01(LS::Sample_shape::table, 6000);
  const std::vector<std::size_t> one(table.points.size(), 0);
  const std::vector<std::size_t> split = LS::split_at_concave_cuts(table.graph, table.features, one, {});
  const std::set<std::size_t> parts(split.begin(), split.end());
  CHECK(parts.size() == 5);
  CHECK(LS::rand_index(split, table.truth) >= 0.95);
  // Old labels keep their numbers; new parts are numbered from the old count on.
  CHECK(*parts.begin() == 0);
  CHECK(*parts.rbegin() == parts.size() - 1);
  // A frozen label is left alone, and so is everything when splitting is off.
  CHECK(LS::split_at_concave_cuts(table.graph, table.features, one, {1}) == one);
  LS::Concave_split_options off;
  off.enabled = false;
  CHECK(LS::split_at_concave_cuts(table.graph, table.features, one, {}, off) == one);
  // No part below the minimum share: with a share of 0.3, at most two parts (of >= 30 % each)
  // fit, and the legs (about 8 % each) cannot be cut off.
  LS::Concave_split_options large;
  large.minimum_part_share = 0.3;
  const std::vector<std::size_t> coarse =
    LS::split_at_concave_cuts(table.graph, table.features, one, {}, large);
  std::map<std::size_t, std::size_t> coarse_sizes;
  for(std::size_t l : coarse)
    ++coarse_sizes[l];
  for(const auto& c : coarse_sizes)
    CHECK(double(c.second) >= 0.3 * double(coarse.size()));

  for(LS::Sample_shape shape : {LS::Sample_shape::sphere, LS::Sample_shape::torus, LS::Sample_shape::c_shape})
  {
    INFO(LS::to_string(shape));
    const Stages_01 s = stages_01(shape, 6000);
    const std::vector<std::size_t> whole(s.points.size(), 0);
    CHECK(LS::split_at_concave_cuts(s.graph, s.features, whole, {}) == whole);
  }
}

TEST_CASE("The convex share keeps a cavity's floor with its walls", "[pipeline][split]")
{
  // The cup's floor meets its wall along a concave ring inside and a convex ring outside; the
  // points along a cut between floor and wall have few convex relations, so the cut is refused
  // (the cup stays its body and handle), while the handle's cut, round a tube, is taken.
  const Stages_01 cup = stages_01(LS::Sample_shape::cup, 6000);
  const std::vector<std::size_t> one(cup.points.size(), 0);
  LS::Concave_split_options options;
  CHECK(options.minimum_convex_share == 0.1);
  const std::vector<std::size_t> split = LS::split_at_concave_cuts(cup.graph, cup.features, one, {}, options);
  CHECK(std::set<std::size_t>(split.begin(), split.end()).size() == 2);
  CHECK(LS::rand_index(split, cup.truth) >= 0.95);
  // Without the guard the floor is cut off too. The end-to-end test on the cup (2 segments)
  // needs this rule.
  options.minimum_convex_share = 0.;
  const std::vector<std::size_t> floorless =
    LS::split_at_concave_cuts(cup.graph, cup.features, one, {}, options);
  CHECK(std::set<std::size_t>(floorless.begin(), floorless.end()).size() > 2);
}

TEST_CASE("The splitting's options reach it; bad values name the option", "[pipeline][split]")
{
  // The table's top and legs are found with and without splitting (the legs meet the top along
  // closed concave rings, which the region growing already follows).
  const Shape_run run(LS::Sample_shape::table, 6000, 1);
  const auto& cloud = run.cloud;
  std::vector<int> with_splitting, without, zero;
  run(with({{"splitting.enabled", "true"}}), with_splitting);
  run(with({{"splitting.enabled", "false"}}), without);
  CHECK(LS::rand_index(with_splitting, cloud.labels) >= 0.97);
  CHECK(LS::rand_index(without, cloud.labels) >= 0.97);
  // Thresholds of 0 (of the three rules) take no cut with a positive normalized cut: as if
  // splitting were off.
  run(with({{"splitting.maximum_normalized_cut", "0"},
            {"splitting.neck_maximum_normalized_cut", "0"},
            {"splitting.protrusion_maximum_normalized_cut", "0"}}),
      zero);
  CHECK(zero == without);

  const auto message_of = [&](Settings settings) { return error_message(run, settings); };
  for(const char* name : {"splitting.maximum_normalized_cut", "splitting.neck_maximum_normalized_cut",
                          "splitting.neck_maximum_ratio", "splitting.protrusion_maximum_normalized_cut",
                          "splitting.protrusion_maximum_part_share"})
    for(const char* bad : {"-0.5", "nan", "inf"})
      CHECK_THAT(message_of({{name, bad}}), Catch::Contains(name));
  CHECK_THAT(message_of({{"splitting.minimum_part_share", "0"}}), Catch::Contains("splitting.minimum_part_share"));
  CHECK_THAT(message_of({{"splitting.minimum_part_share", "0.5"}}), Catch::Contains("splitting.minimum_part_share"));
}

TEST_CASE("The protrusion rule cuts limbs off at their roots, measured against the limb: not a tube's "
          "or a sphere's halves", "[pipeline][split]")
{
  // Only the protrusion rule may cut.
  LS::Concave_split_options limbs_only;
  limbs_only.maximum_normalized_cut = 0.;
  limbs_only.neck_maximum_normalized_cut = 0.;
  const Stages_01 table = stages_01(LS::Sample_shape::table, 6000);
  const std::vector<std::size_t> one(table.points.size(), 0);
  // The table's legs (about 8 % of the points each, under the part share of 0.15) are cut off:
  // against the whole table their cuts score about 0.25, against a leg sqrt(0.08) of that.
  CHECK(limbs_only.protrusion_maximum_part_share == 0.15);
  const std::vector<std::size_t> split =
    LS::split_at_concave_cuts(table.graph, table.features, one, {}, limbs_only);
  CHECK(std::set<std::size_t>(split.begin(), split.end()).size() == 5);
  CHECK(LS::rand_index(split, table.truth) >= 0.95);
  // Off (0), and at 0.01, well below a leg's score, nothing is cut.
  LS::Concave_split_options strict = limbs_only;
  strict.protrusion_maximum_normalized_cut = 0.;
  CHECK(LS::split_at_concave_cuts(table.graph, table.features, one, {}, strict) == one);
  strict.protrusion_maximum_normalized_cut = 0.01;
  CHECK(LS::split_at_concave_cuts(table.graph, table.features, one, {}, strict) == one);
  // Below a leg's share (8 %), the part share refuses the legs.
  strict = limbs_only;
  strict.protrusion_maximum_part_share = 0.04;
  CHECK(LS::split_at_concave_cuts(table.graph, table.features, one, {}, strict) == one);
  // Halving a bent tube of uniform thickness, a torus or a sphere cuts off no limb: kept whole at
  // the default 0.35. With a bound of 3 they are kept whole too: their best cuts halve them (more
  // than the part share of 0.15 on the smaller side); without the part share they are cut.
  for(LS::Sample_shape shape : {LS::Sample_shape::c_shape, LS::Sample_shape::torus, LS::Sample_shape::sphere})
  {
    INFO(LS::to_string(shape));
    const Stages_01 s = stages_01(shape, 6000);
    const std::vector<std::size_t> whole(s.points.size(), 0);
    LS::Concave_split_options options = limbs_only;
    CHECK(options.protrusion_maximum_normalized_cut == 0.35);
    CHECK(LS::split_at_concave_cuts(s.graph, s.features, whole, {}, options) == whole);
    options.protrusion_maximum_normalized_cut = 3.;
    CHECK(LS::split_at_concave_cuts(s.graph, s.features, whole, {}, options) == whole);
    options.protrusion_maximum_part_share = 0.5;
    CHECK(LS::split_at_concave_cuts(s.graph, s.features, whole, {}, options) != whole);
  }
}

TEST_CASE("The neck rule takes longer cuts only at clear necks: the table's legs, not a tube's middle",
          "[pipeline][split]")
{
  // Only the neck rule may cut: the plain and limb thresholds are 0. The table's legs are cut off at
  // normalized cuts of about 0.25, the legs' own best cuts lie at 2.9 and more.
  LS::Concave_split_options neck_only;
  neck_only.maximum_normalized_cut = 0.;
  neck_only.neck_maximum_normalized_cut = 2.;
  neck_only.protrusion_maximum_normalized_cut = 0.;
  // The legs meet the top at concave rims: each cut there weighs well under 0.7 of the cuts
  // further into the leg and into the top.
  const Stages_01 table = stages_01(LS::Sample_shape::table, 6000);
  const std::vector<std::size_t> one(table.points.size(), 0);
  const std::vector<std::size_t> split = LS::split_at_concave_cuts(table.graph, table.features, one, {},
                                                                   neck_only);
  CHECK(std::set<std::size_t>(split.begin(), split.end()).size() == 5);
  CHECK(LS::rand_index(split, table.truth) >= 0.95);
  // A ratio of 0.1 is stricter than any of the legs' cuts (0.16 to 0.20 of their surroundings).
  LS::Concave_split_options strict = neck_only;
  strict.neck_maximum_ratio = 0.1;
  CHECK(LS::split_at_concave_cuts(table.graph, table.features, one, {}, strict) == one);
  // A bent tube of uniform thickness (best cut about 0.9) and a sphere (about 2.8) have no neck:
  // kept whole below the thresholds; without the ratio they are cut.
  for(LS::Sample_shape shape : {LS::Sample_shape::c_shape, LS::Sample_shape::sphere})
  {
    INFO(LS::to_string(shape));
    const Stages_01 s = stages_01(shape, 6000);
    const std::vector<std::size_t> whole(s.points.size(), 0);
    LS::Concave_split_options options = neck_only;
    options.neck_maximum_normalized_cut = shape == LS::Sample_shape::c_shape ? 2. : 5.;
    CHECK(LS::split_at_concave_cuts(s.graph, s.features, whole, {}, options) == whole);
    options.neck_maximum_ratio = 100.;
    CHECK(LS::split_at_concave_cuts(s.graph, s.features, whole, {}, options) != whole);
  }
}

TEST_CASE("A border point has all its neighbors on one side of it, on the surface", "[pipeline][split]")
{
  namespace LI = LS::internal;
  // A jittered 30 x 30 grid of spacing 1 in the plane z = 0. Three points of its edges stand half
  // a spacing out of them, outside the hull of their neighbors; one more point floats a spacing
  // above the plane, half a spacing out of the edge at y = 5.
  std::mt19937 random(1);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<LI::Point> points;
  for(int x = 0; x < 30; ++x)
    for(int y = 0; y < 30; ++y)
      points.emplace_back(x + jitter(random), y + jitter(random), 0.);
  const auto at = [](int x, int y) { return std::size_t(x * 30 + y); };
  points[at(0, 25)] = LI::Point(-0.5, 25., 0.);
  points[at(29, 15)] = LI::Point(29.5, 15., 0.);
  points[at(15, 0)] = LI::Point(15., -0.5, 0.);
  const std::size_t floating = points.size();
  points.emplace_back(-0.5, 5., 1.);
  const LS::Neighborhood_graph graph = LI::build_neighborhood_graph<CGAL::Sequential_tag>(points, 16);
  CHECK_FALSE(LI::is_border_point(graph, at(15, 15)));
  CHECK(LI::is_border_point(graph, at(0, 25)));
  CHECK(LI::is_border_point(graph, at(29, 15)));
  CHECK(LI::is_border_point(graph, at(15, 0)));
  // The floating point's neighbors all lie on one side of it too, but it is off their plane: not
  // on the surface.
  CHECK_FALSE(LI::is_border_point(graph, floating));
  // On a closed surface, the sphere, hardly any point reads as a border: at most 0.1 %, since a
  // random sample can leave a half-turn empty round a point.
  const Stages_01 sphere = stages_01(LS::Sample_shape::sphere, 6000);
  std::size_t borders = 0;
  for(std::size_t i = 0; i < sphere.points.size(); ++i)
    borders += LI::is_border_point(sphere.graph, i) ? 1 : 0;
  CHECK(borders <= sphere.points.size() / 1000);
}

TEST_CASE("A cut that runs into holes is no neck: a pierced tube stays whole", "[pipeline][split]")
{
  // The C's tube (radius 0.25) pierced at its middle on its outer and inner side by holes of
  // radius 0.15: the cut round the tube through both holes is light against the cuts beside it
  // because of the holes, not of the shape. Its points reach the holes' rims, the border of the
  // cloud, so the neck rule does not take it.
  const Stages_01 pierced =
    stages_01(LS::Sample_shape::c_shape, 6000, {K::Point_3(-0.95, 0., 0.), K::Point_3(-0.45, 0., 0.)}, 0.15);
  const std::vector<std::size_t> whole(pierced.points.size(), 0);
  LS::Concave_split_options options;
  CHECK(options.closed_necks);
  CHECK(LS::split_at_concave_cuts(pierced.graph, pierced.features, whole, {}, options) == whole);
  // Without the rule the holes make a neck and the tube is cut there.
  options.closed_necks = false;
  CHECK(segment_count(LS::split_at_concave_cuts(pierced.graph, pierced.features, whole, {}, options)) == 2);
  // Closed necks on a closed surface are still cut: the table's legs (no point of theirs lies on
  // a border).
  const Stages_01 table = stages_01(LS::Sample_shape::table, 6000);
  const std::vector<std::size_t> one(table.points.size(), 0);
  LS::Concave_split_options neck_only;
  neck_only.maximum_normalized_cut = 0.;
  neck_only.neck_maximum_normalized_cut = 2.;
  neck_only.protrusion_maximum_normalized_cut = 0.;
  CHECK(neck_only.closed_necks);
  CHECK(segment_count(LS::split_at_concave_cuts(table.graph, table.features, one, {}, neck_only)) == 5);
}

TEST_CASE("Merging across weak cuts joins patches cut off along smooth lines, and keeps parts apart at "
          "concave creases", "[pipeline][merge]")
{
  // Parts meeting at concave creases stay apart: the table's top and legs, the snowman's balls.
  for(LS::Sample_shape shape : {LS::Sample_shape::table, LS::Sample_shape::snowman})
  {
    INFO(LS::to_string(shape));
    const Stages_01 s = stages_01(shape, 6000);
    const std::vector<std::size_t> truth(s.truth.begin(), s.truth.end());
    const std::vector<std::size_t> merged = LS::merge_across_weak_cuts(s.graph, s.features, truth);
    CHECK(std::set<std::size_t>(merged.begin(), merged.end()).size() ==
          std::set<std::size_t>(truth.begin(), truth.end()).size());
    CHECK(LS::rand_index(merged, truth) == 1.);
  }
  // A small patch cut off along a smooth line joins its neighbor: the sphere's cap above 0.9 of
  // its height and a wedge of 0.3 rad of the torus (each about 5 % of the points).
  const auto wedge = [](const LS::internal::Point& p) {
    const double angle = std::atan2(p.y(), p.x());
    return angle >= 0. && angle < 0.3;
  };
  for(LS::Sample_shape shape : {LS::Sample_shape::sphere, LS::Sample_shape::torus})
  {
    INFO(LS::to_string(shape));
    const Stages_01 s = stages_01(shape, 6000);
    double top = -std::numeric_limits<double>::infinity();
    for(const auto& p : s.points)
      top = (std::max)(top, p.z());
    std::vector<std::size_t> patch(s.points.size());
    for(std::size_t i = 0; i < s.points.size(); ++i)
      patch[i] = shape == LS::Sample_shape::sphere ? s.points[i].z() > 0.9 * top : wedge(s.points[i]);
    const auto in_patch = std::count(patch.begin(), patch.end(), std::size_t(1));
    CHECK(in_patch > 150);
    CHECK(in_patch < 600);
    CHECK(LS::merge_across_weak_cuts(s.graph, s.features, patch) == std::vector<std::size_t>(s.points.size(), 0));
  }
  // The same wedge of the table's top joins the top again; the legs stay apart. The labels come
  // out contiguous in order of first appearance.
  const Stages_01 table = stages_01(LS::Sample_shape::table, 6000);
  std::vector<std::size_t> labels(table.points.size());
  const int top_part = table.truth[std::size_t(std::max_element(table.points.begin(), table.points.end(),
                                                                 [](const auto& a, const auto& b) { return a.z() < b.z(); }) -
                                               table.points.begin())];
  for(std::size_t i = 0; i < labels.size(); ++i)
    labels[i] = table.truth[i] == top_part && wedge(table.points[i]) ? 5 : std::size_t(table.truth[i]);
  CHECK(std::count(labels.begin(), labels.end(), std::size_t(5)) > 100);
  const std::vector<std::size_t> merged = LS::merge_across_weak_cuts(table.graph, table.features, labels);
  const std::vector<std::size_t> truth(table.truth.begin(), table.truth.end());
  CHECK(LS::rand_index(merged, truth) == 1.);
  std::size_t next = 0;
  bool contiguous = true;
  for(std::size_t l : merged)
  {
    contiguous = contiguous && l <= next;
    next = (std::max)(next, l + 1);
  }
  CHECK(contiguous);
  CHECK(next == 5);
  // Off, or with an infinite threshold, nothing merges (the ids are only made contiguous).
  LS::Weak_cut_merging_options off;
  off.enabled = false;
  CHECK(LS::rand_index(LS::merge_across_weak_cuts(table.graph, table.features, labels, off), labels) == 1.);
  LS::Weak_cut_merging_options never;
  never.minimum_normalized_cut = std::numeric_limits<double>::infinity();
  CHECK(LS::merge_across_weak_cuts(table.graph, table.features, labels, never) ==
        LS::merge_across_weak_cuts(table.graph, table.features, labels, off));
  CHECK(std::set<std::size_t>(labels.begin(), labels.end()).size() == 6);
}

TEST_CASE("The merging's options reach it; bad values name the option", "[pipeline][merge]")
{
  const Shape_run run(LS::Sample_shape::table, 6000, 1);
  const auto& cloud = run.cloud;
  std::vector<int> with_merging, without, never, everything;
  run(with({{"weak_cut_merging.enabled", "true"}}), with_merging);
  run(with({{"weak_cut_merging.enabled", "false"}}), without);
  CHECK(LS::rand_index(with_merging, cloud.labels) >= 0.97);
  CHECK(LS::rand_index(without, cloud.labels) >= 0.97);
  // An infinite threshold merges nothing: as if merging were off.
  run(with({{"weak_cut_merging.minimum_normalized_cut", "inf"}}), never);
  CHECK(never == without);
  // A threshold of 0 merges every pair of adjacent segments: one segment (the table is connected).
  CHECK(run(with({{"weak_cut_merging.minimum_normalized_cut", "0"}}), everything) == 1);
  CHECK(std::set<int>(everything.begin(), everything.end()) == std::set<int>{0});
  const auto message_of = [&](Settings settings) { return error_message(run, settings); };
  for(const char* name : {"weak_cut_merging.minimum_normalized_cut", "weak_cut_merging.like_minimum_part_normalized_cut"})
    for(const char* bad : {"-1", "nan"})
      CHECK_THAT(message_of({{name, bad}}), Catch::Contains(name));
  for(const char* bad : {"-1", "inf", "nan"})
    CHECK_THAT(message_of({{"weak_cut_merging.like_thickness_ratio", bad}}),
               Catch::Contains("weak_cut_merging.like_thickness_ratio"));
  CHECK_THAT(message_of({{"weak_cut_merging.concavity_scale", "0"}}), Catch::Contains("weak_cut_merging.concavity_scale"));
}

TEST_CASE("Pieces of like thickness, or of unknown thickness, merge when their border is long against the smaller one",
          "[pipeline][merge]")
{
  const double inf = std::numeric_limits<double>::infinity();
  const Stages_01 c_shape = stages_01(LS::Sample_shape::c_shape, 6000);
  const std::size_t n = c_shape.points.size();
  const auto count = segment_count;
  // The C shape (a bent tube of one thickness) cut in its middle: two large pieces of one part
  // meeting across the tube, along a border that is not concave, too short against the whole
  // shape for the first bound.
  std::vector<std::size_t> halves(n);
  for(std::size_t i = 0; i < n; ++i)
    halves[i] = c_shape.points[i].y() > 0. ? 1 : 0;
  const std::vector<double> equal = two_thickness_sdf(halves, 1.), unlike = two_thickness_sdf(halves, 1.5);
  LS::Weak_cut_merging_options options;
  CHECK(options.like_thickness_ratio == 1.2);
  CHECK(options.like_minimum_part_normalized_cut == 0.5);
  CHECK(count(LS::merge_across_weak_cuts(c_shape.graph, c_shape.features, halves, equal, options)) == 1);
  // Thicknesses a factor 1.5 apart, no shape diameters, the rule off, or a part bound of 1: the
  // halves stay apart.
  CHECK(count(LS::merge_across_weak_cuts(c_shape.graph, c_shape.features, halves, unlike, options)) == 2);
  CHECK(count(LS::merge_across_weak_cuts(c_shape.graph, c_shape.features, halves, options)) == 2);
  LS::Weak_cut_merging_options off = options;
  off.like_thickness_ratio = 0.;
  CHECK(count(LS::merge_across_weak_cuts(c_shape.graph, c_shape.features, halves, equal, off)) == 2);
  off = options;
  off.like_minimum_part_normalized_cut = inf;
  CHECK(count(LS::merge_across_weak_cuts(c_shape.graph, c_shape.features, halves, equal, off)) == 2);
  off = options;
  off.like_minimum_part_normalized_cut = 1.;
  CHECK(count(LS::merge_across_weak_cuts(c_shape.graph, c_shape.features, halves, equal, off)) == 2);
  // A ratio of 1.6 admits the unlike halves (1.5 apart).
  LS::Weak_cut_merging_options wide = options;
  wide.like_thickness_ratio = 1.6;
  CHECK(count(LS::merge_across_weak_cuts(c_shape.graph, c_shape.features, halves, unlike, wide)) == 1);
  // A half without a shape diameter (its rays escaped, as on the open side of a scan) has no
  // thickness to set it apart: it counts as alike, and the halves merge; with the rule off they
  // stay apart.
  std::vector<double> one_unknown = equal;
  for(std::size_t i = 0; i < n; ++i)
    if(halves[i] == 1)
      one_unknown[i] = LS::no_sdf_value;
  CHECK(count(LS::merge_across_weak_cuts(c_shape.graph, c_shape.features, halves, one_unknown, options)) == 1);
  CHECK(count(LS::merge_across_weak_cuts(c_shape.graph, c_shape.features, halves,
                                         std::vector<double>(n, LS::no_sdf_value), options)) == 1);
  off = options;
  off.like_thickness_ratio = 0.;
  CHECK(count(LS::merge_across_weak_cuts(c_shape.graph, c_shape.features, halves, one_unknown, off)) == 2);
  // The SDF samples every 4th point (`Sdf_options::sample_stride`). A half on which most of the
  // sampled points have no value (rays that escaped), and the few others an unlike thickness (rays
  // that met a far wall), has no median thickness: it counts as alike, and the halves merge. When
  // most of its sampled points have the unlike value, they stand for it, and the halves stay apart.
  // Points the SDF did not sample count for nothing.
  const auto sampled_unlike = [&](std::size_t every) {
    std::vector<double> sdf(n, LS::no_sdf_value);
    std::size_t sampled = 0;
    for(std::size_t i = 0; i < n; i += 4)
      sdf[i] = halves[i] == 0 ? 1. : (sampled++ % 3 < every ? 1.5 : LS::no_sdf_value);
    return sdf;
  };
  const std::vector<double> few_known = sampled_unlike(1), most_known = sampled_unlike(2), all_known = sampled_unlike(3);
  CHECK(count(LS::merge_across_weak_cuts(c_shape.graph, c_shape.features, halves, few_known, options)) == 1);
  CHECK(count(LS::merge_across_weak_cuts(c_shape.graph, c_shape.features, halves, most_known, options)) == 2);
  CHECK(count(LS::merge_across_weak_cuts(c_shape.graph, c_shape.features, halves, all_known, options)) == 2);
  CHECK(count(LS::merge_across_weak_cuts(c_shape.graph, c_shape.features, halves, all_known, options, 4)) == 2);
  CHECK(LS::Sdf_options().sample_stride == 4); // the default of merge_across_weak_cuts()'s stride
  // Read as a value at every point, the unsampled points would be missing values: no median.
  CHECK(count(LS::merge_across_weak_cuts(c_shape.graph, c_shape.features, halves, all_known, options, 1)) == 1);
  CHECK_THROWS_WITH(LS::merge_across_weak_cuts(c_shape.graph, c_shape.features, halves, all_known, options, 0),
                    Catch::Contains("sample stride"));
  // Parts behind concave creases stay apart: the table's legs and the snowman's balls, with
  // one thickness everywhere, or none known on one of the parts.
  for(LS::Sample_shape shape : {LS::Sample_shape::table, LS::Sample_shape::snowman})
  {
    INFO(LS::to_string(shape));
    const Stages_01 s = stages_01(shape, 6000);
    const std::vector<std::size_t> truth(s.truth.begin(), s.truth.end());
    const std::vector<double> one_thickness(truth.size(), 0.1);
    CHECK(LS::rand_index(LS::merge_across_weak_cuts(s.graph, s.features, truth, one_thickness, options), truth) == 1.);
    std::vector<double> part_unknown = one_thickness;
    for(std::size_t i = 0; i < truth.size(); ++i)
      if(truth[i] == 1)
        part_unknown[i] = LS::no_sdf_value;
    CHECK(LS::rand_index(LS::merge_across_weak_cuts(s.graph, s.features, truth, part_unknown, options), truth) == 1.);
  }
  // A shape diameter per point or none: another size is an error that says so.
  std::vector<double> short_sdf(n - 1, 0.1);
  CHECK_THROWS_WITH(LS::merge_across_weak_cuts(c_shape.graph, c_shape.features, halves, short_sdf, options),
                    Catch::Contains("shape diameters"));
}

TEST_CASE("Simplification_method: names round-trip and a bad name is reported with the valid names",
          "[simplification][names]")
{
  CHECK(LS::to_string(LS::Simplification_method::random) == "random");
  CHECK(LS::to_string(LS::Simplification_method::grid) == "grid");
  CHECK(LS::simplification_method_from_string("random") == LS::Simplification_method::random);
  CHECK(LS::simplification_method_from_string("grid") == LS::Simplification_method::grid);
  CHECK_THROWS_WITH(LS::simplification_method_from_string("voxel"),
                    Catch::Contains("\"voxel\"") && Catch::Contains("random") && Catch::Contains("grid"));
  CHECK_THROWS_AS(LS::simplification_method_from_string(" grid"), std::invalid_argument);
  CHECK_THROWS_WITH(LS::to_string(LS::Simplification_method(7)), Catch::Contains("Simplification_method"));
}

TEST_CASE("Above simplification_size points, the stages run on a grid simplification and every point gets its cell's label",
          "[pipeline][simplification]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::snowman, 30000, 5);
  std::vector<std::size_t> indices(cloud.points.size());
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  const auto run = [&](int size, LS::Segmentation_report& report, bool sequential = false,
                       LS::Simplification_method method = LS::Simplification_method::grid) {
    std::vector<int> labels(cloud.points.size(), -1);
    if(sequential)
      LS::segment_point_set<CGAL::Sequential_tag>(indices, CGAL::make_property_map(labels),
                          LP::combine(CGAL::parameters::point_map(CGAL::make_property_map(
                                        const_cast<std::vector<Point>&>(cloud.points))),
                                      LP::segmentation_report(&report), LP::simplification_size(size),
                                      LP::segmentation_options(simplified_by(method))));
    else
    LS::segment_point_set(indices, CGAL::make_property_map(labels),
                          LP::combine(CGAL::parameters::point_map(CGAL::make_property_map(
                                        const_cast<std::vector<Point>&>(cloud.points))),
                                      LP::segmentation_report(&report), LP::simplification_size(size),
                                      LP::segmentation_options(simplified_by(method))));
    return labels;
  };
  LS::Segmentation_report report;
  const std::vector<int> labels = run(8000, report);
  CHECK(report.distinct_points == 30000);
  // The cell size is a power of 2^(1/8) of the diagonal: at most 8000 cells, more than 8000 / 1.1^3.
  CHECK(report.working_points <= 8000);
  CHECK(report.working_points > 6000);
  CHECK(report.simplification_cell_size > 0.);
  CHECK(std::count(labels.begin(), labels.end(), -1) == 0);
  CHECK(LS::rand_index(labels, cloud.labels) >= 0.97);
  // Points of one grid cell share their label.
  const double eps = report.simplification_cell_size;
  std::map<std::array<double, 3>, int> cell_label;
  for(std::size_t i = 0; i < cloud.points.size(); ++i)
  {
    const Point& p = cloud.points[i];
    const std::array<double, 3> key{{std::floor(p.x() / eps), std::floor(p.y() / eps), std::floor(p.z() / eps)}};
    const auto inserted = cell_label.emplace(key, labels[i]);
    CHECK(inserted.first->second == labels[i]);
  }
  CHECK(cell_label.size() == report.working_points);
  // The same labels on one thread.
  LS::Segmentation_report sequential;
  CHECK(run(8000, sequential, true) == labels);
  // 0 turns it off; a size at or above the point count changes nothing.
  LS::Segmentation_report off;
  run(0, off);
  CHECK(off.working_points == 30000);
  CHECK(off.simplification_cell_size == 0.);
  LS::Segmentation_report large;
  run(30000, large);
  CHECK(large.working_points == 30000);
  // Too small a size is an error naming the parameter.
  CHECK_THROWS_WITH(run(10, report), Catch::Contains("simplification_size"));
}

TEST_CASE("By default, above simplification_size points the stages run on a random subset of exactly that size and every point gets its nearest kept point's label",
          "[pipeline][simplification]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::snowman, 30000, 5);
  std::vector<std::size_t> indices(cloud.points.size());
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  std::vector<Point> points = cloud.points;
  const auto run = [&](int size, LS::Segmentation_report& report, bool sequential = false) {
    std::vector<int> labels(points.size(), -1);
    const auto np = LP::combine(CGAL::parameters::point_map(CGAL::make_property_map(points)),
                                LP::segmentation_report(&report), LP::simplification_size(size));
    if(sequential)
      LS::segment_point_set<CGAL::Sequential_tag>(indices, CGAL::make_property_map(labels), np);
    else
      LS::segment_point_set(indices, CGAL::make_property_map(labels), np);
    return labels;
  };
  LS::Segmentation_report report;
  const std::vector<int> labels = run(8000, report);
  CHECK(report.distinct_points == 30000);
  CHECK(report.working_points == 8000);
  CHECK(report.simplification_cell_size == 0.);
  CHECK(std::count(labels.begin(), labels.end(), -1) == 0);
  CHECK(LS::rand_index(labels, cloud.labels) >= 0.97);
  // The labelling is piecewise constant: nearly every point has the label of most of its neighbors.
  const auto graph = LS::build_neighborhood_graph(points);
  std::size_t agree = 0;
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    std::size_t same = 0, total = 0;
    for(auto j : graph.neighbors(i))
    {
      ++total;
      same += labels[j] == labels[i];
    }
    agree += 2 * same >= total;
  }
  CHECK(double(agree) / double(points.size()) >= 0.99);
  // The subset itself: exactly the size, distinct, spread over the parts by their share of the
  // points (a subset biased to the index order or to a region would not be), and every point's
  // representative is its nearest kept point (checked by brute force on every 50th point).
  std::vector<LS::internal::Point> input;
  for(const Point& p : points)
    input.emplace_back(p.x(), p.y(), p.z());
  std::vector<LS::internal::Point> working = input;
  std::vector<std::size_t> kept;
  const std::vector<std::size_t> nearest = LS::internal::random_simplify<CGAL::Sequential_tag>(working, 8000, kept);
  REQUIRE(kept.size() == 8000);
  REQUIRE(working.size() == 8000);
  CHECK(std::adjacent_find(kept.begin(), kept.end(), std::greater_equal<std::size_t>()) == kept.end());
  std::map<int, double> share, kept_share;
  for(int l : cloud.labels)
    share[l] += 1. / double(points.size());
  for(std::size_t a : kept)
    kept_share[cloud.labels[a]] += 1. / 8000.;
  for(const auto& part : share)
  {
    INFO("part " << part.first);
    CHECK(std::abs(kept_share[part.first] - part.second) <= 0.1 * part.second + 0.005);
  }
  for(std::size_t i = 0; i < points.size(); i += 50)
  {
    double best = std::numeric_limits<double>::infinity();
    for(const auto& w : working)
      best = (std::min)(best, CGAL::squared_distance(input[i], w));
    REQUIRE(nearest[i] < working.size());
    CHECK(CGAL::squared_distance(input[i], working[nearest[i]]) == best);
  }
  CHECK(nearest[kept[17]] == 17);
  // Deterministic, on one thread as on several.
  LS::Segmentation_report again, sequential;
  CHECK(run(8000, again) == labels);
  CHECK(run(8000, sequential, true) == labels);
  // The grid is still available and gives at most, not exactly, the size.
  LS::Segmentation_report grid;
  std::vector<int> grid_labels(points.size(), -1);
  LS::segment_point_set(indices, CGAL::make_property_map(grid_labels),
                        LP::combine(CGAL::parameters::point_map(CGAL::make_property_map(points)),
                                    LP::segmentation_report(&grid), LP::simplification_size(8000),
                                    LP::segmentation_options(simplified_by(LS::Simplification_method::grid))));
  CHECK(grid.simplification_cell_size > 0.);
  CHECK(grid.working_points <= 8000);
  // With exact duplicates and given normals (a Point_set_3): the duplicates collapse before the
  // subset is drawn, every copy gets its original's label, and the kept points carry their own
  // normals (a flipped normal map would put the shape's convex creases on the wrong side).
  CGAL::Point_set_3<Point> ps;
  ps.add_normal_map();
  for(std::size_t i = 0; i < cloud.points.size(); ++i)
    ps.insert(cloud.points[i], cloud.normals[i]);
  for(std::size_t i = 0; i < 3000; ++i)
    ps.insert(cloud.points[i * 7], cloud.normals[i * 7]);
  auto ps_label = ps.add_property_map<int>("label", -1).first;
  LS::Segmentation_report with_normals;
  LS::segment_point_set(ps, ps_label, LP::combine(LP::segmentation_report(&with_normals), LP::simplification_size(8000)));
  CHECK(with_normals.input_points == 33000);
  CHECK(with_normals.distinct_points == 30000);
  CHECK(with_normals.working_points == 8000);
  CHECK_FALSE(with_normals.normals_estimated);
  CHECK(with_normals.normal_neighbors == 0);
  std::vector<int> ps_labels;
  for(auto idx : ps)
    ps_labels.push_back(ps_label[idx]);
  CHECK(std::count(ps_labels.begin(), ps_labels.end(), -1) == 0);
  for(std::size_t i = 0; i < 3000; ++i)
    CHECK(ps_labels[30000 + i] == ps_labels[i * 7]);
  ps_labels.resize(30000);
  CHECK(LS::rand_index(ps_labels, cloud.labels) >= 0.97);
  // An invalid method value is an error naming the parameter.
  std::vector<int> bad(points.size(), -1);
  CHECK_THROWS_WITH(LS::segment_point_set(indices, CGAL::make_property_map(bad),
                                          LP::combine(CGAL::parameters::point_map(CGAL::make_property_map(points)),
                                                      LP::simplification_size(8000),
                                                      LP::segmentation_options(simplified_by(LS::Simplification_method(7))))),
                    Catch::Contains("simplification_method"));
}

TEST_CASE("The graph cut's thickness term moves a border that no crease holds to where the thickness changes",
          "[stage5][sdf]")
{
  // The C shape (a bent tube) in two regions split across the tube at y = 0, where nothing
  // holds the border: the tube is smooth and of one cross-section, and the halves mirror each
  // other. The shape diameters say the thin side ends at y = 0.12 instead (about 4 spacings
  // on, inside the band of 3 rings of about 0.065 each). A point's shape diameter is a mean
  // over its neighbors, so the points within a neighbor radius (0.065) of the step are of
  // mixed thickness; the slab looked at is 0 < y < step / 2, clearly on the thin side.
  const Stages_01 c = stages_01(LS::Sample_shape::c_shape, 6000);
  const std::size_t n = c.points.size();
  const double step = 0.12;
  const LS::Regions regions = halves_at_y0(c);
  std::vector<std::size_t> thin_side(n);
  std::size_t south = n, north = n;
  for(std::size_t i = 0; i < n; ++i)
  {
    const double y = c.points[i].y();
    thin_side[i] = y < step ? 0 : 1;
    if(y < -0.3)
      south = i;
    if(y > 0.3)
      north = i;
  }
  REQUIRE(south < n);
  REQUIRE(north < n);
  const std::vector<double> sdf = two_thickness_sdf(thin_side, 3.), even = two_thickness_sdf(thin_side, 1.);
  const LS::Graph_cut_options defaults;
  CHECK(defaults.sdf_weight == 3.);
  CHECK(defaults.sdf_ratio == 2.);
  const auto cut = [&](const LS::Graph_cut_options& options, const std::vector<double>* diameters) {
    return diameters != nullptr ? LS::boundary_graph_cut(c.graph, c.features, regions, *diameters, options)
                                : LS::boundary_graph_cut(c.graph, c.features, regions, options);
  };
  // The share of the points with 0 < y < step / 2 that end with the thin side's label, and
  // whether the points far from both borders kept their side's label.
  const auto slab_share_thin = [&](const std::vector<std::size_t>& labels) {
    std::size_t slab = 0, thin = 0;
    for(std::size_t i = 0; i < n; ++i)
    {
      const double y = c.points[i].y();
      if(y > 0. && y < step / 2)
      {
        ++slab;
        thin += labels[i] == labels[south] ? 1 : 0;
      }
    }
    REQUIRE(slab > 50);
    UNSCOPED_INFO("slab of " << slab << " points, " << thin << " with the thin side's label");
    return double(thin) / double(slab);
  };
  const auto far_points_kept = [&](const std::vector<std::size_t>& labels) {
    if(labels[south] == labels[north])
      return false;
    for(std::size_t i = 0; i < n; ++i)
    {
      const double y = c.points[i].y();
      if((y < -0.3 && labels[i] != labels[south]) || (y > 0.3 && labels[i] != labels[north]))
        return false;
    }
    return true;
  };

  // Without shape diameters the border stays where it was (the slab keeps the y > 0 label).
  const std::vector<std::size_t> plain = cut(defaults, nullptr);
  CHECK(far_points_kept(plain));
  CHECK(slab_share_thin(plain) < 0.2);
  // With them, it moves to the thickness step.
  const std::vector<std::size_t> moved = cut(defaults, &sdf);
  CHECK(far_points_kept(moved));
  CHECK(slab_share_thin(moved) > 0.8);
  // The term weighs thickness ratios, not thicknesses: one thickness everywhere changes
  // nothing; nor does a weight of 0.
  CHECK(cut(defaults, &even) == plain);
  LS::Graph_cut_options off = defaults;
  off.sdf_weight = 0.;
  CHECK(cut(off, &sdf) == plain);
  // Shape diameters must come one per point.
  const std::vector<double> short_sdf(n - 1, 0.1);
  CHECK_THROWS_AS(cut(defaults, &short_sdf), LS::Invalid_input_error);
}

TEST_CASE("A second round of stage 5 moves a border farther than one graph cut can", "[stage5][rounds]")
{
  // The C shape in two regions split across the tube at y = 0, as above, but the thin side
  // really ends farther on than one graph cut can move the border: a point may take only a label
  // present in its 2-ring, so one cut moves it by at most 2 rings; the second round starts from
  // the border the first one left, and reaches the thickness step.
  const Stages_01 c = stages_01(LS::Sample_shape::c_shape, 6000);
  const std::size_t n = c.points.size();
  const LS::Regions regions = halves_at_y0(c);
  const LS::Graph_cut_options defaults;
  CHECK(defaults.rounds == 2);
  // How far one round moves the border: a point may take only a label present in its 2-ring,
  // so one cut moves the border by at most 2 rings. ring[i]: the rings of point i from the
  // y <= 0 side (n beyond 5); reach[k]: the largest y of the points at ring k.
  std::vector<std::size_t> ring(n, n);
  std::vector<std::size_t> front;
  for(std::size_t i = 0; i < n; ++i)
    if(regions.region_of_point[i] == 0)
    {
      ring[i] = 0;
      front.push_back(i);
    }
  std::vector<double> reach(6, 0.);
  for(std::size_t r = 1; r < reach.size(); ++r)
  {
    std::vector<std::size_t> next;
    for(std::size_t i : front)
      for(auto j : c.graph.neighbors(i))
        if(ring[j] == n)
        {
          ring[j] = r;
          next.push_back(j);
          reach[r] = (std::max)(reach[r], c.points[j].y());
        }
    front.swap(next);
  }
  // The thin side ends 5 rings on. The slab looked at is ring 3: beyond the reach of one round
  // (2 rings), within that of two (4), and 2 rings from the step, so its shape diameters,
  // averaged over the neighbors, are all of the thin side.
  const double step = reach[5];
  INFO("reach of 2 rings " << reach[2] << ", of 5 rings " << step);
  std::vector<std::size_t> thin_side(n);
  std::size_t south = n, north = n;
  for(std::size_t i = 0; i < n; ++i)
  {
    const double y = c.points[i].y();
    thin_side[i] = y < step ? 0 : 1;
    if(y < -0.3)
      south = i;
    if(y > 2. * step)
      north = i;
  }
  REQUIRE(south < n);
  REQUIRE(north < n);
  const std::vector<double> sdf = two_thickness_sdf(thin_side, 3.);
  const auto slab_share_thin = [&](const std::vector<std::size_t>& labels) {
    REQUIRE(labels[south] != labels[north]);
    std::size_t slab = 0, thin = 0;
    for(std::size_t i = 0; i < n; ++i)
    {
      if(ring[i] == 3)
      {
        ++slab;
        thin += labels[i] == labels[south] ? 1 : 0;
      }
    }
    REQUIRE(slab > 30);
    UNSCOPED_INFO("slab of " << slab << " points, " << thin << " with the thin side's label");
    return double(thin) / double(slab);
  };
  LS::Graph_cut_options one = defaults, two = defaults;
  one.rounds = 1;
  two.rounds = 2;
  const LS::Weak_cut_merging_options merging;
  const std::vector<std::size_t> after_one = LS::refine_segments(c.graph, c.features, regions, sdf, stage5_options(one, merging));
  // Rounds of cut and merging alone: the splitting between rounds is the next test's.
  LS::Concave_split_options no_split;
  no_split.between_rounds = false;
  const std::vector<std::size_t> after_two =
    LS::refine_segments(c.graph, c.features, regions, sdf, stage5_options(two, merging, no_split));
  // The first check confirms the setup (ring 3 is out of one round's reach); the second is the
  // one at stake: the second round must go on from where the first left the border.
  CHECK(slab_share_thin(after_one) < 0.2);
  CHECK(slab_share_thin(after_two) > 0.8);
  // One round is the graph cut, then the merging; the second round starts from its segments.
  const std::vector<std::size_t> composed = LS::merge_across_weak_cuts(
      c.graph, c.features, LS::boundary_graph_cut(c.graph, c.features, regions, sdf, one), sdf, merging);
  CHECK(after_one == composed);
  CHECK(after_two == LS::refine_segments(c.graph, c.features, part_regions(composed), sdf, stage5_options(one, merging)));
  // Neither segment of the first round was made by its merging, so the default splitting between
  // rounds leaves them alone.
  CHECK(LS::refine_segments(c.graph, c.features, regions, sdf, stage5_options(two, merging)) == after_two);
  LS::Graph_cut_options none = defaults;
  none.rounds = 0;
  CHECK_THROWS_AS(LS::refine_segments(c.graph, c.features, regions, sdf, stage5_options(none, merging)), LS::Invalid_input_error);
}

TEST_CASE("Between rounds, the splitting cuts off a limb that the merging joined to its body", "[stage5][rounds]")
{
  // The table with leg 1 (axis at (-0.5, -0.3)) in one region with the quarter of the top round
  // it (x < -0.2, y < 0), the rest of the top in another, legs 2 to 4 in theirs. The border of
  // the quarter runs across the flat top, far from the leg's concave root and farther than a
  // graph cut can move it, so the first round's merging joins the quarter, and the leg with it,
  // to the top, once its bound is low enough for that border across the flat top (the pair
  // scores between 2.5 and 3; the default bound of 5 keeps it). The splitting of the merged top
  // cuts the leg off at its root again.
  const Stages_01 table = stages_01(LS::Sample_shape::table, 6000);
  const std::size_t n = table.points.size();
  std::vector<std::size_t> labels(n);
  std::size_t centre = n;  // a point of the top far from every leg
  for(std::size_t i = 0; i < n; ++i)
  {
    const auto& p = table.points[i];
    const int part = table.truth[i];
    const bool quarter = part == 0 && p.x() < -0.2 && p.y() < 0.;
    labels[i] = part == 0 ? (quarter ? 1 : 0) : (part == 1 ? 1 : std::size_t(part));
    if(part == 0 && std::abs(p.x()) < 0.1 && std::abs(p.y()) < 0.1)
      centre = i;
  }
  REQUIRE(centre < n);
  const LS::Regions regions = part_regions(std::move(labels));
  REQUIRE(regions.number_of_regions() == 5);
  // The share of leg 1's points in the segment of the top's centre.
  const auto leg_share_in_top = [&](const std::vector<std::size_t>& labels) {
    std::size_t leg = 0, with_top = 0;
    for(std::size_t i = 0; i < n; ++i)
      if(table.truth[i] == 1)
      {
        ++leg;
        with_top += labels[i] == labels[centre] ? 1 : 0;
      }
    return double(with_top) / double(leg);
  };
  const LS::Graph_cut_options cut;
  LS::Weak_cut_merging_options merging;
  merging.minimum_normalized_cut = 2.5;
  LS::Concave_split_options split, no_split = split;
  CHECK(split.between_rounds);
  no_split.between_rounds = false;
  LS::Graph_cut_options one = cut;
  one.rounds = 1;
  // The setup: after one round, the leg is in the top's segment.
  const std::vector<std::size_t> after_one = LS::refine_segments(table.graph, table.features, regions, stage5_options(one, merging));
  REQUIRE(leg_share_in_top(after_one) > 0.9);
  // Two rounds without the splitting between them keep it there; with it (the default), the
  // leg is a segment of its own again, and the table is its top and legs.
  const std::vector<std::size_t> kept =
    LS::refine_segments(table.graph, table.features, regions, stage5_options(cut, merging, no_split));
  CHECK(leg_share_in_top(kept) > 0.9);
  const std::vector<std::size_t> split_again =
    LS::refine_segments(table.graph, table.features, regions, stage5_options(cut, merging, split));
  CHECK(leg_share_in_top(split_again) < 0.1);
  CHECK(segment_count(split_again) == 5);
  CHECK(LS::rand_index(split_again, table.truth) >= 0.95);
  CHECK(LS::refine_segments(table.graph, table.features, regions, stage5_options(cut, merging)) == split_again);
  // The second round is the splitting of the segments the first round's merging made (those
  // that hold more than one label of its cut; the others are frozen), then one round.
  const std::vector<std::size_t> cut_one = LS::boundary_graph_cut(table.graph, table.features, regions, one);
  REQUIRE(LS::merge_across_weak_cuts(table.graph, table.features, cut_one, merging) == after_one);
  std::set<std::pair<std::size_t, std::size_t> > pieces;  // (segment, label of the cut)
  for(std::size_t i = 0; i < n; ++i)
    pieces.insert({after_one[i], cut_one[i]});
  std::vector<char> frozen(segment_count(after_one), 1);
  std::size_t previous = n;
  for(const auto& piece : pieces)
  {
    if(piece.first == previous)
      frozen[piece.first] = 0;
    previous = piece.first;
  }
  CHECK(!frozen[after_one[centre]]);
  CHECK(std::count(frozen.begin(), frozen.end(), char(1)) == 3);  // legs 2 to 4
  const LS::Regions resplit =
    part_regions(LS::split_at_concave_cuts(table.graph, table.features, after_one, frozen, split));
  CHECK(split_again == LS::refine_segments(table.graph, table.features, resplit, stage5_options(one, merging)));
  // A segment the merging did not make is not split again: the whole table as one region stays
  // whole, though the splitting alone cuts it into its top and legs.
  const LS::Regions whole = part_regions(std::vector<std::size_t>(n, 0));
  REQUIRE(segment_count(LS::split_at_concave_cuts(table.graph, table.features, whole.region_of_point, {}, split)) == 5);
  CHECK(segment_count(LS::refine_segments(table.graph, table.features, whole, stage5_options(cut, merging))) == 1);
  // Splitting off (`enabled` false) is no splitting between rounds either.
  LS::Concave_split_options off = split;
  off.enabled = false;
  CHECK(LS::refine_segments(table.graph, table.features, regions, stage5_options(cut, merging, off)) == kept);
}

TEST_CASE("stage 5: the restricted alpha expansion finds CGAL's labels", "[stage5]")
{
  // Random Potts problems on a 12 x 12 grid with 5 labels. Restricting the move of a label to
  // the points where it is allowed solves the same expansion moves as
  // CGAL::alpha_expansion_graphcut() over the whole graph (a forbidden label costs more than
  // any move can save), so the labels are the same; with real-valued random costs no two cuts tie.
  const std::size_t side = 12, N = side * side, K = 5;
  const double forbidden = 1e6;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(0., 1.);
  const std::vector<std::pair<std::size_t, std::size_t> > edges = grid_edges(side, false);
  for(const double forbidden_share : {0., 0.5})
    for(int trial = 0; trial < 5; ++trial)
    {
      std::vector<double> edge_costs(edges.size());
      for(double& w : edge_costs)
        w = 0.5 * uniform(random);
      std::vector<std::vector<double> > cost(K, std::vector<double>(N));
      std::vector<std::size_t> start(N);
      for(std::size_t i = 0; i < N; ++i)
      {
        start[i] = std::size_t(uniform(random) * K) % K;
        for(std::size_t l = 0; l < K; ++l)
          cost[l][i] = l != start[i] && uniform(random) < forbidden_share ? forbidden : 2. * uniform(random);
      }
      std::vector<std::size_t> ours = start, theirs = start;
      LS::internal::restricted_alpha_expansion(edges, edge_costs, cost, ours, forbidden);
      CGAL::alpha_expansion_graphcut(edges, edge_costs, cost, theirs);
      CHECK(ours == theirs);
      // And the energy went down, with no forbidden label taken.
      const auto energy = [&](const std::vector<std::size_t>& l) {
        double e = 0.;
        for(std::size_t i = 0; i < N; ++i)
          e += cost[l[i]][i];
        for(std::size_t k = 0; k < edges.size(); ++k)
          e += l[edges[k].first] != l[edges[k].second] ? edge_costs[k] : 0.;
        return e;
      };
      CHECK(energy(ours) < energy(start));
      CHECK(energy(ours) < forbidden);
    }
}

namespace {

double potts_energy(const std::vector<std::pair<std::size_t, std::size_t> >& edges, const std::vector<double>& edge_costs,
                    const std::vector<std::vector<double> >& cost, const std::vector<std::size_t>& labels)
{
  double e = 0.;
  for(std::size_t i = 0; i < labels.size(); ++i)
    e += cost[labels[i]][i];
  for(std::size_t k = 0; k < edges.size(); ++k)
    e += labels[edges[k].first] != labels[edges[k].second] ? edge_costs[k] : 0.;
  return e;
}

// The path 0 - 1 - ... - (n-1) as a neighborhood graph.
LS::Neighborhood_graph path_graph(std::size_t n)
{
  std::vector<std::size_t> offsets(1, 0);
  std::vector<LS::Neighborhood_graph::Index> targets;
  for(std::size_t i = 0; i < n; ++i)
  {
    if(i > 0)
      targets.push_back(LS::Neighborhood_graph::Index(i - 1));
    if(i + 1 < n)
      targets.push_back(LS::Neighborhood_graph::Index(i + 1));
    offsets.push_back(targets.size());
  }
  std::vector<LS::Neighborhood_graph::Point_3> points;
  for(std::size_t i = 0; i < n; ++i)
    points.emplace_back(double(i), 0., 0.);
  return LS::Neighborhood_graph(points, offsets, targets, std::vector<double>(n, 1.), 2);
}

} // namespace

TEST_CASE("stage 5: the alpha expansion cuts where the energy is lowest", "[stage5]")
{
  // A chain of four points: the first two prefer label 0, the last two label 1, and the middle
  // edge is cheap to cut. From all 0, the expansion of label 1 takes the last two points.
  const std::vector<std::pair<std::size_t, std::size_t> > edges = {{0, 1}, {1, 2}, {2, 3}};
  const std::vector<double> edge_costs = {1., 0.1, 1.};
  const std::vector<std::vector<double> > cost = {{0., 0., 1., 1.}, {3., 3., 0., 0.}};
  std::vector<std::size_t> labels(4, 0);
  LS::internal::restricted_alpha_expansion(edges, edge_costs, cost, labels, 1e6);
  CHECK(labels == std::vector<std::size_t>({0, 0, 1, 1}));
  // When every cut costs more than the last two points save (2), everything stays 0.
  const std::vector<double> dear = {1.5, 2.5, 1.5};
  labels.assign(4, 0);
  LS::internal::restricted_alpha_expansion(edges, dear, cost, labels, 1e6);
  CHECK(labels == std::vector<std::size_t>(4, 0));
}

TEST_CASE("stage 5: the alpha expansion finds the optimum of two labels and stays within twice the "
          "optimum of more, never raising the energy",
          "[stage5]")
{
  // Boykov, Veksler and Zabih (2001): with two labels a labelling no expansion move improves is
  // a global minimum; with more labels and Potts costs its energy is at most twice the minimum.
  // Checked by brute force over every labelling of random problems on a 3 x 3 grid with
  // diagonals, some labels forbidden on some points.
  const std::size_t side = 3, N = side * side;
  const double forbidden = 1e6;
  const std::vector<std::pair<std::size_t, std::size_t> > edges = grid_edges(side, true);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> uniform(0., 1.);
  for(const std::size_t K : {std::size_t(2), std::size_t(3)})
    for(int trial = 0; trial < 20; ++trial)
    {
      std::vector<double> edge_costs(edges.size());
      for(double& w : edge_costs)
        w = uniform(random);
      std::vector<std::vector<double> > cost(K, std::vector<double>(N));
      std::vector<std::size_t> start(N);
      for(std::size_t i = 0; i < N; ++i)
      {
        start[i] = std::size_t(uniform(random) * K) % K;
        for(std::size_t l = 0; l < K; ++l)
          cost[l][i] = l != start[i] && uniform(random) < 0.2 ? forbidden : 2. * uniform(random);
      }
      double minimum = std::numeric_limits<double>::infinity();
      std::vector<std::size_t> labelling(N, 0);
      for(std::size_t code = 0, count = std::size_t(std::pow(double(K), double(N))); code < count; ++code)
      {
        for(std::size_t i = 0, c = code; i < N; ++i, c /= K)
          labelling[i] = c % K;
        minimum = (std::min)(minimum, potts_energy(edges, edge_costs, cost, labelling));
      }
      std::vector<std::size_t> labels = start;
      LS::internal::restricted_alpha_expansion(edges, edge_costs, cost, labels, forbidden);
      const double energy = potts_energy(edges, edge_costs, cost, labels);
      CHECK(energy <= potts_energy(edges, edge_costs, cost, start));
      if(K == 2)
        CHECK(energy == Approx(minimum).epsilon(1e-12));
      else
        CHECK(energy <= 2. * minimum + 1e-12);
    }
}

TEST_CASE("stage 5: segments split into connected pieces, small pieces join the larger neighbor, "
          "ids follow the first point",
          "[stage5]")
{
  const LS::Neighborhood_graph path = path_graph(10);
  typedef std::vector<std::size_t> Labels;
  // Label 7 in two pieces: two segments; ids by first appearance.
  CHECK(LS::internal::split_disconnected_segments(path, Labels({7, 7, 7, 3, 3, 3, 7, 7, 7, 7}), 1) ==
        Labels({0, 0, 0, 1, 1, 1, 2, 2, 2, 2}));
  // A piece below the minimum size between two others, one edge to each: it joins the larger.
  CHECK(LS::internal::split_disconnected_segments(path, Labels({5, 5, 5, 9, 4, 4, 4, 4, 4, 4}), 2) ==
        Labels({0, 0, 0, 1, 1, 1, 1, 1, 1, 1}));
  // A small piece at the end of the path joins its only neighbor, wherever its label occurs.
  CHECK(LS::internal::split_disconnected_segments(path, Labels({1, 2, 2, 2, 2, 1, 1, 1, 1, 1}), 2) ==
        Labels({0, 0, 0, 0, 0, 1, 1, 1, 1, 1}));
}
