// Robustness (issue 9): hostile input through the public API and through the lcch_segment
// program, and cancellation. Every case has one defined outcome, listed in doc/robustness.md:
// an Invalid_input_error whose message names the problem (and nothing written), or a valid
// labelling of every input point (ids 0..K-1, all used, input order). Bad-input cases already
// covered by test_stage01.cpp (stages 0-1, read_point_set) and test_pipeline.cpp are not
// repeated here.

#include <catch2/catch.hpp>

#include <CGAL/LCCH_segmentation/io.h>
#include <CGAL/LCCH_segmentation/rand_index.h>
#include <CGAL/LCCH_segmentation/sample_shapes.h>
#include <CGAL/LCCH_segmentation/segment_point_set.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Surface_mesh.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <mutex>
#include <numeric>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace LS = CGAL::LCCH_segmentation;
namespace LP = CGAL::LCCH_segmentation::parameters;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Point_set_3<Point> Point_set;

namespace {

constexpr int sentinel = -7;

// What segment_point_set did: an error message, or the labels of every point.
struct Outcome
{
  bool error = false;
  std::string message;
  std::size_t segments = 0;
  std::vector<int> labels;
  bool untouched = true; // every label still the sentinel
  LS::Segmentation_report report;
};

Point_set make_point_set(const std::vector<Point>& points, const std::vector<Vector>* normals = nullptr)
{
  Point_set ps;
  if(normals != nullptr)
    ps.add_normal_map();
  for(std::size_t i = 0; i < points.size(); ++i)
    if(normals != nullptr)
      ps.insert(points[i], (*normals)[i]);
    else
      ps.insert(points[i]);
  return ps;
}

template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename NP = LP::Default_named_parameters>
Outcome segment(const Point_set& ps, const NP& extra = LP::default_values())
{
  Outcome r;
  Point_set copy = ps;
  auto label = copy.add_property_map<int>("segment", sentinel).first;
  try
  {
    r.segments = LS::segment_point_set<ConcurrencyTag>(copy, label, LP::combine(LP::segmentation_report(&r.report), extra));
  }
  catch(const LS::Invalid_input_error& e)
  {
    r.error = true;
    r.message = e.what();
  }
  for(auto idx : copy)
  {
    r.labels.push_back(label[idx]);
    r.untouched = r.untouched && label[idx] == sentinel;
  }
  return r;
}

template <typename NP = LP::Default_named_parameters>
Outcome segment(const std::vector<Point>& points, const std::vector<Vector>* normals = nullptr,
                const NP& extra = LP::default_values())
{
  return segment(make_point_set(points, normals), extra);
}

// The valid labelling: no error, every point labelled, ids 0..K-1 all used.
void check_labelling(const Outcome& r, std::size_t n)
{
  INFO(r.message);
  REQUIRE(!r.error);
  REQUIRE(r.labels.size() == n);
  REQUIRE(r.segments >= 1);
  std::vector<char> used(r.segments, 0);
  for(int l : r.labels)
  {
    REQUIRE(l >= 0);
    REQUIRE(std::size_t(l) < r.segments);
    used[std::size_t(l)] = 1;
  }
  CHECK(std::count(used.begin(), used.end(), 0) == 0);
}

// The error outcome: Invalid_input_error whose message holds `words`, nothing written.
void check_error(const Outcome& r, const std::string& words)
{
  INFO(r.message);
  CHECK(r.error);
  CHECK(r.message.find(words) != std::string::npos);
  CHECK(r.untouched);
}

std::vector<Point> sample(LS::Sample_shape shape, std::size_t n, unsigned int seed = 1)
{
  return LS::generate_sample_shape<K>(shape, n, seed).points;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Degenerate geometry
// ---------------------------------------------------------------------------------------------

TEST_CASE("Too few points, two points, all identical: an error naming the count", "[robustness][degenerate]")
{
  check_error(segment(std::vector<Point>{Point(0, 0, 0), Point(1, 0, 0)}), "at least 17");
  check_error(segment(std::vector<Point>(16, Point(0, 0, 0))), "distinct points");
  // 17 distinct points is the least that works with k = 16.
  std::vector<Point> line17;
  for(int i = 0; i < 17; ++i)
    line17.emplace_back(double(i), 0.5 * double(i * i % 7), double(i % 3));
  check_labelling(segment(line17), 17);
  // The count is of distinct points: 20 points with 4 distinct ones.
  std::vector<Point> few;
  for(int i = 0; i < 20; ++i)
    few.emplace_back(double(i % 4), 0., 0.);
  check_error(segment(few), "4 distinct points");
  // number_of_neighbors larger than the input.
  check_error(segment(sample(LS::Sample_shape::sphere, 100), nullptr, LP::number_of_neighbors(200)), "at least 201");
}

TEST_CASE("All collinear, all coplanar, open surfaces: every point labelled", "[robustness][degenerate]")
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1., 1.);
  SECTION("collinear, evenly and randomly spaced")
  {
    std::vector<Point> line, random_line;
    for(int i = 0; i < 500; ++i)
    {
      line.emplace_back(0.01 * i, 0.02 * i, -0.03 * i);
      const double t = u(rng);
      random_line.emplace_back(t, 2. * t, 3. * t);
    }
    check_labelling(segment(line), line.size());
    check_labelling(segment(random_line), random_line.size());
  }
  SECTION("coplanar: a square and a tilted random patch")
  {
    std::vector<Point> grid, tilted;
    for(int i = 0; i < 40; ++i)
      for(int j = 0; j < 40; ++j)
      {
        grid.emplace_back(0.1 * i, 0.1 * j, 0.);
        const double a = u(rng), b = u(rng);
        tilted.emplace_back(a, b, 0.3 * a - 0.7 * b + 2.);
      }
    const Outcome g = segment(grid);
    check_labelling(g, grid.size());
    CHECK(g.segments == 1); // one plane is one part
    const Outcome t = segment(tilted);
    check_labelling(t, tilted.size());
    CHECK(t.segments == 1);
  }
  SECTION("an open hemisphere and an open cylinder, whose SDF rays escape")
  {
    std::vector<Point> hemisphere, tube;
    for(int i = 0; i < 3000; ++i)
    {
      Vector d(u(rng), u(rng), u(rng));
      while(d.squared_length() < 1e-4 || d.squared_length() > 1.)
        d = Vector(u(rng), u(rng), u(rng));
      d = d / std::sqrt(d.squared_length());
      hemisphere.push_back(CGAL::ORIGIN + Vector(d.x(), d.y(), std::abs(d.z())));
      const double angle = 3.14159265358979 * u(rng);
      tube.emplace_back(std::cos(angle), std::sin(angle), 2. * u(rng));
    }
    for(const auto* cloud : {&hemisphere, &tube})
    {
      const Outcome r = segment(*cloud);
      check_labelling(r, cloud->size());
      CHECK(r.segments <= 3);
    }
  }
}

TEST_CASE("NaN and infinite coordinates and normals through segment_point_set: an error naming the point",
          "[robustness][non_finite]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::sphere, 1000, 2);
  for(double bad : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::quiet_NaN()})
  {
    std::vector<Point> pts = cloud.points;
    pts[123] = Point(1., bad, 0.);
    check_error(segment(pts), "point 123 has a non-finite coordinate");
    std::vector<Vector> normals = cloud.normals;
    normals[77] = Vector(0., 0., bad);
    check_error(segment(cloud.points, &normals), "normal of point 77 is not finite");
  }
  // Finite coordinates whose squares overflow: an error; up to 1e100, a labelling.
  std::vector<Point> huge = cloud.points;
  huge[5] = Point(1e300, 0., 0.);
  check_error(segment(huge), "point 5 has a coordinate of magnitude above 1e100");
  for(double scale : {1e60, 1e99, 1e-100, 1e-300})
  {
    INFO("scale " << scale);
    std::vector<Point> scaled = cloud.points;
    for(Point& p : scaled)
      p = Point(p.x() * scale, p.y() * scale, p.z() * scale);
    const Outcome s = segment(scaled);
    check_labelling(s, scaled.size());
    CHECK(s.segments == 1);
  }
}

TEST_CASE("Duplicates mixed in: every copy labelled like its first occurrence", "[robustness][duplicates]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::snowman, 3000, 6);
  std::vector<Point> pts;
  std::vector<Vector> normals;
  std::mt19937 rng(5);
  // Each point 1 to 3 times, copies shuffled among the others, one point 50 times (more than k);
  // the copies' normals have other lengths than their first occurrence's.
  std::vector<std::size_t> origin;
  for(std::size_t i = 0; i < cloud.points.size(); ++i)
  {
    const std::size_t copies = 1 + rng() % 3;
    for(std::size_t c = 0; c < copies; ++c)
    {
      pts.push_back(cloud.points[i]);
      normals.push_back(cloud.normals[i] * double(c + 1)); // not unit, same direction
      origin.push_back(i);
    }
  }
  for(int c = 0; c < 50; ++c)
  {
    pts.push_back(cloud.points[10]);
    normals.push_back(cloud.normals[10]);
    origin.push_back(10);
  }
  std::vector<std::size_t> order(pts.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<Point> shuffled;
  std::vector<Vector> shuffled_normals;
  std::vector<std::size_t> shuffled_origin;
  for(std::size_t i : order)
  {
    shuffled.push_back(pts[i]);
    shuffled_normals.push_back(normals[i]);
    shuffled_origin.push_back(origin[i]);
  }
  const std::vector<Vector>* no_normals = nullptr;
  for(const std::vector<Vector>* n : {no_normals, static_cast<const std::vector<Vector>*>(&shuffled_normals)})
  {
    const Outcome r = segment(shuffled, n);
    check_labelling(r, shuffled.size());
    CHECK(r.report.distinct_points == cloud.points.size());
    std::vector<int> first(cloud.points.size(), -1);
    for(std::size_t i = 0; i < shuffled.size(); ++i)
    {
      int& f = first[shuffled_origin[i]];
      if(f < 0)
        f = r.labels[i];
      CHECK(r.labels[i] == f);
    }
    // The shape is still found: the duplicates do not change the parts.
    CHECK(LS::rand_index(first, cloud.labels) > 0.9);
  }
}

TEST_CASE("Points of magnitude 1 and 1e37 in one cloud: every point labelled", "[robustness][outlier]")
{
  // Fuzzer finding (test/fuzz/corpus/regression_sdf_degenerate_ray): from a point at 1e37 a ray
  // with a unit direction is two equal points, a degenerate ray that CGAL's intersection rejects
  // (a precondition; undefined with assertions off).
  std::vector<Point> pts = sample(LS::Sample_shape::sphere, 300, 4);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> exponent(15., 37.);
  for(int i = 0; i < 20; ++i)
    pts.emplace_back(std::pow(10., exponent(rng)), -std::pow(10., exponent(rng)), std::pow(10., exponent(rng)));
  for(int k : {3, 5, 16})
  {
    INFO("k " << k);
    check_labelling(segment(pts, nullptr, LP::number_of_neighbors(k)), pts.size());
  }
}

TEST_CASE("One far outlier gets a label and does not change the others", "[robustness][outlier]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::dumbbell, 4000, 7);
  const Outcome base = segment(cloud.points);
  check_labelling(base, cloud.points.size());
  for(double distance : {1e3, 1e8})
  {
    std::vector<Point> pts = cloud.points;
    pts.insert(pts.begin() + 1234, Point(distance, -distance, 0.5 * distance));
    const Outcome r = segment(pts);
    INFO("outlier at " << distance);
    check_labelling(r, pts.size());
    std::vector<int> rest(r.labels);
    rest.erase(rest.begin() + 1234);
    CHECK(LS::rand_index(rest, base.labels) > 0.99);
  }
}

TEST_CASE("Twenty scattered far outliers get labels and do not change the others", "[robustness][outlier]")
{
  // More outliers than k + 1 = 17: some are each other's neighbors and can make regions of
  // their own, the case where stage 3 has no fitted point in a region.
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::dumbbell, 4000, 7);
  const Outcome base = segment(cloud.points);
  check_labelling(base, cloud.points.size());
  std::vector<Point> pts = cloud.points;
  for(int o = 0; o < 20; ++o)
    pts.emplace_back(1e3 * (1 + o), -2e3 * (1 + o % 3), 5e2 * (1 + o % 7));
  const Outcome r = segment(pts);
  check_labelling(r, pts.size());
  const std::vector<int> rest(r.labels.begin(), r.labels.begin() + std::ptrdiff_t(cloud.points.size()));
  CHECK(LS::rand_index(rest, base.labels) > 0.99);
}

TEST_CASE("Coordinate scales of 1e-6 and 1e6 and a far translation give the same parts", "[robustness][scale]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::snowman, 4000, 8);
  const Outcome base = segment(cloud.points);
  check_labelling(base, cloud.points.size());
  for(double scale : {1e-6, 1e6})
  {
    INFO("scale " << scale);
    std::vector<Point> pts;
    for(const Point& p : cloud.points)
      pts.emplace_back(p.x() * scale, p.y() * scale, p.z() * scale);
    const Outcome r = segment(pts);
    check_labelling(r, pts.size());
    CHECK(r.segments == base.segments);
    CHECK(LS::rand_index(r.labels, base.labels) > 0.99);
  }
  // Far from the origin, coordinates keep about 8 of their 16 digits for the shape, enough.
  std::vector<Point> far;
  for(const Point& p : cloud.points)
    far.emplace_back(p.x() + 1e7, p.y() - 1e7, p.z() + 1e7);
  const Outcome f = segment(far);
  check_labelling(f, far.size());
  CHECK(LS::rand_index(f.labels, base.labels) > 0.97);
}

// ---------------------------------------------------------------------------------------------
// Normals
// ---------------------------------------------------------------------------------------------

TEST_CASE("Normals missing, all zero, not unit or randomly flipped", "[robustness][normals]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::snowman, 4000, 9);
  const Outcome exact = segment(cloud.points, &cloud.normals);
  check_labelling(exact, cloud.points.size());
  CHECK(!exact.report.normals_estimated);

  // Missing: estimated.
  const Outcome missing = segment(cloud.points);
  check_labelling(missing, cloud.points.size());
  CHECK(missing.report.normals_estimated);

  // All zero in the API: an error naming the first point (read_point_set drops such a map instead).
  std::vector<Vector> zero(cloud.points.size(), CGAL::NULL_VECTOR);
  check_error(segment(cloud.points, &zero), "normal of point 0 is zero");

  // Not unit: lengths from 1e-6 to 1e6 give the labels of the unit normals.
  std::mt19937 rng(11);
  std::vector<Vector> scaled = cloud.normals;
  for(Vector& n : scaled)
    n = n * std::pow(10., double(int(rng() % 13) - 6));
  const Outcome s = segment(cloud.points, &scaled);
  check_labelling(s, cloud.points.size());
  CHECK(s.labels == exact.labels);

  // Randomly flipped: given normals are trusted, not re-oriented; the outcome is a valid labelling
  // (whose quality is not promised), the same for the same input.
  std::vector<Vector> flipped = cloud.normals;
  for(Vector& n : flipped)
    if(rng() % 2)
      n = -n;
  const Outcome f1 = segment(cloud.points, &flipped);
  const Outcome f2 = segment(cloud.points, &flipped);
  check_labelling(f1, cloud.points.size());
  CHECK(f1.labels == f2.labels);
}

TEST_CASE("Normal neighborhoods too small for a jet or larger than the input: an error, never a bad fit",
          "[robustness][normals]")
{
  // Fuzzer finding (test/fuzz/corpus/regression_k4_jet_needs_6_points): with
  // number_of_neighbors(4) the jet fitting of normals got 4 points for 6 coefficients (a CGAL
  // precondition; garbage with assertions off). The normal neighborhoods now default to at least 6.
  const auto pts = sample(LS::Sample_shape::sphere, 40);
  const Outcome small_k = segment(pts, nullptr, LP::number_of_neighbors(4));
  check_labelling(small_k, pts.size());
  CHECK(small_k.report.normals_estimated);
  LS::Segmentation_options jet;
  jet.number_of_normal_neighbors = 4;
  check_error(segment(pts, nullptr, LP::segmentation_options(jet)), "number_of_normal_neighbors must be at least 6");
  check_error(segment(std::vector<Point>(pts.begin(), pts.begin() + 6), nullptr, LP::number_of_neighbors(4)),
              "at least 7 are needed");
  jet.number_of_normal_neighbors = 100;
  check_error(segment(pts, nullptr, LP::segmentation_options(jet)), "at least 101 are needed");
  // Given normals need no jet: 6 points with k = 4 and normals are segmented.
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::sphere, 6, 1);
  check_labelling(segment(cloud.points, &cloud.normals, LP::number_of_neighbors(4)), 6);
}

// ---------------------------------------------------------------------------------------------
// Several objects; output maps
// ---------------------------------------------------------------------------------------------

TEST_CASE("Several disconnected objects: no segment spans two of them", "[robustness][objects]")
{
  std::vector<Point> pts;
  std::vector<int> object;
  const std::vector<LS::Sample_shape> shapes = {LS::Sample_shape::sphere, LS::Sample_shape::dumbbell,
                                                LS::Sample_shape::ellipsoid, LS::Sample_shape::cup};
  for(std::size_t o = 0; o < shapes.size(); ++o)
    for(const Point& p : sample(shapes[o], 2500, unsigned(o + 1)))
    {
      pts.emplace_back(p.x() + 5. * double(o), p.y() + (o % 2 ? 3. : 0.), p.z());
      object.push_back(int(o));
    }
  const Outcome r = segment(pts);
  check_labelling(r, pts.size());
  std::vector<std::set<int>> objects_of_label(r.segments);
  for(std::size_t i = 0; i < pts.size(); ++i)
    objects_of_label[std::size_t(r.labels[i])].insert(object[i]);
  for(const auto& s : objects_of_label)
    CHECK(s.size() == 1);
  CHECK(r.segments >= shapes.size());
  // A single sphere is one part, also among others.
  std::set<int> sphere_labels;
  for(std::size_t i = 0; i < pts.size(); ++i)
    if(object[i] == 0)
      sphere_labels.insert(r.labels[i]);
  CHECK(sphere_labels.size() == 1);
}

TEST_CASE("An output map shorter than the input, or too narrow for the ids: an error, nothing written",
          "[robustness][output_map]")
{
  const auto pts = sample(LS::Sample_shape::snowman, 2000);
  Point_set ps = make_point_set(pts);
  // The label map of a smaller point set.
  Point_set smaller = make_point_set(std::vector<Point>(pts.begin(), pts.begin() + 1500));
  auto short_map = smaller.add_property_map<int>("segment", sentinel).first;
  CHECK_THROWS_WITH(LS::segment_point_set(ps, short_map), Catch::Contains("label map holds 1500 values") &&
                                                            Catch::Contains("500 of its 2000 points"));
  for(auto idx : smaller)
    CHECK(short_map[idx] == sentinel);
  // A map of the same size works (a label map need not belong to the point set).
  Point_set same = make_point_set(pts);
  auto same_map = same.add_property_map<int>("segment", sentinel).first;
  CHECK(LS::segment_point_set(ps, same_map) >= 1);
  for(auto idx : same)
    CHECK(same_map[idx] >= 0);

  // 200 separate small blobs: at least 200 segments, more than a signed char holds.
  std::vector<Point> blobs;
  std::mt19937 rng(2);
  std::normal_distribution<double> g(0., 0.05);
  for(int b = 0; b < 200; ++b)
    for(int i = 0; i < 30; ++i)
      blobs.emplace_back(double(b % 20) * 10. + g(rng), double(b / 20) * 10. + g(rng), g(rng));
  Point_set many = make_point_set(blobs);
  auto narrow = many.add_property_map<std::int8_t>("segment", std::int8_t(sentinel)).first;
  CHECK_THROWS_WITH(LS::segment_point_set(many, narrow), Catch::Contains("cannot hold the") &&
                                                           Catch::Contains("largest value is 127"));
  for(auto idx : many)
    CHECK(narrow[idx] == std::int8_t(sentinel));
  auto wide = many.add_property_map<std::int16_t>("wide", std::int16_t(sentinel)).first;
  CHECK(LS::segment_point_set(many, wide) >= 200);
}

// ---------------------------------------------------------------------------------------------
// Cancellation
// ---------------------------------------------------------------------------------------------

namespace {

// The advancement values of the callback calls of one uncancelled run.
template <typename ConcurrencyTag>
std::vector<double> calls_of_full_run(const Point_set& ps, double& seconds)
{
  std::vector<double> calls;
  std::mutex mutex;
  Point_set copy = ps;
  auto label = copy.add_property_map<int>("segment", sentinel).first;
  const auto start = std::chrono::steady_clock::now();
  LS::segment_point_set<ConcurrencyTag>(copy, label, LP::callback(std::function<bool(double)>([&](double t) {
                                          std::lock_guard<std::mutex> lock(mutex);
                                          calls.push_back(t);
                                          return true;
                                        })));
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return calls;
}

template <typename ConcurrencyTag>
void check_cancellation(const Point_set& ps)
{
  double full_seconds = 0.;
  const std::vector<double> calls = calls_of_full_run<ConcurrencyTag>(ps, full_seconds);
  REQUIRE(calls.size() >= 8);
  CHECK(calls.back() == 1.);
  // Stop at the first, middle and last call of each stage's window of advancement
  // (0-0.3 neighborhoods and normals, 0.3-0.35 features, 0.35-0.4 clustering, 0.4-0.5 variational
  // merging, 0.5-0.9 SDF, 0.9-1 graph cut), and at every call when there are few.
  const std::vector<double> windows = {0., 0.3 + 1e-12, 0.35 + 1e-12, 0.4 + 1e-12, 0.5 + 1e-12, 0.9 + 1e-12, 1. + 1e-12};
  std::set<std::size_t> stops;
  for(std::size_t w = 0; w + 1 < windows.size(); ++w)
  {
    std::vector<std::size_t> in;
    for(std::size_t c = 0; c < calls.size(); ++c)
      if(calls[c] >= windows[w] && calls[c] < windows[w + 1])
        in.push_back(c);
    INFO("window " << windows[w]);
    CHECK(!in.empty()); // every stage reports at least once
    if(!in.empty())
    {
      stops.insert(in[in.size() / 2]);
#ifndef LCCH_SANITIZED
      // Under the sanitizers (the sanitized_tests sub-build) one stop per stage is enough to
      // check for leaks, and three took 455 s of the CI budget.
      stops.insert(in.front());
      stops.insert(in.back());
#endif
    }
  }
#ifndef LCCH_SANITIZED
  if(calls.size() <= 40)
#else
  if(false)
#endif
    for(std::size_t c = 0; c < calls.size(); ++c)
      stops.insert(c);

  for(std::size_t stop : stops)
  {
    INFO("stop at call " << stop << " of " << calls.size() << " of the full run (advancement " << calls[stop] << ")");
    Point_set copy = ps;
    auto label = copy.add_property_map<int>("segment", sentinel).first;
    std::atomic<int> inside(0);
    std::atomic<bool> overlapped(false), called_after_false(false), decreasing(false);
    // The number of calls of a parallel run varies (CGAL's jet fitting reports from a helper
    // thread on a timer): stop at the first call that reaches the advancement of call `stop`.
    const double threshold = calls[stop];
    std::size_t falses = 0;
    double last = -1.;
    std::chrono::steady_clock::time_point stopped_at = std::chrono::steady_clock::now();
    const std::function<bool(double)> callback = [&](double t) {
      if(inside++ != 0)
        overlapped = true;
      if(falses > 0)
        called_after_false = true;
      if(t < last)
        decreasing = true;
      last = t;
      const bool go_on = t < threshold;
      if(!go_on)
      {
        ++falses;
        stopped_at = std::chrono::steady_clock::now();
      }
      --inside;
      return go_on;
    };
    LS::Segmentation_report report;
    report.number_of_segments = 12345;
    const std::size_t K_segments = LS::segment_point_set<ConcurrencyTag>(
      copy, label, LP::combine(LP::callback(callback), LP::segmentation_report(&report)));
    const double after =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - stopped_at).count();
    CHECK(K_segments == 0);
    CHECK(falses == 1);
    CHECK(!called_after_false);
    CHECK(!overlapped);
    CHECK(!decreasing);
    CHECK(report.number_of_segments == 12345); // the report is not written either
    std::size_t touched = 0;
    for(auto idx : copy)
      touched += label[idx] != sentinel;
    CHECK(touched == 0);
    // Promptly: what remains after the false is a small part of a whole run.
    CHECK(after < 0.25 * full_seconds + 0.05);
  }
}

} // namespace

TEST_CASE("A callback returning false stops every stage promptly and leaves the output untouched",
          "[robustness][cancel]")
{
  // 12,000 points: three kNN chunks, the jet fitting and the SDF rays report several times.
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::snowman, 12000, 3);
  const Point_set ps = make_point_set(cloud.points);
  SECTION("sequential") { check_cancellation<CGAL::Sequential_tag>(ps); }
  SECTION("parallel") { check_cancellation<CGAL::Parallel_if_available_tag>(ps); }
  SECTION("given normals")
  {
    const Point_set with_normals = make_point_set(cloud.points, &cloud.normals);
    check_cancellation<CGAL::Sequential_tag>(with_normals);
  }
}

TEST_CASE("Parallel reports never overlap and never go back, on a cloud large enough for parallel reports",
          "[robustness][cancel]")
{
  // 40,000 points: the kNN search reports from worker threads (every 8th chunk of 4096 points)
  // and so do the SDF rays (every 4th chunk of 256 samples).
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::dumbbell, 40000, 4);
  Point_set ps = make_point_set(cloud.points);
  auto label = ps.add_property_map<int>("segment", sentinel).first;
  std::atomic<int> inside(0);
  std::atomic<bool> overlapped(false);
  double last = -1.;
  bool decreasing = false;
  std::size_t calls = 0;
  const std::function<bool(double)> callback = [&](double t) {
    if(inside++ != 0)
      overlapped = true;
    std::this_thread::sleep_for(std::chrono::microseconds(200)); // widen the window of a race
    decreasing = decreasing || t < last;
    last = t;
    ++calls;
    --inside;
    return true;
  };
  CHECK(LS::segment_point_set<CGAL::Parallel_if_available_tag>(ps, label, LP::callback(callback)) >= 1);
  CHECK(!overlapped);
  CHECK(!decreasing);
  CHECK(last == 1.);
  CHECK(calls > 10);
}

// ---------------------------------------------------------------------------------------------
// Hostile files, through read_point_set and through the lcch_segment program
// ---------------------------------------------------------------------------------------------

namespace {

// A folder of this process's own under the system's temporary folder, removed at exit (each test
// case runs in a process of its own under CTest).
struct Temporary_directory
{
  std::filesystem::path path;
  Temporary_directory()
    : path(std::filesystem::temp_directory_path() / ("lcch_robustness_" + std::to_string(std::random_device()())))
  {
    std::filesystem::create_directories(path);
  }
  ~Temporary_directory()
  {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

std::filesystem::path temporary_directory()
{
  static const Temporary_directory dir;
  return dir.path;
}

std::string write_file(const std::string& name, const std::string& content)
{
  const std::filesystem::path path = temporary_directory() / name;
  std::ofstream out(path, std::ios::binary);
  out << content;
  return path.string();
}

std::string read_error(const std::string& path)
{
  Point_set ps;
  try
  {
    LS::read_point_set(path, ps);
  }
  catch(const LS::Invalid_input_error& e)
  {
    CHECK(ps.empty());
    return e.what();
  }
  return "no error, " + std::to_string(ps.size()) + " points";
}

std::string ascii_ply(const std::string& vertex_properties, std::size_t count, const std::string& body)
{
  return "ply\nformat ascii 1.0\nelement vertex " + std::to_string(count) + "\n" + vertex_properties +
         "end_header\n" + body;
}

const std::string xyz_float = "property float x\nproperty float y\nproperty float z\n";

// `n` points of a sphere of radius 1 with outward normals, one per line "x y z nx ny nz".
std::vector<std::array<double, 6>> sphere_rows(std::size_t n, unsigned int seed = 1)
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::sphere, n, seed);
  std::vector<std::array<double, 6>> rows;
  for(std::size_t i = 0; i < n; ++i)
    rows.push_back({cloud.points[i].x(), cloud.points[i].y(), cloud.points[i].z(), cloud.normals[i].x(),
                    cloud.normals[i].y(), cloud.normals[i].z()});
  return rows;
}

std::string text_rows(const std::vector<std::array<double, 6>>& rows, std::size_t columns)
{
  std::ostringstream out;
  out.precision(17);
  for(const auto& r : rows)
  {
    for(std::size_t c = 0; c < columns; ++c)
      out << (c ? " " : "") << r[c];
    out << "\n";
  }
  return out.str();
}

} // namespace

TEST_CASE("Hostile PLY, OFF, XYZ and PWN files: read_point_set names the problem, never crashes",
          "[robustness][io]")
{
  const auto contains = [](const std::string& text, const std::string& words) {
    INFO(text);
    return text.find(words) != std::string::npos;
  };
  // Wrong property types: CGAL 5.5 dereferences a null pointer on these in release builds.
  for(const char* type : {"int", "uchar", "short", "uint", "char", "ushort", "int32"})
    CHECK(contains(read_error(write_file(std::string("type_") + type + ".ply",
                                         ascii_ply(std::string("property ") + type + " x\nproperty float y\nproperty float z\n",
                                                   3, "0 0 0\n1 0 0\n0 1 0\n"))),
                   std::string("'x' is of type '") + type + "'"));
  CHECK(contains(read_error(write_file("list_x.ply", ascii_ply("property list uchar float x\nproperty float y\nproperty float z\n", 1,
                                                              "1 0 0 0\n"))),
                 "'x' is a list"));
  CHECK(contains(read_error(write_file("uchar_normal.ply", ascii_ply(xyz_float + "property uchar nx\nproperty float ny\nproperty float nz\n", 1,
                                                                    "0 0 0 0 0 1\n"))),
                 "'nx' is of type 'uchar'"));
  CHECK(contains(read_error(write_file("half_normal.ply", ascii_ply(xyz_float + "property float nx\n", 1, "0 0 0 1\n"))),
                 "normal coordinates but no 'ny'"));
  // Missing coordinates: CGAL 5.5 writes 0 for them.
  CHECK(contains(read_error(write_file("no_z.ply", ascii_ply("property float x\nproperty float y\n", 2, "0 0\n1 1\n"))),
                 "no property 'z'"));
  CHECK(contains(read_error(write_file("no_vertex.ply", "ply\nformat ascii 1.0\nelement point 1\n" + xyz_float +
                                                          "end_header\n0 0 0\n")),
                 "no 'vertex' element"));
  CHECK(contains(read_error(write_file("unknown_type.ply", ascii_ply(xyz_float + "property int64 t\n", 1, "0 0 0 5\n"))),
                 "unknown type 'int64'"));
  CHECK(contains(read_error(write_file("twice.ply", ascii_ply(xyz_float + "property float x\n", 1, "0 0 0 1\n"))),
                 "'x' declared twice"));
  CHECK(contains(read_error(write_file("early_property.ply", "ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\n" +
                                                               xyz_float + "end_header\n0 0 0\n")),
                 "property before any element"));
  CHECK(contains(read_error(write_file("negative.ply", "ply\nformat ascii 1.0\nelement vertex -3\n" + xyz_float + "end_header\n")),
                 "malformed element line"));
  CHECK(contains(read_error(write_file("no_end.ply", "ply\nformat ascii 1.0\nelement vertex 1\n" + xyz_float)),
                 "no 'end_header'"));
  CHECK(contains(read_error(write_file("format.ply", "ply\nformat utf8 1.0\nelement vertex 1\n" + xyz_float +
                                                       "end_header\n0 0 0\n")),
                 "unknown format 'utf8'"));
  // Truncated and over-long bodies: no vertex lost or invented silently.
  CHECK(contains(read_error(write_file("short_ascii.ply", ascii_ply(xyz_float, 3, "0 0 0\n1 0 0\n"))),
                 "truncated"));
  CHECK(contains(read_error(write_file("long_ascii.ply", ascii_ply(xyz_float, 2, "0 0 0\n1 0 0\n0 1 0\n"))),
                 "data after the last of the 2 vertices"));
  std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + xyz_float + "end_header\n";
  const float coordinates[9] = {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f};
  binary.append(reinterpret_cast<const char*>(coordinates), sizeof(coordinates));
  CHECK(contains(read_error(write_file("good_binary.ply", binary)), "no error, 3 points"));
  CHECK(contains(read_error(write_file("short_binary.ply", binary.substr(0, binary.size() - 5))), "truncated"));
  // Fuzzer finding (test/fuzz/corpus/regression_nan_leaves_points): a non-finite coordinate threw
  // but left the points read in the point set; read_error() checks that it is empty.
  std::string nan_binary = binary;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  nan_binary.replace(nan_binary.size() - 4, 4, reinterpret_cast<const char*>(&nan), 4);
  CHECK(contains(read_error(write_file("nan_binary.ply", nan_binary)), "point 2 has a non-finite coordinate"));
  CHECK(contains(read_error(write_file("long_binary.ply", binary + std::string(12, '\x01'))), "data after the last"));
  // Counts that would make the reader allocate gigabytes from a few bytes.
  CHECK(contains(read_error(write_file("huge_count.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n" +
                                                           xyz_float + "end_header\n")),
                 "truncated"));
  CHECK(contains(read_error(write_file("huge_list.ply", ascii_ply(xyz_float + "property list int int junk\n", 2,
                                                                 "0 0 0 0\n1 0 0 1000000000 1\n"))),
                 "declares 1000000000 items"));
  std::string huge_binary_list = "ply\nformat binary_big_endian 1.0\nelement vertex 1\n" + xyz_float +
                                 "property list uint int junk\nend_header\n" + std::string(12, '\0') + "\x7f\xff\xff\xff";
  CHECK(contains(read_error(write_file("huge_binary_list.ply", huge_binary_list)), "truncated"));
  CHECK(contains(read_error(write_file("huge.off", "OFF\n999999999 0 0\n0 0 0\n")), "more than the file holds"));
  CHECK(contains(read_error(write_file("short.off", "OFF\n5 0 0\n0 0 0\n1 0 0\n0 1 0\n1 1 1\n")),
                 "declares 5 vertices, the file holds 4"));
  CHECK(contains(read_error(write_file("counts.off", "OFF\nfive 0 0\n0 0 0\n")), "malformed counts"));
  CHECK(contains(read_error(write_file("good.off", "OFF\n# a comment\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")),
                 "no error, 3 points"));
  // Text formats: a short row is an error (XYZ); infinities written out are not finite.
  CHECK(contains(read_error(write_file("short_row.xyz", "0 0 0\n1 0 0\n0 1\n")), "cannot parse"));
  CHECK(contains(read_error(write_file("inf.xyz", "0 0 0\n1 0 0\ninf 1 0\n")), "cannot parse"));
  CHECK(contains(read_error(write_file("binary_garbage.xyz", std::string("\x00\x01\x02\xff\xfe", 5))), "cannot parse"));
  // The shipped samples still read.
  for(const char* sample_file : {"snowman.ply", "table.ply"})
    CHECK(contains(read_error(std::string(LCCH_SOURCE_DIR) + "/data/" + sample_file), "no error, 20000 points"));
}

TEST_CASE("Every PLY check has its message: the header, the vertices, the ascii and the binary body",
          "[robustness][io]")
{
  const auto ply_error = [](const std::string& name, const std::string& content) {
    const std::string what = read_error(write_file(name, content));
    const std::size_t at = what.find(" as ply: ");
    return at == std::string::npos ? what : what.substr(at + 9);
  };
  const std::string face = "element face 1\nproperty list uchar int vertex_indices\n";
  // The header.
  CHECK(ply_error("magic.ply", "plyx\nformat ascii 1.0\nelement vertex 1\n" + xyz_float + "end_header\n0 0 0\n") ==
        "the first line is not 'ply'");
  CHECK(ply_error("format_line.ply", "ply\nformat ascii\nelement vertex 1\n" + xyz_float + "end_header\n0 0 0\n") ==
        "the second line is not 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
  CHECK(ply_error("empty_line.ply", "ply\nformat ascii 1.0\nelement vertex 1\n\n" + xyz_float + "end_header\n0 0 0\n") ==
        "empty line in the header (header line 4)");
  CHECK(ply_error("float_count.ply", ascii_ply(xyz_float + "property list float int junk\n", 1, "0 0 0 0\n")) ==
        "the count of list 'junk' has type 'float', not an integer type (header line 7)");
  CHECK(ply_error("list_item_type.ply", ascii_ply(xyz_float + "property list uchar int64 junk\n", 1, "0 0 0 0\n")) ==
        "unknown type 'int64' (header line 7)");
  CHECK(ply_error("property_line.ply", ascii_ply(xyz_float + "property list int junk\n", 1, "0 0 0\n")) ==
        "malformed property line (header line 7)");
  CHECK(ply_error("keyword.ply", ascii_ply(xyz_float + "foo bar\n", 1, "0 0 0\n")) ==
        "unknown header keyword 'foo' (header line 7)");
  // The vertices.
  CHECK(ply_error("two_vertex.ply", "ply\nformat ascii 1.0\nelement vertex 1\n" + xyz_float + "element vertex 1\n" +
                                        xyz_float + "end_header\n0 0 0\n0 0 0\n") ==
        "two 'vertex' elements");
  // The ascii body.
  CHECK(ply_error("ascii_no_property.ply", "ply\nformat ascii 1.0\nelement vertex 1\n" + xyz_float +
                                               "element face 2\nend_header\n0 0 0\n") ==
        "element 'face' has no property");
  CHECK(ply_error("ascii_short.ply", ascii_ply(xyz_float, 3, "0 0 0\n1 0 0\n")) ==
        "the file ends in vertex 2 of the 3 its header declares (truncated file)");
  CHECK(ply_error("ascii_list_length.ply", ascii_ply(xyz_float + "property list uchar int junk\n", 1, "0 0 0 x 1\n")) ==
        "list 'junk' of vertex 0 has a bad length 'x'");
  CHECK(ply_error("ascii_list_end.ply", ascii_ply(xyz_float + "property list uchar int junk\n", 1, "0 0 0 3 1 2\n")) ==
        "the file ends in list 'junk' of vertex 0 (truncated file)");
  CHECK(read_error(write_file("ascii_comments_faces.ply", "ply\nformat ascii 1.0\ncomment a\nobj_info b\nelement vertex 3\n" +
                                                              xyz_float + face + "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")) ==
        "no error, 3 points");
  // The binary body.
  std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + xyz_float + "end_header\n";
  const float coordinates[9] = {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f};
  const std::string rows(reinterpret_cast<const char*>(coordinates), sizeof(coordinates));
  CHECK(ply_error("binary_short.ply", binary + rows.substr(0, rows.size() - 5)) ==
        "the file is shorter than the 3 vertex rows its header declares (truncated file)");
  CHECK(ply_error("binary_no_property.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + xyz_float +
                                                "element face 2\nend_header\n" + rows) ==
        "element 'face' has no property");
  CHECK(ply_error("binary_negative_list.ply", "ply\nformat binary_big_endian 1.0\nelement vertex 1\n" + xyz_float +
                                                  "property list short uchar junk\nend_header\n" + std::string(12, '\0') +
                                                  "\xff\xff") ==
        "list 'junk' of vertex 0 has a negative length");
  // A line break after the rows is tolerated, one more byte is not.
  CHECK(read_error(write_file("binary_newline.ply", binary + rows + "\n")) == "no error, 3 points");
  CHECK(read_error(write_file("binary_crlf.ply", binary + rows + "\r\n")) == "no error, 3 points");
  CHECK(ply_error("binary_one_byte.ply", binary + rows + "X") ==
        "data after the last of the 3 vertices and other elements its header declares");
}

#ifdef LCCH_SEGMENT_EXECUTABLE

namespace {

struct Run
{
  int status = -1; // exit status, or -1 when killed by a signal
  std::string out, err;
};

std::string slurp(const std::filesystem::path& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

Run run_lcch_segment(const std::string& input, const std::string& output, const std::string& options = "-q")
{
  const std::filesystem::path out = temporary_directory() / "stdout.txt", err = temporary_directory() / "stderr.txt";
  const std::string command = std::string("'") + LCCH_SEGMENT_EXECUTABLE + "' '" + input + "' -o '" + output + "' " +
                              options + " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int raw = std::system(command.c_str());
  Run r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

// lcch_segment exits 1 with the message on stderr and writes no output.
void check_program_error(const std::string& name, const std::string& content, const std::string& words)
{
  const std::string input = write_file(name, content);
  const std::string output = (temporary_directory() / (name + ".out.ply")).string();
  std::filesystem::remove(output);
  const Run r = run_lcch_segment(input, output);
  INFO(name << ": status " << r.status << ", stderr: " << r.err);
  CHECK(r.status == 1);
  CHECK(r.err.find(words) != std::string::npos);
  CHECK(!std::filesystem::exists(output));
}

// lcch_segment exits 0 and writes every input point, in order, with a label 0..K-1.
void check_program_labels(const std::string& name, const std::string& content, std::size_t count,
                          const std::string& options = "-q")
{
  const std::string input = write_file(name, content);
  // The points as the program reads them (a float PLY property is read as CGAL reads it).
  Point_set in;
  LS::read_point_set(input, in);
  REQUIRE(in.size() == count);
  std::vector<Point> expected(in.points().begin(), in.points().end());
  const std::string output = (temporary_directory() / (name + ".out.ply")).string();
  std::filesystem::remove(output);
  const Run r = run_lcch_segment(input, output, options);
  INFO(name << ": status " << r.status << ", stderr: " << r.err);
  REQUIRE(r.status == 0);
  Point_set ps;
  REQUIRE(CGAL::IO::read_point_set(output, ps));
  REQUIRE(ps.size() == expected.size());
  auto label = ps.property_map<int>("label");
  REQUIRE(label.second);
  std::set<int> used;
  std::size_t i = 0, moved = 0;
  for(auto idx : ps)
  {
    // Positions are written as doubles: exact.
    moved += ps.point(idx) != expected[i++];
    used.insert(label.first[idx]);
  }
  CHECK(moved == 0);
  CHECK(*used.begin() == 0);
  CHECK(std::size_t(*used.rbegin()) + 1 == used.size());
}

// A polygon soup as an OFF file holds it.
struct Soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> faces;
};

// A unit sphere centred at (cx, 0, 0) by latitude and longitude: triangle fans at the poles and,
// between them, quads (or each quad as two triangles). 12 stacks and 16 slices: 178 vertices,
// 192 faces of which 160 quads, or 352 triangles.
Soup uv_sphere(bool quads, double cx = 0.)
{
  const std::size_t stacks = 12, slices = 16;
  const double pi = std::acos(-1.);
  Soup s;
  s.points.push_back({cx, 0., 1.});
  for(std::size_t i = 1; i < stacks; ++i)
    for(std::size_t j = 0; j < slices; ++j)
    {
      const double t = pi * double(i) / double(stacks), p = 2. * pi * double(j) / double(slices);
      s.points.push_back({cx + std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)});
    }
  s.points.push_back({cx, 0., -1.});
  const std::size_t south = s.points.size() - 1;
  const auto at = [&](std::size_t i, std::size_t j) { return 1 + (i - 1) * slices + j % slices; };
  for(std::size_t j = 0; j < slices; ++j)
    s.faces.push_back({0, at(1, j), at(1, j + 1)});
  for(std::size_t i = 1; i + 1 < stacks; ++i)
    for(std::size_t j = 0; j < slices; ++j)
    {
      const std::vector<std::size_t> q = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      if(quads)
        s.faces.push_back(q);
      else
      {
        s.faces.push_back({q[0], q[1], q[2]});
        s.faces.push_back({q[0], q[2], q[3]});
      }
    }
  for(std::size_t j = 0; j < slices; ++j)
    s.faces.push_back({south, at(stacks - 1, j + 1), at(stacks - 1, j)});
  return s;
}

std::string off_text(const Soup& s)
{
  std::ostringstream out;
  out.precision(17);
  out << "OFF\n" << s.points.size() << " " << s.faces.size() << " 0\n";
  for(const auto& p : s.points)
    out << p[0] << " " << p[1] << " " << p[2] << "\n";
  for(const auto& f : s.faces)
  {
    out << f.size();
    for(std::size_t v : f)
      out << " " << v;
    out << "\n";
  }
  return out.str();
}

typedef CGAL::Surface_mesh<Point> Mesh;

// What lcch_segment wrote for a mesh: the run, the K it printed and the label of every face
// (from the PLY's face property `label`, or from the OFF's face colours numbered by first appearance).
struct Mesh_run
{
  Run run;
  std::size_t printed_segments = 0;
  std::vector<int> labels;
};

// lcch_segment exits 0, prints "segments: K", and writes a mesh of `faces` faces whose labels
// are 0..K-1, all used (for an OFF output: K distinct face colours).
Mesh_run check_program_mesh(const std::string& name, const std::string& content, std::size_t faces,
                            const std::string& output_extension = "ply", const std::string& options = "-q --mesh-samples 3000")
{
  const std::string input = write_file(name, content);
  const std::string output = (temporary_directory() / (name + ".out." + output_extension)).string();
  std::filesystem::remove(output);
  Mesh_run m;
  m.run = run_lcch_segment(input, output, options);
  INFO(name << ": status " << m.run.status << ", stdout: " << m.run.out << ", stderr: " << m.run.err);
  REQUIRE(m.run.status == 0);
  const std::size_t at = m.run.out.find("segments: ");
  REQUIRE(at != std::string::npos);
  m.printed_segments = std::size_t(std::stoul(m.run.out.substr(at + 10)));
  Mesh mesh;
  std::ifstream in(output, std::ios::binary);
  if(output_extension == "ply")
  {
    REQUIRE(CGAL::IO::read_PLY(in, mesh));
    auto label = mesh.property_map<Mesh::Face_index, int>("f:label");
    REQUIRE(label.second);
    REQUIRE(mesh.property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").second);
    for(Mesh::Face_index f : mesh.faces())
      m.labels.push_back(label.first[f]);
  }
  else
  {
    REQUIRE(CGAL::IO::read_OFF(in, mesh));
    auto colour = mesh.property_map<Mesh::Face_index, CGAL::IO::Color>("f:color");
    REQUIRE(colour.second);
    std::vector<CGAL::IO::Color> seen;
    for(Mesh::Face_index f : mesh.faces())
    {
      const auto it = std::find(seen.begin(), seen.end(), colour.first[f]);
      m.labels.push_back(int(it - seen.begin()));
      if(it == seen.end())
        seen.push_back(colour.first[f]);
    }
  }
  CHECK(mesh.number_of_faces() == faces);
  CHECK(m.labels.size() == faces);
  const std::set<int> used(m.labels.begin(), m.labels.end());
  REQUIRE(!used.empty());
  CHECK(*used.begin() == 0);
  CHECK(std::size_t(*used.rbegin()) + 1 == used.size());
  CHECK(used.size() == m.printed_segments);
  return m;
}

} // namespace

TEST_CASE("lcch_segment on hostile files: exit 1 with the problem named, or every point labelled in order",
          "[robustness][program]")
{
  // Errors.
  check_program_error("empty.ply", "", "is empty");
  check_program_error("header_only.ply", ascii_ply(xyz_float, 0, ""), "holds no point");
  std::string truncated = "ply\nformat binary_little_endian 1.0\nelement vertex 100\n" + xyz_float + "end_header\n";
  truncated += std::string(36, '\0');
  check_program_error("truncated.ply", truncated, "truncated");
  check_program_error("int_coordinates.ply", ascii_ply("property int x\nproperty int y\nproperty int z\n", 3, "0 0 0\n1 0 0\n0 1 0\n"),
                      "'x' is of type 'int'");
  check_program_error("uchar_normals.ply", ascii_ply(xyz_float + "property uchar nx\nproperty uchar ny\nproperty uchar nz\n", 1,
                                                     "0 0 0 0 0 1\n"),
                      "'nx' is of type 'uchar'");
  std::string nan_ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + xyz_float + "end_header\n";
  const float nan_coordinates[9] = {0.f, 0.f, 0.f, std::numeric_limits<float>::infinity(), 0.f, 0.f, 0.f, 1.f, 0.f};
  nan_ply.append(reinterpret_cast<const char*>(nan_coordinates), sizeof(nan_coordinates));
  check_program_error("infinite.ply", nan_ply, "point 1 has a non-finite coordinate");
  check_program_error("nan.xyz", "0 0 0\nnan 0 0\n", "cannot parse");
  check_program_error("two_points.xyz", "0 0 0\n1 1 1\n", "at least 17");
  std::string identical;
  for(int i = 0; i < 40; ++i)
    identical += "0.5 0.5 0.5\n";
  check_program_error("identical.xyz", identical, "distinct points");
  // A mesh is segmented by segment_mesh(), which names a mesh without area so.
  check_program_error("mesh_without_area.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n", "zero area");

  // Labellings.
  const auto rows = sphere_rows(1500);
  check_program_labels("sphere.xyz", text_rows(rows, 3), rows.size());
  check_program_labels("sphere.pwn", text_rows(rows, 6), rows.size());
  // An OFF file without faces is a point set: every vertex labelled, in order.
  check_program_labels("sphere_points.off", "OFF\n" + std::to_string(rows.size()) + " 0 0\n" + text_rows(rows, 3),
                       rows.size());
  check_program_labels("sphere.ply", ascii_ply(xyz_float + "property float nx\nproperty float ny\nproperty float nz\n", rows.size(),
                                                text_rows(rows, 6)),
                       rows.size());
  // Zero normals in the file are dropped and estimated.
  auto zero_rows = rows;
  for(auto& r : zero_rows)
    r[3] = r[4] = r[5] = 0.;
  check_program_labels("zero_normals.pwn", text_rows(zero_rows, 6), rows.size());
  // Duplicates, an outlier, collinear and coplanar points.
  auto with_duplicates = rows;
  for(std::size_t i = 0; i < 300; ++i)
    with_duplicates.insert(with_duplicates.begin() + std::ptrdiff_t(5 * i), rows[i]);
  check_program_labels("duplicates.xyz", text_rows(with_duplicates, 3), with_duplicates.size());
  auto with_outlier = rows;
  with_outlier.push_back({1e6, 2e6, -3e6, 0., 0., 1.});
  check_program_labels("outlier.xyz", text_rows(with_outlier, 3), with_outlier.size());
  std::vector<std::array<double, 6>> line, plane;
  for(int i = 0; i < 300; ++i)
  {
    line.push_back({0.5 * i, 0.25 * i, 0., 0., 0., 0.});
    plane.push_back({double(i % 20), double(i / 20), 1., 0., 0., 0.});
  }
  check_program_labels("collinear.xyz", text_rows(line, 3), line.size());
  check_program_labels("coplanar.xyz", text_rows(plane, 3), plane.size());
  // Tiny and huge scales.
  for(double scale : {1e-6, 1e6})
  {
    auto scaled = rows;
    for(auto& r : scaled)
      for(int c = 0; c < 3; ++c)
        r[std::size_t(c)] *= scale;
    check_program_labels("scaled.xyz", text_rows(scaled, 3), scaled.size());
  }
  // Every stage as the last, sequential.
  for(const char* stage : {"2", "3", "4"})
    check_program_labels("sphere_stage.xyz", text_rows(rows, 3), rows.size(), std::string("-q --sequential --last-stage ") + stage);

  // A bad parameter is status 1 with the package's message, a bad command line status 2, an
  // unwritable output status 1.
  const Run bad = run_lcch_segment(write_file("x.xyz", text_rows(rows, 3)), "/nonexistent_dir/out.ply", "-q -k 2");
  CHECK(bad.status == 1);
  CHECK(run_lcch_segment(write_file("x.xyz", text_rows(rows, 3)), "/tmp/unused.ply", "--no-such-option").status == 2);
  // An integer option out of range is a bad command line, not a cast of 1e30 to int.
  for(const char* option : {"-k 1e30", "-k 2.5", "--seed -1", "--mesh-samples 0", "--last-stage nan",
                            "--viewpoint 1,2", "--viewpoint 1,2,3,4", "--viewpoint 1,nan,3", "--viewpoint a,b,c"})
  {
    INFO(option);
    const Run r = run_lcch_segment(write_file("x.xyz", text_rows(rows, 3)), "/tmp/unused.ply", option);
    CHECK(r.status == 2);
    CHECK(r.err.find("expects") != std::string::npos);
  }
  CHECK(bad.err.find("number_of_neighbors must be at least 3") != std::string::npos);
  const Run bad_smoothing = run_lcch_segment(write_file("x.xyz", text_rows(rows, 3)), "/tmp/unused.ply",
                                             "-q --option smoothing_noise_level=-1");
  CHECK(bad_smoothing.status == 1);
  CHECK(bad_smoothing.err.find("smoothing_noise_level must be finite and non-negative") != std::string::npos);
  for(const char* bad_value : {"0", "-2", "inf"})
  {
    const Run bad_stray = run_lcch_segment(write_file("x.xyz", text_rows(rows, 3)), "/tmp/unused.ply",
                                           std::string("-q --option stray_distance=") + bad_value);
    CHECK(bad_stray.status == 1);
    CHECK(bad_stray.err.find("stray_distance must be finite and positive") != std::string::npos);
  }
  const Run unwritable = run_lcch_segment(write_file("x.xyz", text_rows(rows, 3)), "/nonexistent_dir/out.ply");
  CHECK(unwritable.status == 1);
  CHECK(unwritable.err.find("cannot write") != std::string::npos);
}

TEST_CASE("lcch_segment on a mesh segments its faces and writes the mesh: PLY with a face label, OFF with face colours",
          "[robustness][program][mesh]")
{
  const auto has = [](const std::string& text, const std::string& words) {
    INFO(text);
    return text.find(words) != std::string::npos;
  };
  const Soup sphere = uv_sphere(false);
  const Mesh_run clean = check_program_mesh("sphere.off", off_text(sphere), 352);
  CHECK(clean.printed_segments == 1);
  CHECK(has(clean.run.out, "read a mesh of 352 faces and 178 vertices"));
  CHECK(clean.run.err.empty());
  // The same mesh written as OFF: one colour per face, as many colours as segments.
  check_program_mesh("sphere_to_off.off", off_text(sphere), 352, "off");
  // A PLY mesh in.
  std::ostringstream ply;
  ply.precision(17);
  ply << "ply\nformat ascii 1.0\nelement vertex " << sphere.points.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << sphere.faces.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for(const auto& p : sphere.points)
    ply << p[0] << " " << p[1] << " " << p[2] << "\n";
  for(const auto& f : sphere.faces)
    ply << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  CHECK(check_program_mesh("sphere_mesh.ply", ply.str(), 352).labels == clean.labels);

  SECTION("faces that are not triangles are triangulated, and the run says so")
  {
    const Mesh_run m = check_program_mesh("quads.off", off_text(uv_sphere(true)), 352);
    CHECK(has(m.run.err, "160 faces that are not triangles triangulated"));
  }
  SECTION("a zero-area face takes a label")
  {
    // Face 100 (a, b, c) becomes (a, m, c), (m, b, c) and the flat (a, b, m), m the midpoint of ab.
    Soup s = sphere;
    const std::vector<std::size_t> t = s.faces[100];
    const auto& a = s.points[t[0]];
    const auto& b = s.points[t[1]];
    s.points.push_back({0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])});
    const std::size_t mi = s.points.size() - 1;
    s.faces[100] = {t[0], mi, t[2]};
    s.faces.push_back({mi, t[1], t[2]});
    s.faces.push_back({t[0], t[1], mi});
    const Mesh_run m = check_program_mesh("flat_face.off", off_text(s), 354);
    CHECK(m.printed_segments == 1);
    CHECK(!has(m.run.err, "not a manifold"));
  }
  SECTION("isolated vertices are ignored: the labels are those without them")
  {
    Soup s = sphere;
    s.points.push_back({100., 100., 100.});
    s.points.push_back({0., 0., 0.});
    const Mesh_run m = check_program_mesh("isolated.off", off_text(s), 352);
    CHECK(has(m.run.err, "2 vertices merged with a duplicate or isolated, ignored"));
    CHECK(m.labels == clean.labels);
  }
  SECTION("two components: no segment spans both")
  {
    Soup s = sphere;
    const Soup other = uv_sphere(false, 5.);
    for(const auto& p : other.points)
      s.points.push_back(p);
    for(auto f : other.faces)
    {
      for(std::size_t& v : f)
        v += sphere.points.size();
      s.faces.push_back(f);
    }
    const Mesh_run m = check_program_mesh("two_spheres.off", off_text(s), 704);
    CHECK(m.printed_segments >= 2);
    const std::set<int> first(m.labels.begin(), m.labels.begin() + 352), second(m.labels.begin() + 352, m.labels.end());
    std::vector<int> common;
    std::set_intersection(first.begin(), first.end(), second.begin(), second.end(), std::back_inserter(common));
    CHECK(common.empty());
  }
  SECTION("an open mesh: the sphere without its south cap")
  {
    Soup s = sphere;
    s.faces.resize(s.faces.size() - 16);
    check_program_mesh("open.off", off_text(s), 336);
  }
  SECTION("faces oriented inconsistently are reoriented: a sphere, one segment")
  {
    Soup s = sphere;
    for(std::size_t f = 0; f < s.faces.size(); f += 2)
      std::reverse(s.faces[f].begin(), s.faces[f].end());
    const Mesh_run m = check_program_mesh("flipped.off", off_text(s), 352);
    CHECK(m.printed_segments == 1);
    CHECK(!has(m.run.err, "not a manifold"));
  }
  SECTION("a non-manifold soup (an edge of three faces) is made a mesh by duplicating vertices, segmented, and "
          "the run says so on stderr")
  {
    Soup s = sphere;
    s.points.push_back({0., 0., 2.});
    s.faces.push_back({s.faces[0][0], s.faces[0][1], s.points.size() - 1});
    const Mesh_run m = check_program_mesh("fin.off", off_text(s), 353);
    CHECK(has(m.run.err, "are not a manifold surface"));
    CHECK(has(m.run.err, "duplicated"));
  }
  SECTION("the sequential run gives the same labels")
  {
    CHECK(check_program_mesh("sphere_sequential.off", off_text(sphere), 352, "ply",
                             "-q --mesh-samples 3000 --sequential").labels == clean.labels);
  }
  SECTION("--estimate-normals is ignored on a mesh, and the run says so")
  {
    const Mesh_run m = check_program_mesh("sphere_estimate.off", off_text(sphere), 352, "ply",
                                          "-q --mesh-samples 3000 --estimate-normals");
    CHECK(has(m.run.err, "--estimate-normals ignored"));
    CHECK(m.labels == clean.labels);
  }
}

TEST_CASE("lcch_segment on a bad mesh: exit 1 with the problem named, no output", "[robustness][program][mesh]")
{
  // A file whose header declares faces is a mesh, even when its faces cannot be read: never
  // segmented as points. CGAL's OFF reader rejects a face index out of range, its PLY reader not.
  check_program_error("index_out_of_range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n",
                      "cannot read the faces of");
  check_program_error("index_out_of_range.ply",
                      "ply\nformat ascii 1.0\nelement vertex 3\n" + xyz_float +
                        "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n",
                      "face 0 refers to vertex 9, but the file has 3 vertices");
  // A huge face count in a few bytes is an error, never an allocation of that many faces.
  check_program_error("huge_face_count.off", "OFF\n3 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                      "declares 1000000000 faces, more than the file holds");
  check_program_error("two_vertex_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
                      "no face is left after repairing");
  check_program_error("all_degenerate.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 0 1\n3 1 1 1\n",
                      "no face is left after repairing");
  check_program_error("flat.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n3 0 1 2\n3 1 3 2\n", "zero area");
  // A mesh is written as a mesh: an output that is neither PLY nor OFF is refused before any work.
  const std::string input = write_file("sphere_for_xyz.off", off_text(uv_sphere(false)));
  const std::string output = (temporary_directory() / "sphere_mesh_out.xyz").string();
  std::filesystem::remove(output);
  const Run r = run_lcch_segment(input, output);
  CHECK(r.status == 1);
  CHECK(r.err.find("written as .ply or .off") != std::string::npos);
  CHECK(!std::filesystem::exists(output));
}

#endif

TEST_CASE("A PLY element without rows needs no property; a header that ends without a line break has no body",
          "[robustness][io]")
{
  const auto contains = [](const std::string& text, const std::string& words) {
    INFO(text);
    return text.find(words) != std::string::npos;
  };
  const float coordinates[9] = {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f};
  const std::string rows(reinterpret_cast<const char*>(coordinates), sizeof(coordinates));
  // An empty face element after the vertices, with no property to size its rows by.
  const std::string head = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + xyz_float;
  CHECK(contains(read_error(write_file("empty_faces.ply", head + "element face 0\nend_header\n" + rows)),
                 "no error, 3 points"));
  CHECK(contains(read_error(write_file("empty_faces_ascii.ply",
                                       "ply\nformat ascii 1.0\nelement vertex 3\n" + xyz_float +
                                         "element face 0\nend_header\n0 0 0\n1 0 0\n0 1 0\n")),
                 "no error, 3 points"));
  // 'end_header' as the last bytes of the file: the body is empty, so the declared rows are missing.
  for(const std::string& last : {std::string(), std::string("property list uchar int junk\n")})
  {
    INFO(last);
    CHECK(contains(read_error(write_file("no_body.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1\n" +
                                                          xyz_float + last + "end_header")),
                   "truncated"));
  }
}
