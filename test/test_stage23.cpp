// Stages 2 and 3: semantic clustering (region growing, boundary regions, competition) and
// variational merging with quadric proxies.

#include <catch2/catch.hpp>

#include <CGAL/LCCH_segmentation/concave_convex_features.h>
#include <CGAL/LCCH_segmentation/estimate_normals.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/quadric_proxy.h>
#include <CGAL/LCCH_segmentation/rand_index.h>
#include <CGAL/LCCH_segmentation/region_growing.h>
#include <CGAL/LCCH_segmentation/sample_shapes.h>
#include <CGAL/LCCH_segmentation/semantic_clustering.h>
#include <CGAL/LCCH_segmentation/variational_merging.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <vector>

namespace LS = CGAL::LCCH_segmentation;
namespace LI = CGAL::LCCH_segmentation::internal;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef LI::Point Point;
typedef LI::Vector Vector;
typedef LS::Quadric_proxy::Coefficients Coefficients;

namespace {

// Points on an implicit surface given parametrically, with Gaussian noise of `sigma`.
template <typename Surface>
std::vector<Point> sample(std::size_t n, const Surface& surface, double sigma, unsigned int seed = 11)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0., 1.);
  std::normal_distribution<double> g(0., 1.);
  std::vector<Point> out;
  for(std::size_t i = 0; i < n; ++i)
  {
    const Point p = surface(u(rng), u(rng));
    out.push_back(p + sigma * Vector(g(rng), g(rng), g(rng)));
  }
  return out;
}

std::vector<std::size_t> all_indices(std::size_t n)
{
  std::vector<std::size_t> v(n);
  for(std::size_t i = 0; i < n; ++i)
    v[i] = i;
  return v;
}

// |cos| of the angle between two coefficient vectors: 1 when equal up to scale.
double alignment(const Coefficients& a, const Coefficients& b)
{
  return std::abs(a.dot(b)) / (a.norm() * b.norm());
}

Coefficients coefficients(double a0, double a1, double a2, double a3, double a4, double a5, double a6,
                          double a7, double a8, double a9)
{
  Coefficients c;
  c << a0, a1, a2, a3, a4, a5, a6, a7, a8, a9;
  return c;
}

struct Pipeline_23
{
  std::vector<Point> points;
  std::vector<Vector> normals;
  LS::Neighborhood_graph graph;
  LS::Concave_convex_features features;
  std::vector<int> truth;
};

Pipeline_23 stages_01(LS::Sample_shape shape, std::size_t n, bool exact_normals, unsigned int seed = 1)
{
  Pipeline_23 p;
  const auto cloud = LS::generate_sample_shape<K>(shape, n, seed);
  for(const auto& q : cloud.points)
    p.points.push_back(LI::to_internal_point(q));
  p.truth = cloud.labels;
  p.graph = LI::build_neighborhood_graph<CGAL::Parallel_if_available_tag>(p.points, 16);
  if(exact_normals)
    for(const auto& v : cloud.normals)
      p.normals.push_back(LI::to_internal_vector(v));
  else
    LI::estimate_normals<CGAL::Parallel_if_available_tag>(p.graph, 16, p.normals);
  p.features = LI::compute_features<CGAL::Parallel_if_available_tag>(p.graph, p.normals,
                                                                     LS::Concave_convex_options());
  return p;
}

// Share of the points of non-boundary regions that lie in their region's majority part.
double purity(const LS::Regions& regions, const std::vector<int>& truth)
{
  std::vector<std::map<int, std::size_t> > counts(regions.number_of_regions());
  for(std::size_t i = 0; i < truth.size(); ++i)
    ++counts[regions.region_of_point[i]][truth[i]];
  std::size_t majority = 0, total = 0;
  for(std::size_t r = 0; r < counts.size(); ++r)
  {
    if(regions.region_kind[r] == LS::Region_kind::boundary)
      continue;
    std::size_t best = 0, sum = 0;
    for(const auto& c : counts[r])
    {
      best = (std::max)(best, c.second);
      sum += c.second;
    }
    majority += best;
    total += sum;
  }
  return double(majority) / double(total);
}

void check_partition(const LS::Regions& regions, std::size_t n)
{
  REQUIRE(regions.region_of_point.size() == n);
  std::vector<char> used(regions.number_of_regions(), 0);
  for(std::size_t r : regions.region_of_point)
  {
    REQUIRE(r < regions.number_of_regions());
    used[r] = 1;
  }
  CHECK(std::count(used.begin(), used.end(), 1) == std::ptrdiff_t(regions.number_of_regions()));
  // Ids in order of first appearance.
  std::size_t next = 0;
  for(std::size_t r : regions.region_of_point)
  {
    CHECK(r <= next);
    if(r == next)
      ++next;
  }
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Quadric proxies
// ---------------------------------------------------------------------------------------------

TEST_CASE("Quadric fitting recovers a plane, a sphere, a cylinder and a saddle from noisy samples",
          "[stage3][quadric]")
{
  const double sigma = 1e-3;
  SECTION("plane 0.3x - 0.2y + z - 0.5 = 0")
  {
    const auto pts = sample(2000, [](double u, double v) {
      const double x = 2. * u - 1., y = 2. * v - 1.;
      return Point(x, y, 0.5 - 0.3 * x + 0.2 * y);
    }, sigma);
    LS::Quadric_proxy q;
    q.fit(pts, all_indices(pts.size()));
    CHECK(q.is_plane());
    CHECK(alignment(q.coefficients(), coefficients(0, 0, 0, 0, 0, 0, 0.3, -0.2, 1., -0.5)) > 0.9999);
    CHECK(std::sqrt(q.mean_squared_distance(pts, all_indices(pts.size()))) < 2. * sigma);
  }
  SECTION("sphere of radius 0.7 centered at (1, 2, 3)")
  {
    const auto pts = sample(3000, [](double u, double v) {
      const double z = 2. * u - 1., a = 2. * CGAL_PI * v, r = std::sqrt(1. - z * z);
      return Point(1. + 0.7 * r * std::cos(a), 2. + 0.7 * r * std::sin(a), 3. + 0.7 * z);
    }, sigma);
    LS::Quadric_proxy q;
    q.fit(pts, all_indices(pts.size()));
    CHECK(!q.is_plane());
    // (x-1)^2 + (y-2)^2 + (z-3)^2 - 0.49
    CHECK(alignment(q.coefficients(), coefficients(1, 1, 1, 0, 0, 0, -2, -4, -6, 1 + 4 + 9 - 0.49)) > 0.999);
    CHECK(std::sqrt(q.mean_squared_distance(pts, all_indices(pts.size()))) < 2. * sigma);
  }
  SECTION("cylinder x^2 + y^2 = 0.25 along z")
  {
    const auto pts = sample(3000, [](double u, double v) {
      const double a = 2. * CGAL_PI * u;
      return Point(0.5 * std::cos(a), 0.5 * std::sin(a), 2. * v - 1.);
    }, sigma);
    LS::Quadric_proxy q;
    q.fit(pts, all_indices(pts.size()));
    CHECK(alignment(q.coefficients(), coefficients(1, 1, 0, 0, 0, 0, 0, 0, 0, -0.25)) > 0.999);
    CHECK(std::sqrt(q.mean_squared_distance(pts, all_indices(pts.size()))) < 2. * sigma);
  }
  SECTION("saddle z = x^2 - y^2")
  {
    const auto pts = sample(3000, [](double u, double v) {
      const double x = u - 0.5, y = v - 0.5;
      return Point(x, y, x * x - y * y);
    }, sigma);
    LS::Quadric_proxy q;
    q.fit(pts, all_indices(pts.size()));
    CHECK(!q.is_plane());
    CHECK(alignment(q.coefficients(), coefficients(1, -1, 0, 0, 0, 0, 0, 0, -1, 0)) > 0.99);
    CHECK(std::sqrt(q.mean_squared_distance(pts, all_indices(pts.size()))) < 2. * sigma);
  }
}

TEST_CASE("Quadric fitting is invariant to translating and scaling the input", "[stage3][quadric]")
{
  const auto pts = sample(2000, [](double u, double v) {
    const double z = 2. * u - 1., a = 2. * CGAL_PI * v, r = std::sqrt(1. - z * z);
    return Point(0.9 * r * std::cos(a), 0.5 * r * std::sin(a), 0.3 * z);
  }, 2e-3);
  const double scale = 1e4;
  const Vector shift(-3e4, 5e4, 1e5);
  std::vector<Point> moved;
  for(const Point& p : pts)
    moved.push_back(CGAL::ORIGIN + scale * (p - CGAL::ORIGIN) + shift);
  LS::Quadric_proxy a, b;
  a.fit(pts, all_indices(pts.size()));
  b.fit(moved, all_indices(moved.size()));
  const Point probe(0.2, 0.1, 0.4);
  const Point moved_probe = CGAL::ORIGIN + scale * (probe - CGAL::ORIGIN) + shift;
  // Distances scale with the input.
  CHECK(std::sqrt(b.squared_distance(moved_probe)) ==
        Approx(scale * std::sqrt(a.squared_distance(probe))).epsilon(1e-6));
  CHECK(b.mean_squared_distance(moved, all_indices(moved.size())) ==
        Approx(scale * scale * a.mean_squared_distance(pts, all_indices(pts.size()))).epsilon(1e-6));
}

// ---------------------------------------------------------------------------------------------
// Stage 2
// ---------------------------------------------------------------------------------------------

TEST_CASE("Region growing engine: seeds by priority, joins by the kind, dissolves small regions",
          "[stage2][engine]")
{
  // A path graph 0-1-...-9 (k = 1 in each direction); a kind that joins only even->odd and
  // odd->even steps below index 6, so one region 0..6 from the seed 0, the rest too small.
  std::vector<std::size_t> offsets = {0};
  std::vector<LS::Neighborhood_graph::Index> targets;
  for(std::size_t i = 0; i < 10; ++i)
  {
    if(i > 0)
      targets.push_back(LS::Neighborhood_graph::Index(i - 1));
    if(i < 9)
      targets.push_back(LS::Neighborhood_graph::Index(i + 1));
    offsets.push_back(targets.size());
  }
  std::vector<LS::Neighborhood_graph::Point_3> positions;
  for(std::size_t i = 0; i < 10; ++i)
    positions.emplace_back(double(i), 0., 0.);
  const LS::Neighborhood_graph graph(positions, offsets, targets, std::vector<double>(10, 1.), 1);
  struct Kind
  {
    bool is_seed(std::size_t i) const { return i == 0 || i == 8; }
    double seed_priority(std::size_t i) const { return double(i); } // 8 first
    bool may_join(std::size_t, std::size_t, std::size_t j, std::size_t) const { return j <= 6 || j == 9; }
    std::size_t minimum_region_size() const { return 3; }
    LS::Region_kind kind() const { return LS::Region_kind::convex; }
  };
  LS::Regions regions;
  regions.region_of_point.assign(10, LS::no_region);
  CHECK(LS::grow_regions(graph, Kind(), regions) == 1);
  // Seed 8 grows to {8, 9} only (7 may not join): too small, dissolved. Seed 0 grows to 0..6.
  for(std::size_t i = 0; i <= 6; ++i)
    CHECK(regions.region_of_point[i] == 0);
  for(std::size_t i = 7; i < 10; ++i)
    CHECK(regions.region_of_point[i] == LS::no_region);
  // Competition hands 7 to region 0, then 8 and 9: every point labelled.
  CHECK(LS::compete_for_unassigned_points(graph, regions) == 3);
  for(std::size_t i = 0; i < 10; ++i)
    CHECK(regions.region_of_point[i] == 0);
}

namespace {

// The regions after the competition over `pts` (12 neighbors) when only point 0 holds a region,
// a planar one.
LS::Regions compete_from_point_0(const std::vector<Point>& pts)
{
  const auto graph = LI::build_neighborhood_graph<CGAL::Sequential_tag>(pts, 12);
  LS::Regions regions;
  regions.region_of_point.assign(pts.size(), LS::no_region);
  regions.region_of_point[0] = 0;
  regions.region_kind.push_back(LS::Region_kind::planar);
  LS::compete_for_unassigned_points(graph, regions);
  return regions;
}

} // namespace

TEST_CASE("Competition makes unreached components regions of their own", "[stage2][engine]")
{
  const auto a = LS::generate_sample_shape<K>(LS::Sample_shape::sphere, 800, 1);
  std::vector<Point> pts;
  for(const auto& p : a.points)
    pts.push_back(LI::to_internal_point(p));
  for(const auto& p : a.points)
    pts.push_back(LI::to_internal_point(p) + Vector(5., 0., 0.));
  const LS::Regions regions = compete_from_point_0(pts);
  REQUIRE(regions.number_of_regions() == 2);
  CHECK(regions.region_kind[1] == LS::Region_kind::unclassified);
  for(std::size_t i = 0; i < pts.size(); ++i)
    CHECK(regions.region_of_point[i] == (i < 800 ? 0u : 1u));
}

TEST_CASE("Unreached components become regions in order of their smallest point", "[stage2][engine]")
{
  // Sphere A (points 0..599) holds a region; spheres B and C are unreached, their points
  // interleaved C, B, C, B, ...: C's smallest point comes first, so C is region 1 and B region 2.
  const auto a = LS::generate_sample_shape<K>(LS::Sample_shape::sphere, 600, 1);
  std::vector<Point> pts;
  std::vector<std::size_t> expected;
  for(const auto& p : a.points)
  {
    pts.push_back(LI::to_internal_point(p));
    expected.push_back(0);
  }
  for(std::size_t i = 0; i < a.points.size(); ++i)
  {
    pts.push_back(LI::to_internal_point(a.points[i]) + Vector(10., 0., 0.)); // C
    expected.push_back(1);
    pts.push_back(LI::to_internal_point(a.points[i]) + Vector(5., 0., 0.)); // B
    expected.push_back(2);
  }
  const LS::Regions regions = compete_from_point_0(pts);
  REQUIRE(regions.number_of_regions() == 3);
  CHECK(regions.region_kind[1] == LS::Region_kind::unclassified);
  CHECK(regions.region_kind[2] == LS::Region_kind::unclassified);
  CHECK(regions.region_of_point == expected);
}

TEST_CASE("Region adjacency counts the kNN edges between regions", "[stage2]")
{
  const auto p = stages_01(LS::Sample_shape::snowman, 4000, true);
  std::vector<std::size_t> truth(p.truth.begin(), p.truth.end());
  const LS::Region_adjacency_graph<> rag(p.graph, truth, 3);
  CHECK(rag.edges_between(0, 1) > 0);
  CHECK(rag.edges_between(1, 2) > 0);
  CHECK(rag.edges_between(0, 2) == 0);
  CHECK(rag.edges_between(0, 1) == rag.edges_between(1, 0));
  std::size_t cross = 0;
  for(std::size_t i = 0; i < p.points.size(); ++i)
    for(auto j : p.graph.neighbors(i))
      cross += truth[i] == 0 && truth[j] == 1; // each undirected edge once, from its end in part 0
  CHECK(rag.edges_between(0, 1) == cross);
  CHECK(rag.number_of_adjacencies() == 2);
}

namespace {

// A border side that remembers its entries, to see what the adjacency hands it.
struct Entry_list
{
  std::vector<std::size_t> entries; // sorted
  void add(std::size_t, std::size_t e) { entries.push_back(e); }
  void absorb(const Entry_list& other)
  {
    std::vector<std::size_t> joined;
    std::merge(entries.begin(), entries.end(), other.entries.begin(), other.entries.end(), std::back_inserter(joined));
    entries.swap(joined);
  }
};

// A sphere cut into `cells` x `cells` cells of latitude and longitude, some left out.
std::vector<std::size_t> sphere_cells(const std::vector<Point>& points, std::size_t cells)
{
  std::vector<std::size_t> region(points.size());
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    const Point& q = points[i];
    const std::size_t a = std::min(cells - 1, std::size_t((std::atan2(q.y(), q.x()) + CGAL_PI) / (2. * CGAL_PI) * cells));
    const std::size_t b = std::min(cells - 1, std::size_t((q.z() + 1.) / 2. * cells));
    region[i] = (a + b) % 7 == 3 ? LS::no_region : a * cells + b;
  }
  return region;
}

} // namespace

TEST_CASE("Region adjacency gives every entry across a border to its side once, in graph order", "[stage2]")
{
  const auto p = stages_01(LS::Sample_shape::sphere, 6000, true);
  const std::vector<std::size_t> region = sphere_cells(p.points, 8);
  const LS::Region_adjacency_graph<Entry_list> rag(p.graph, region, 64);
  std::size_t crossing = 0;
  for(std::size_t i = 0; i < p.points.size(); ++i)
    for(std::size_t e = p.graph.entry_begin(i); e < p.graph.entry_end(i); ++e)
    {
      const std::size_t a = region[i], b = region[p.graph.target(e)];
      if(a == LS::no_region || b == LS::no_region || a == b)
        continue;
      ++crossing;
      const Entry_list* side = rag.border(a, b);
      REQUIRE(side != nullptr);
      CHECK(std::binary_search(side->entries.begin(), side->entries.end(), e));
      REQUIRE(rag.border(b, a) != nullptr);
    }
  std::size_t handed = 0;
  for(std::size_t a = 0; a < 64; ++a)
    for(const auto& nb : rag.neighbors(a))
    {
      CHECK(nb.region != a);
      CHECK(std::is_sorted(nb.border.entries.begin(), nb.border.entries.end()));
      handed += nb.border.entries.size();
    }
  CHECK(crossing > 0);
  CHECK(handed == crossing);
}

TEST_CASE("Merging regions in the adjacency gives the borders of the merged partition", "[stage2]")
{
  const auto p = stages_01(LS::Sample_shape::sphere, 6000, true);
  std::vector<std::size_t> region = sphere_cells(p.points, 8);
  LS::Region_adjacency_graph<Entry_list> merged(p.graph, region, 64);
  // Merge cells pairwise along a fixed random order, into the smaller or the larger id.
  std::mt19937 random(7);
  std::vector<std::size_t> into(64);
  for(std::size_t r = 0; r < 64; ++r)
    into[r] = r;
  const auto find = [&](std::size_t r) {
    while(into[r] != r)
      r = into[r];
    return r;
  };
  std::size_t merges = 0;
  for(int step = 0; step < 40; ++step)
  {
    const std::size_t a = find(random() % 64);
    if(merged.neighbors(a).empty())
      continue;
    const std::size_t b = merged.neighbors(a)[random() % merged.neighbors(a).size()].region;
    merged.merge(a, b);
    into[b] = a;
    ++merges;
  }
  REQUIRE(merges > 20);
  for(std::size_t& r : region)
    if(r != LS::no_region)
      r = find(r);
  const LS::Region_adjacency_graph<Entry_list> rebuilt(p.graph, region, 64);
  for(std::size_t a = 0; a < 64; ++a)
  {
    REQUIRE(merged.neighbors(a).size() == rebuilt.neighbors(a).size());
    for(std::size_t t = 0; t < merged.neighbors(a).size(); ++t)
    {
      CHECK(merged.neighbors(a)[t].region == rebuilt.neighbors(a)[t].region);
      CHECK(merged.neighbors(a)[t].border.entries == rebuilt.neighbors(a)[t].border.entries);
    }
  }
  CHECK(merged.number_of_adjacencies() == rebuilt.number_of_adjacencies());
}

TEST_CASE("Semantic clustering labels every point, with kinds, deterministically", "[stage2]")
{
  for(LS::Sample_shape shape : {LS::Sample_shape::table, LS::Sample_shape::cup, LS::Sample_shape::dumbbell})
  {
    INFO(LS::to_string(shape));
    const auto p = stages_01(shape, 8000, false);
    const LS::Regions a = LS::semantic_clustering(p.graph, p.features);
    const LS::Regions b = LS::semantic_clustering(p.graph, p.features);
    check_partition(a, p.points.size());
    CHECK(a.region_of_point == b.region_of_point);
    CHECK(a.number_of_regions() > 1);
    // The planar top of the table is a planar region.
    if(shape == LS::Sample_shape::table)
      CHECK(std::count(a.region_kind.begin(), a.region_kind.end(), LS::Region_kind::planar) > 0);
  }
}

TEST_CASE("Boundary regions lie on the creases between parts", "[stage2][boundary]")
{
  for(LS::Sample_shape shape : {LS::Sample_shape::snowman, LS::Sample_shape::dumbbell, LS::Sample_shape::table})
  {
    INFO(LS::to_string(shape));
    const auto p = stages_01(shape, 10000, false);
    const LS::Regions regions = LS::semantic_clustering(p.graph, p.features);
    // Graph distance (in rings) of every point to a ground-truth crease.
    std::vector<int> ring(p.points.size(), -1);
    std::vector<std::size_t> frontier;
    for(std::size_t i = 0; i < p.points.size(); ++i)
      for(auto j : p.graph.neighbors(i))
        if(p.truth[j] != p.truth[i] && ring[i] < 0)
        {
          ring[i] = 0;
          frontier.push_back(i);
        }
    for(int r = 1; !frontier.empty(); ++r)
    {
      std::vector<std::size_t> next;
      for(std::size_t i : frontier)
        for(auto j : p.graph.neighbors(i))
          if(ring[j] < 0)
          {
            ring[j] = r;
            next.push_back(j);
          }
      frontier.swap(next);
    }
    std::size_t boundary_points = 0, near_crease = 0;
    std::set<int> parts_touched;
    for(std::size_t i = 0; i < p.points.size(); ++i)
      if(regions.region_kind[regions.region_of_point[i]] == LS::Region_kind::boundary)
      {
        ++boundary_points;
        near_crease += ring[i] <= 3;
        parts_touched.insert(p.truth[i]);
      }
    REQUIRE(boundary_points > 0);
    // Boundary regions sit on creases: almost all their points within 3 rings of one.
    CHECK(double(near_crease) / double(boundary_points) > 0.95);
    // ... and every part meets one (each part of these shapes has a crease).
    CHECK(parts_touched.size() == std::size_t(*std::max_element(p.truth.begin(), p.truth.end()) + 1));
  }
}

// ---------------------------------------------------------------------------------------------
// Stage 3
// ---------------------------------------------------------------------------------------------

TEST_CASE("An over-segmented ellipsoid ends as one region after variational merging", "[stage3]")
{
  const auto p = stages_01(LS::Sample_shape::ellipsoid, 10000, false);
  // Over-segment it on purpose: 40 Voronoi cells by graph distance from random seeds.
  LS::Regions regions;
  regions.region_of_point.assign(p.points.size(), LS::no_region);
  std::vector<std::size_t> frontier;
  std::mt19937 rng(5);
  for(std::size_t s = 0; s < 40; ++s)
  {
    const std::size_t i = rng() % p.points.size();
    if(regions.region_of_point[i] != LS::no_region)
      continue;
    regions.region_of_point[i] = regions.number_of_regions();
    regions.region_kind.push_back(LS::Region_kind::convex);
    frontier.push_back(i);
  }
  while(!frontier.empty())
  {
    std::vector<std::size_t> next;
    for(std::size_t i : frontier)
      for(auto j : p.graph.neighbors(i))
        if(regions.region_of_point[j] == LS::no_region)
        {
          regions.region_of_point[j] = regions.region_of_point[i];
          next.push_back(j);
        }
    frontier.swap(next);
  }
  LI::compact_regions(regions);
  const std::size_t before = regions.number_of_regions();
  REQUIRE(before >= 30);
  const LS::Regions before_merging = regions;
  const auto report = LS::variational_merging(p.graph, regions);
  CHECK(regions.number_of_regions() == 1);
  CHECK(report.merges == before - 1);
  // The error floor does it: the pieces fit their quadrics so well that the adaptive quantile
  // alone stops the merging early.
  LS::Regions unfloored = before_merging;
  LS::Variational_merging_options no_floor;
  no_floor.error_floor = 0.;
  LS::variational_merging(p.graph, unfloored, no_floor);
  CHECK(unfloored.number_of_regions() > 1);
}

TEST_CASE("Stage 3 reduces the region count without merging across part boundaries", "[stage3]")
{
  for(LS::Sample_shape shape : {LS::Sample_shape::table, LS::Sample_shape::snowman, LS::Sample_shape::dumbbell,
                                LS::Sample_shape::cup, LS::Sample_shape::ellipsoid})
  {
    INFO(LS::to_string(shape));
    const auto p = stages_01(shape, 10000, false);
    LS::Regions regions = LS::semantic_clustering(p.graph, p.features);
    const std::size_t before = regions.number_of_regions();
    const double purity_before = purity(regions, p.truth);
    const double ri_before = LS::rand_index(regions.region_of_point, p.truth);
    LS::variational_merging(p.graph, regions);
    check_partition(regions, p.points.size());
    CHECK(regions.number_of_regions() <= before);
    // A merge across parts lowers the purity of the merged region: on clean samples the
    // non-boundary regions stay within one part each. (The error ceiling does it on the snowman
    // and the dumbbell, whose few pair costs make the quantile one of them.)
    CHECK(purity(regions, p.truth) > 0.98);
    CHECK(purity(regions, p.truth) >= purity_before - 0.005);
    // The Rand index against the ground truth does not fall.
    CHECK(LS::rand_index(regions.region_of_point, p.truth) >= ri_before - 0.005);
  }
}

TEST_CASE("Variational merging prices adjacent pairs only: fits grow with regions times neighbors",
          "[stage3][complexity]")
{
  // A sphere cut into hundreds of regions: the narrow band prices about r_num * r_neigh / 2
  // pairs, far fewer than the r_num^2 / 2 of all pairs.
  const auto p = stages_01(LS::Sample_shape::sphere, 30000, true);
  LS::Regions regions;
  regions.region_of_point.resize(p.points.size());
  // 400 cells of a latitude-longitude grid (20 x 20).
  for(std::size_t i = 0; i < p.points.size(); ++i)
  {
    const Point& q = p.points[i];
    const std::size_t a = std::min<std::size_t>(19, std::size_t((std::atan2(q.y(), q.x()) + CGAL_PI) / (2. * CGAL_PI) * 20.));
    const std::size_t b = std::min<std::size_t>(19, std::size_t((q.z() + 1.) / 2. * 20.));
    regions.region_of_point[i] = a * 20 + b;
  }
  regions.region_kind.assign(400, LS::Region_kind::convex);
  LI::compact_regions(regions);
  const std::size_t r_num = regions.number_of_regions();
  REQUIRE(r_num == 400);
  const LS::Region_adjacency_graph<> rag(p.graph, regions.region_of_point, r_num);
  const std::size_t pairs = rag.number_of_adjacencies();
  const auto report = LS::variational_merging(p.graph, regions);
  INFO("pairs " << pairs << ", fits " << report.proxy_fits << ", merges " << report.merges);
  CHECK(report.initial_pairs == pairs);
  CHECK(pairs < 8 * r_num);
  // One fit per region, one per initial pair, and per merge one refit plus the merged
  // region's neighbors (bounded by the neighbor count of a region, here a few dozen).
  CHECK(report.proxy_fits <= r_num + pairs + report.merges * 60);
  CHECK(report.proxy_fits < r_num * r_num / 8);
  CHECK(regions.number_of_regions() == 1);
}
