// Stages 0 and 1: neighborhood graph, normals, concave-convex relations and histograms,
// and the bad-input contract of these entry points.

#include <catch2/catch.hpp>

#include <CGAL/LCCH_segmentation/concave_convex_features.h>
#include <CGAL/LCCH_segmentation/estimate_normals.h>
#include <CGAL/LCCH_segmentation/neighborhood_graph.h>
#include <CGAL/LCCH_segmentation/sample_shapes.h>
#include <CGAL/LCCH_segmentation/segmentation_options.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>

#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/connected_components.hpp>
#include <boost/graph/graph_concepts.hpp>
#include <boost/graph/visitors.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <cstdint>
#include <numeric>
#include <random>
#include <set>
#include <type_traits>
#include <utility>
#include <vector>

namespace LS = CGAL::LCCH_segmentation;
namespace LP = CGAL::LCCH_segmentation::parameters;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef std::pair<Point, Vector> Point_with_normal;
typedef std::vector<Point_with_normal> Pwn_vector;
typedef CGAL::First_of_pair_property_map<Point_with_normal> Point_map;
typedef CGAL::Second_of_pair_property_map<Point_with_normal> Normal_map;

namespace {

auto pwn_parameters() { return CGAL::parameters::point_map(Point_map()).normal_map(Normal_map()); }

// Samples a parametric patch (u, v) in [0,1]^2 on a jittered grid, with exact normals.
template <typename Surface>
Pwn_vector sample_patch(std::size_t side, const Surface& surface, unsigned int seed = 7)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  Pwn_vector out;
  for(std::size_t a = 0; a < side; ++a)
    for(std::size_t b = 0; b < side; ++b)
    {
      const double u = (double(a) + 0.5 + jitter(rng)) / double(side);
      const double v = (double(b) + 0.5 + jitter(rng)) / double(side);
      out.push_back(surface(u, v));
    }
  return out;
}

// A height field z = f(x, y) over [-half,half]^2 with the upward normal (-f_x, -f_y, 1).
template <typename F, typename Fx, typename Fy>
Pwn_vector sample_height_field(std::size_t side, F f, Fx fx, Fy fy, double half = 1.)
{
  return sample_patch(side, [&](double u, double v) {
    const double x = half * (2. * u - 1.), y = half * (2. * v - 1.);
    Vector n(-fx(x, y), -fy(x, y), 1.);
    n = n / std::sqrt(n.squared_length());
    return Point_with_normal(Point(x, y, f(x, y)), n);
  });
}

template <typename Cloud>
Pwn_vector with_exact_normals(const Cloud& cloud)
{
  Pwn_vector out;
  for(std::size_t i = 0; i < cloud.points.size(); ++i)
    out.emplace_back(cloud.points[i], cloud.normals[i]);
  return out;
}

struct Relation_statistics
{
  double mean = 0., variance = 0.;
  std::size_t count = 0;
};

// Mean and variance of the relation values over points whose whole neighborhood is inside
// `keep` (so that the border of an open patch does not enter the statistics).
template <typename Keep>
Relation_statistics relation_statistics(const Pwn_vector& pts, const LS::Neighborhood_graph& graph,
                                        const LS::Concave_convex_features& f, Keep keep)
{
  Relation_statistics s;
  double sum = 0., sum2 = 0.;
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    if(!keep(pts[i].first))
      continue;
    for(std::size_t e = graph.entry_begin(i); e < graph.entry_end(i); ++e)
    {
      const double c = f.relation(e);
      sum += c;
      sum2 += c * c;
      ++s.count;
    }
  }
  s.mean = sum / double(s.count);
  s.variance = sum2 / double(s.count) - s.mean * s.mean;
  return s;
}

double angle_degrees(const Vector& a, const Vector& b)
{
  const double c = (a * b) / std::sqrt(a.squared_length() * b.squared_length());
  return std::acos((std::max)(-1., (std::min)(1., c))) * 180. / CGAL_PI;
}

struct Normal_quality
{
  double within_30_degrees = 0.; // share, over points of smooth neighborhoods
  double oriented = 0.;          // share of all points with n_estimated . n_exact > 0
  std::size_t smooth = 0;        // points whose neighbors' exact normals are within 30 degrees
};

// Estimated normals against the exact outward ones. A sharp edge (the rim of a flat cap) is
// smoothed by any fitted normal over a band of about one neighborhood; the angular criterion
// is taken on the points whose neighborhood holds no such edge, the orientation on all points.
Normal_quality normal_quality(LS::Sample_shape shape, std::size_t n, unsigned int seed = 1)
{
  const auto cloud = LS::generate_sample_shape<K>(shape, n, seed);
  Pwn_vector pts;
  for(const Point& p : cloud.points)
    pts.emplace_back(p, Vector(0., 0., 0.));
  LS::estimate_normals(pts, pwn_parameters());
  const auto g = LS::build_neighborhood_graph(pts, pwn_parameters());
  Normal_quality q;
  std::size_t good = 0, oriented = 0;
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    oriented += pts[i].second * cloud.normals[i] > 0.;
    bool smooth = true;
    for(auto j : g.neighbors(i))
      smooth = smooth && angle_degrees(cloud.normals[i], cloud.normals[j]) < 30.;
    if(!smooth)
      continue;
    ++q.smooth;
    good += angle_degrees(pts[i].second, cloud.normals[i]) < 30.;
  }
  q.within_30_degrees = double(good) / double(q.smooth);
  q.oriented = double(oriented) / double(pts.size());
  return q;
}

// The share of the points of `cloud` whose normal, estimated without the exact ones, lies on
// the side of the exact one.
double share_oriented(const LS::Labeled_point_cloud<K>& cloud)
{
  Pwn_vector pts;
  for(const Point& p : cloud.points)
    pts.emplace_back(p, Vector(0., 0., 0.));
  LS::estimate_normals(pts, pwn_parameters());
  std::size_t oriented = 0;
  for(std::size_t i = 0; i < pts.size(); ++i)
    oriented += pts[i].second * cloud.normals[i] > 0.;
  return double(oriented) / double(pts.size());
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Stage 0: neighborhood graph
// ---------------------------------------------------------------------------------------------

TEST_CASE("kNN graph is symmetric, sorted, loop-free and contains the brute-force k nearest",
          "[stage0][graph]")
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1., 1.);
  std::vector<Point> pts;
  for(int i = 0; i < 600; ++i)
    pts.emplace_back(u(rng), u(rng), u(rng));
  const std::size_t k = 10;
  const LS::Neighborhood_graph g = LS::build_neighborhood_graph(pts, LP::number_of_neighbors(int(k)));
  REQUIRE(g.number_of_points() == pts.size());
  REQUIRE(g.k() == k);
  REQUIRE(g.number_of_entries() == 2 * g.number_of_edges());
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    const auto nb = g.neighbors(i);
    std::vector<std::uint32_t> row(nb.begin(), nb.end());
    CHECK(std::is_sorted(row.begin(), row.end()));
    CHECK(std::adjacent_find(row.begin(), row.end()) == row.end());
    CHECK(std::find(row.begin(), row.end(), std::uint32_t(i)) == row.end());
    CHECK(row.size() >= k);
    for(std::uint32_t j : row)
    {
      const auto back = g.neighbors(j);
      CHECK(std::binary_search(back.begin(), back.end(), std::uint32_t(i)));
    }
    // Brute force: the k nearest are all neighbors, and the spacing is their mean distance.
    std::vector<std::pair<double, std::size_t> > d;
    for(std::size_t j = 0; j < pts.size(); ++j)
      if(j != i)
        d.emplace_back(std::sqrt(CGAL::squared_distance(pts[i], pts[j])), j);
    std::sort(d.begin(), d.end());
    double mean = 0.;
    for(std::size_t a = 0; a < k; ++a)
    {
      CHECK(std::binary_search(row.begin(), row.end(), std::uint32_t(d[a].second)));
      mean += d[a].first / double(k);
    }
    CHECK(g.spacing(i) == Approx(mean).epsilon(1e-9));
  }
}

TEST_CASE("kNN graph is identical sequentially and in parallel, on every kind of range", "[stage0][graph]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::torus, 3000, 5);
  const auto seq = LS::build_neighborhood_graph<CGAL::Sequential_tag>(cloud.points);
  const auto par = LS::build_neighborhood_graph<CGAL::Parallel_if_available_tag>(cloud.points);
  CGAL::Point_set_3<Point> point_set;
  for(const Point& p : cloud.points)
    point_set.insert(p);
  const auto from_point_set = LS::build_neighborhood_graph(point_set);
  const Pwn_vector pwn = with_exact_normals(cloud);
  const auto from_pairs = LS::build_neighborhood_graph(pwn, pwn_parameters());
  REQUIRE(seq.number_of_entries() == par.number_of_entries());
  REQUIRE(seq.number_of_entries() == from_point_set.number_of_entries());
  REQUIRE(seq.number_of_entries() == from_pairs.number_of_entries());
  for(std::size_t i = 0; i < cloud.points.size(); ++i)
  {
    const auto a = seq.neighbors(i), b = par.neighbors(i), c = from_point_set.neighbors(i),
               d = from_pairs.neighbors(i);
    REQUIRE(std::equal(a.begin(), a.end(), b.begin(), b.end()));
    REQUIRE(std::equal(a.begin(), a.end(), c.begin(), c.end()));
    REQUIRE(std::equal(a.begin(), a.end(), d.begin(), d.end()));
  }
}

TEST_CASE("Connected components of the graph separate distant objects", "[stage0][graph]")
{
  auto a = LS::generate_sample_shape<K>(LS::Sample_shape::sphere, 1500, 1);
  auto b = LS::generate_sample_shape<K>(LS::Sample_shape::sphere, 1500, 2);
  std::vector<Point> pts = a.points;
  for(const Point& p : b.points)
    pts.push_back(p + Vector(10., 0., 0.));
  const auto g = LS::build_neighborhood_graph(pts);
  std::vector<std::size_t> component;
  REQUIRE(g.connected_components(component) == 2);
  CHECK(component.front() != component.back());
}

// ---------------------------------------------------------------------------------------------
// Stage 0: the graph as a graph of the Boost Graph Library
// ---------------------------------------------------------------------------------------------

namespace {

typedef boost::graph_traits<LS::Neighborhood_graph> Graph_traits;

// Three spheres whose points are interleaved, so that the order of the components' smallest
// points (sphere 2, then 0, then 1) is neither the order of the spheres nor that of the blocks.
std::vector<Point> three_interleaved_spheres(std::vector<std::size_t>& sphere_of_point)
{
  std::vector<std::vector<Point> > spheres;
  for(unsigned int s = 0; s < 3; ++s)
  {
    spheres.emplace_back();
    for(const Point& p : LS::generate_sample_shape<K>(LS::Sample_shape::sphere, 600, s + 1).points)
      spheres.back().push_back(p + Vector(10. * s, 0., 0.));
  }
  std::vector<Point> pts;
  sphere_of_point.clear();
  for(std::size_t i = 0; i < 600; ++i)
    for(std::size_t s : {std::size_t(2), std::size_t(0), std::size_t(1)})
    {
      pts.push_back(spheres[s][i]);
      sphere_of_point.push_back(s);
    }
  return pts;
}

} // namespace

TEST_CASE("Neighborhood_graph models BGL's undirected VertexListGraph, IncidenceGraph, AdjacencyGraph, "
          "EdgeListGraph and AdjacencyMatrix, with vertex and edge indices",
          "[stage0][graph][bgl]")
{
  typedef LS::Neighborhood_graph G;
  BOOST_CONCEPT_ASSERT((boost::VertexListGraphConcept<G>));
  BOOST_CONCEPT_ASSERT((boost::IncidenceGraphConcept<G>));
  BOOST_CONCEPT_ASSERT((boost::AdjacencyGraphConcept<G>));
  BOOST_CONCEPT_ASSERT((boost::EdgeListGraphConcept<G>));
  BOOST_CONCEPT_ASSERT((boost::VertexAndEdgeListGraphConcept<G>));
  BOOST_CONCEPT_ASSERT((boost::AdjacencyMatrixConcept<G>));
  BOOST_CONCEPT_ASSERT((boost::ReadablePropertyGraphConcept<G, Graph_traits::vertex_descriptor, boost::vertex_index_t>));
  BOOST_CONCEPT_ASSERT((boost::ReadablePropertyGraphConcept<G, Graph_traits::edge_descriptor, boost::edge_index_t>));
  static_assert(std::is_same<Graph_traits::vertex_descriptor, std::size_t>::value, "vertices are point indices");
  static_assert(std::is_same<Graph_traits::edge_descriptor, G::Edge>::value, "edges are Neighborhood_graph::Edge");
  static_assert(std::is_same<Graph_traits::directed_category, boost::undirected_tag>::value, "undirected");
  static_assert(std::is_same<Graph_traits::edge_parallel_category, boost::disallow_parallel_edge_tag>::value,
                "no parallel edges");
  SUCCEED("the concept checks compile");
}

TEST_CASE("BGL's view of the graph agrees with its rows: out-edges, degrees, adjacent vertices, edges",
          "[stage0][graph][bgl]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::torus, 2000, 3);
  const auto g = LS::build_neighborhood_graph(cloud.points, LP::number_of_neighbors(10));
  REQUIRE(num_vertices(g) == g.number_of_points());
  REQUIRE(num_edges(g) == g.number_of_edges());
  const auto vertex_index = get(boost::vertex_index, g);
  std::size_t expected_vertex = 0;
  for(std::size_t v : CGAL::make_range(vertices(g)))
  {
    CHECK(v == expected_vertex++);
    CHECK(get(vertex_index, v) == v);
    REQUIRE(out_degree(v, g) == g.degree(v));
    // Out-edges are the entries of the row, seen from v, in the order of neighbors(v).
    const auto row = g.neighbors(v);
    std::vector<std::size_t> out_targets, adjacent;
    std::size_t entry = g.entry_begin(v);
    for(const auto& e : CGAL::make_range(out_edges(v, g)))
    {
      CHECK(source(e, g) == v);
      CHECK(e.entry == entry);
      CHECK(target(e, g) == g.target(entry));
      out_targets.push_back(target(e, g));
      ++entry;
    }
    for(std::size_t w : CGAL::make_range(adjacent_vertices(v, g)))
      adjacent.push_back(w);
    CHECK(std::equal(row.begin(), row.end(), out_targets.begin(), out_targets.end()));
    CHECK(std::equal(row.begin(), row.end(), adjacent.begin(), adjacent.end()));
  }
  CHECK(expected_vertex == g.number_of_points());
}

TEST_CASE("Edge indices number the undirected edges 0..m-1 in the order of edges(g), the same from both ends",
          "[stage0][graph][bgl]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::snowman, 2000, 4);
  const auto g = LS::build_neighborhood_graph(cloud.points, LP::number_of_neighbors(8));
  const auto edge_index = get(boost::edge_index, g);
  std::size_t position = 0;
  for(const auto& e : CGAL::make_range(edges(g)))
  {
    CHECK(source(e, g) < target(e, g)); // each edge once, from its smaller end
    CHECK(get(edge_index, e) == position++);
  }
  REQUIRE(position == num_edges(g));
  // From both ends: the two descriptors of an edge compare equal and have the same index, and
  // every index is reached twice, once from each end.
  std::vector<std::size_t> seen(num_edges(g), 0);
  for(std::size_t v = 0; v < num_vertices(g); ++v)
    for(const auto& e : CGAL::make_range(out_edges(v, g)))
    {
      const auto back = edge(target(e, g), v, g);
      REQUIRE(back.second);
      CHECK(back.first == e);
      CHECK(source(back.first, g) == target(e, g));
      CHECK(get(edge_index, back.first) == get(edge_index, e));
      CHECK(get(boost::edge_index, g, e) == get(edge_index, e));
      ++seen[get(edge_index, e)];
    }
  CHECK(std::all_of(seen.begin(), seen.end(), [](std::size_t c) { return c == 2; }));
  // edge(u, v) finds exactly the neighbors.
  const auto row = g.neighbors(0);
  for(std::size_t v = 1; v < 200; ++v)
    CHECK(edge(0, v, g).second == std::binary_search(row.begin(), row.end(), LS::Neighborhood_graph::Index(v)));
}

TEST_CASE("BGL's connected_components and breadth_first_search separate three interleaved spheres; "
          "component ids are in order of each component's smallest point",
          "[stage0][graph][bgl]")
{
  std::vector<std::size_t> sphere_of_point;
  const std::vector<Point> pts = three_interleaved_spheres(sphere_of_point);
  const auto g = LS::build_neighborhood_graph(pts);

  std::vector<std::size_t> by_bgl(num_vertices(g));
  REQUIRE(boost::connected_components(g, boost::make_iterator_property_map(by_bgl.begin(),
                                                                           get(boost::vertex_index, g))) == 3);
  std::vector<std::size_t> component;
  REQUIRE(g.connected_components(component) == 3);
  CHECK(component == by_bgl);
  // The points 0, 1, 2 are on spheres 2, 0, 1: the first points of the three components.
  const std::size_t expected_id_of_sphere[3] = {1, 2, 0};
  for(std::size_t i = 0; i < pts.size(); ++i)
    REQUIRE(component[i] == expected_id_of_sphere[sphere_of_point[i]]);

  // A breadth-first search from point 0 reaches its sphere and nothing else, and the hop
  // distances of neighbors differ by at most one.
  const std::size_t unreached = (std::numeric_limits<std::size_t>::max)();
  std::vector<std::size_t> hops(num_vertices(g), unreached);
  hops[0] = 0;
  auto hop_map = boost::make_iterator_property_map(hops.begin(), get(boost::vertex_index, g));
  boost::breadth_first_search(g, 0,
                              boost::visitor(boost::make_bfs_visitor(boost::record_distances(hop_map, boost::on_tree_edge()))));
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    REQUIRE((hops[i] != unreached) == (sphere_of_point[i] == sphere_of_point[0]));
    if(hops[i] == unreached)
      continue;
    for(auto j : g.neighbors(i))
      CHECK((std::max)(hops[i], hops[j]) - (std::min)(hops[i], hops[j]) <= 1);
  }
}

TEST_CASE("Cancelling the graph through the callback returns an empty graph", "[stage0][graph]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::sphere, 20000, 1);
  std::size_t calls = 0;
  const auto g = LS::build_neighborhood_graph<CGAL::Sequential_tag>(
    cloud.points, CGAL::parameters::callback(std::function<bool(double)>([&](double t) {
      ++calls;
      CHECK(t >= 0.);
      CHECK(t <= 1.);
      return false;
    })));
  CHECK(calls == 1);
  CHECK(g.number_of_points() == 0);
}

// ---------------------------------------------------------------------------------------------
// Stage 0: normals
// ---------------------------------------------------------------------------------------------

TEST_CASE("Estimated normals point outward on a sphere, a torus and a C shape", "[stage0][normals]")
{
  // The torus and the C shape have their centroid outside the surface. The smooth shapes have
  // no sharp edge: every point counts.
  for(LS::Sample_shape shape : {LS::Sample_shape::sphere, LS::Sample_shape::ellipsoid, LS::Sample_shape::torus})
  {
    const Normal_quality q = normal_quality(shape, 8000);
    INFO(LS::to_string(shape));
    CHECK(q.smooth == 8000);
    CHECK(q.within_30_degrees >= 0.99);
    CHECK(q.oriented >= 0.995);
  }
  // The C shape is a bent tube closed by flat caps with sharp rims.
  const Normal_quality c = normal_quality(LS::Sample_shape::c_shape, 8000);
  CHECK(c.smooth > 7000);
  CHECK(c.within_30_degrees >= 0.99);
  CHECK(c.oriented >= 0.995);
}

TEST_CASE("Normals do not flip across a thin wall: the cup, with noise", "[stage0][normals]")
{
  // The cup's wall is 0.08 thick, about two sample spacings at 10,000 points: the two sides
  // are kNN neighbors with parallel normals. An orientation tree that crosses the wall flips
  // whole regions (CGAL's mst_orient_normals oriented 60 % of these points correctly).
  CHECK(share_oriented(LS::generate_sample_shape<K>(LS::Sample_shape::cup, 10000, 1, 0.002)) >= 0.99);
}

TEST_CASE("Every disconnected object gets outward normals", "[stage0][normals]")
{
  const auto a = LS::generate_sample_shape<K>(LS::Sample_shape::torus, 5000, 1);
  const auto b = LS::generate_sample_shape<K>(LS::Sample_shape::sphere, 3000, 2);
  Pwn_vector pts;
  std::vector<Vector> exact;
  for(std::size_t i = 0; i < a.points.size(); ++i)
  {
    pts.emplace_back(a.points[i], Vector(0., 0., 0.));
    exact.push_back(a.normals[i]);
  }
  // The sphere sits below the torus, so it does not hold the highest point.
  for(std::size_t i = 0; i < b.points.size(); ++i)
  {
    pts.emplace_back(b.points[i] + Vector(0., 0., -6.), Vector(0., 0., 0.));
    exact.push_back(b.normals[i]);
  }
  LS::estimate_normals(pts, pwn_parameters());
  std::size_t good_a = 0, good_b = 0;
  for(std::size_t i = 0; i < pts.size(); ++i)
    if(angle_degrees(pts[i].second, exact[i]) < 30.)
      ++(i < a.points.size() ? good_a : good_b);
  CHECK(double(good_a) / double(a.points.size()) >= 0.99);
  CHECK(double(good_b) / double(b.points.size()) >= 0.99);
}

TEST_CASE("With a viewpoint, the normals of a one-sided scan face the scanner, wherever the cloud lies",
          "[stage0][normals][scan]")
{
  // The table from one side: its top and two sides of each leg, an open surface.
  LS::Scan_options<K> scan;
  const Point eye(2.5, -1.5, 1.6);
  scan.viewpoints = {eye};
  scan.resolution = 120;
  const auto cloud = LS::scan_sample_shape(LS::Sample_shape::table, scan, 3);
  REQUIRE(cloud.points.size() > 2000);
  const auto normals_from = [&](const Vector& shift, const Point& viewpoint) {
    Pwn_vector pts;
    for(const Point& p : cloud.points)
      pts.emplace_back(p + shift, Vector(0., 0., 0.));
    LS::estimate_normals(pts, LP::combine(pwn_parameters(), LP::viewpoint(viewpoint)));
    std::vector<Vector> normals;
    for(const auto& pn : pts)
      normals.push_back(pn.second);
    return normals;
  };
  const std::vector<Vector> toward = normals_from(Vector(0., 0., 0.), eye);
  std::size_t facing = 0;
  for(std::size_t i = 0; i < toward.size(); ++i)
    facing += toward[i] * cloud.normals[i] > 0.; // the scan's exact normals face the scanner
  CHECK(double(facing) / double(toward.size()) >= 0.99);
  // Far from the origin, the viewpoint moves with the cloud into the stages' frame.
  const Vector far(1e6, -2e6, 5e5);
  const std::vector<Vector> moved = normals_from(far, eye + far);
  std::size_t same_side = 0;
  for(std::size_t i = 0; i < toward.size(); ++i)
    same_side += toward[i] * moved[i] > 0.;
  CHECK(same_side == toward.size());
  // From the other side of the table the same points are seen from behind: every normal flips.
  const Point behind = CGAL::ORIGIN + (Point(0., 0., 0.8) - eye);
  const std::vector<Vector> away = normals_from(Vector(0., 0., 0.), behind);
  std::size_t flipped = 0;
  for(std::size_t i = 0; i < toward.size(); ++i)
    flipped += away[i] == -toward[i];
  CHECK(flipped == toward.size());
  // The graph overload reads the viewpoint in the range's frame too.
  Pwn_vector pts;
  for(const Point& p : cloud.points)
    pts.emplace_back(p + far, Vector(0., 0., 0.));
  const LS::Neighborhood_graph graph = LS::build_neighborhood_graph(pts, pwn_parameters());
  LS::estimate_normals(pts, graph, LP::combine(pwn_parameters(), LP::viewpoint(eye + far)));
  for(std::size_t i = 0; i < pts.size(); ++i)
    REQUIRE(pts[i].second == moved[i]);
  // A viewpoint that is not finite is an error that names it.
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(normals_from(Vector(0., 0., 0.), Point(0., inf, 0.)), Catch::Contains("the viewpoint"));
  CHECK_THROWS_WITH(normals_from(Vector(0., 0., 0.), Point(std::nan(""), 0., 0.)), Catch::Contains("is not finite"));
}

TEST_CASE("Without a viewpoint, the normals of a one-sided scan face the scanner: its surface bends away from them",
          "[stage0][normals][scan]")
{
  // Every generator shape scanned from 14 positions round it, half above and half below. Seen
  // from below, the table is its flat top's underside and the legs' sides: an open surface that
  // a vote by the divergence theorem oriented away from the scanner.
  for(int s = 0; s <= int(LS::Sample_shape::cup); ++s)
    for(int v = 0; v < 14; ++v)
    {
      const double azimuth = 2. * CGAL_PI * double(v) / 7., elevation = v % 2 ? 0.9 : -0.5;
      LS::Scan_options<K> scan;
      scan.viewpoints = {Point(3.5 * std::cos(azimuth) * std::cos(elevation),
                               3.5 * std::sin(azimuth) * std::cos(elevation), 3.5 * std::sin(elevation))};
      scan.resolution = 100;
      const auto cloud = LS::scan_sample_shape(LS::Sample_shape(s), scan, 3);
      INFO(LS::to_string(LS::Sample_shape(s)) << " seen from " << scan.viewpoints[0]);
      REQUIRE(cloud.points.size() > 500);
      CHECK(share_oriented(cloud) >= 0.99); // the scan's exact normals face the scanner
    }
}

TEST_CASE("estimate_normals on the graph of stage 0 gives the normals it gives alone", "[stage0][normals]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::snowman, 3000, 4);
  CGAL::Point_set_3<Point> alone, on_graph;
  for(const Point& p : cloud.points)
  {
    alone.insert(p);
    on_graph.insert(p);
  }
  LS::estimate_normals(alone);
  const LS::Neighborhood_graph graph = LS::build_neighborhood_graph(on_graph);
  LS::estimate_normals(on_graph, graph);
  REQUIRE(on_graph.has_normal_map());
  for(std::size_t i = 0; i < alone.size(); ++i)
    REQUIRE(alone.normal(i) == on_graph.normal(i));
  // The graph of another point set is an error that says so.
  CGAL::Point_set_3<Point> fewer;
  for(std::size_t i = 0; i + 1 < cloud.points.size(); ++i)
    fewer.insert(cloud.points[i]);
  CHECK_THROWS_WITH(LS::estimate_normals(fewer, graph),
                    Catch::Contains("the neighborhood graph has " + std::to_string(graph.number_of_points()) + " points"));
}

TEST_CASE("estimate_normals adds a normal map to a Point_set_3 and gives the same normals in parallel",
          "[stage0][normals]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::torus, 4000, 3);
  CGAL::Point_set_3<Point> a, b;
  for(const Point& p : cloud.points)
  {
    a.insert(p);
    b.insert(p);
  }
  REQUIRE(!a.has_normal_map());
  LS::estimate_normals<CGAL::Sequential_tag>(a);
  LS::estimate_normals<CGAL::Parallel_if_available_tag>(b);
  REQUIRE(a.has_normal_map());
  std::size_t good = 0;
  for(std::size_t i = 0; i < a.size(); ++i)
  {
    REQUIRE(a.normal(i) == b.normal(i));
    CHECK(std::abs(std::sqrt(a.normal(i).squared_length()) - 1.) < 1e-9);
    if(angle_degrees(a.normal(i), cloud.normals[i]) < 30.)
      ++good;
  }
  CHECK(double(good) / double(a.size()) >= 0.99);
}

TEST_CASE("The jet fit on the graph's neighbors gives CGAL::jet_estimate_normals' normals", "[stage0][normals]")
{
  // estimate_normals() feeds the jet fit from the neighborhood graph instead of querying a
  // second kd-tree; the unoriented normals must be CGAL's (the point and its k nearest, degree 2).
  namespace LI = CGAL::LCCH_segmentation::internal;
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::snowman, 5000, 2, 0.003);
  std::vector<LI::Point> points;
  for(const Point& p : cloud.points)
    points.push_back(LI::to_internal_point(p));
  for(std::size_t k : {std::size_t(8), std::size_t(16)})
  {
    INFO("k = " << k);
    const auto graph = LI::build_neighborhood_graph<CGAL::Sequential_tag>(points, k);
    std::vector<LI::Vector> ours, cgal(points.size());
    LI::estimate_normals<CGAL::Sequential_tag>(graph, k, ours);
    std::vector<std::uint32_t> indices(points.size());
    std::iota(indices.begin(), indices.end(), std::uint32_t(0));
    CGAL::jet_estimate_normals<CGAL::Sequential_tag>(
      indices, static_cast<unsigned int>(k),
      CGAL::parameters::point_map(LI::Indexed_map<LI::Point>(points))
        .normal_map(LI::Indexed_map<LI::Vector>(cgal))
        .degree_fitting(2));
    std::size_t same = 0;
    for(std::size_t i = 0; i < points.size(); ++i)
      if(std::abs(ours[i] * cgal[i]) > 1. - 1e-9)
        ++same;
    CHECK(same == points.size());
  }
}

// ---------------------------------------------------------------------------------------------
// Stage 1: relations and histograms on analytic surfaces (the paper's Table 3)
// ---------------------------------------------------------------------------------------------

TEST_CASE("Relation classes follow the thresholds", "[stage1]")
{
  const LS::Relation_thresholds t;
  CHECK(t.classify(0.) == LS::Relation_class::planar);
  CHECK(t.classify(0.049) == LS::Relation_class::planar);
  CHECK(t.classify(-0.049) == LS::Relation_class::planar);
  CHECK(t.classify(0.05) == LS::Relation_class::weak_convex);
  CHECK(t.classify(0.15) == LS::Relation_class::convex);
  CHECK(t.classify(-0.05) == LS::Relation_class::weak_concave);
  CHECK(t.classify(-0.15) == LS::Relation_class::concave);
  CHECK(t.classify(std::numeric_limits<double>::quiet_NaN()) == LS::Relation_class::undefined);
}

TEST_CASE("LCCH on analytic surfaces: signs and orderings of the paper's Table 3", "[stage1]")
{
  const auto interior = [](const Point& p) { return std::abs(p.x()) < 0.8 && std::abs(p.y()) < 0.8; };

  SECTION("plane: mean ~0 with near-zero variance, all planar")
  {
    const Pwn_vector pts = sample_height_field(60, [](double, double) { return 0.; },
                                               [](double, double) { return 0.; },
                                               [](double, double) { return 0.; });
    const auto g = LS::build_neighborhood_graph(pts, pwn_parameters());
    const auto f = LS::compute_concave_convex_features(pts, g, pwn_parameters());
    const auto s = relation_statistics(pts, g, f, interior);
    CHECK(std::abs(s.mean) < 1e-12);
    CHECK(s.variance < 1e-12);
    for(std::size_t i = 0; i < pts.size(); ++i)
      CHECK(f.share(i, LS::Relation_class::planar) == 1.f);
  }

  SECTION("ellipsoid: every relation positive")
  {
    const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::ellipsoid, 4000, 1);
    const Pwn_vector pts = with_exact_normals(cloud);
    const auto g = LS::build_neighborhood_graph(pts, pwn_parameters());
    const auto f = LS::compute_concave_convex_features(pts, g, pwn_parameters());
    const auto s = relation_statistics(pts, g, f, [](const Point&) { return true; });
    CHECK(s.mean > 0.02);
    for(std::size_t e = 0; e < g.number_of_entries(); ++e)
      CHECK(f.relation(e) > 0.);
    for(std::size_t i = 0; i < pts.size(); ++i)
      CHECK(f.concave_share(i) == 0.);
  }

  SECTION("convex cylinder: positive mean, ~0 along the axis")
  {
    const double r = 0.3;
    const Pwn_vector pts = sample_patch(70, [&](double u, double v) {
      const double a = 2. * CGAL_PI * u, z = 2. * v - 1.;
      return Point_with_normal(Point(r * std::cos(a), r * std::sin(a), z), Vector(std::cos(a), std::sin(a), 0.));
    });
    const auto g = LS::build_neighborhood_graph(pts, pwn_parameters());
    const auto f = LS::compute_concave_convex_features(pts, g, pwn_parameters());
    const auto keep = [](const Point& p) { return std::abs(p.z()) < 0.8; };
    const auto s = relation_statistics(pts, g, f, keep);
    CHECK(s.mean > 0.02);
    // c_ij = |Delta xy|^2 / (r |Delta|): near zero when the neighbor lies along the axis.
    for(std::size_t i = 0; i < pts.size(); ++i)
      for(std::size_t e = g.entry_begin(i); e < g.entry_end(i); ++e)
      {
        const Vector d = pts[i].first - pts[g.target(e)].first;
        const double horizontal = std::sqrt(d.x() * d.x() + d.y() * d.y());
        CHECK(f.relation(e) >= -1e-9);
        if(horizontal < 0.1 * std::abs(d.z()))
          CHECK(f.relation(e) < 0.05 * std::abs(d.z()) / r + 1e-9);
      }
  }

  SECTION("concave surface: negative mean, no convex relation")
  {
    // Outward normal of the solid below the bowl z = (x^2 + y^2) / 2.
    const Pwn_vector pts = sample_height_field(60, [](double x, double y) { return 0.5 * (x * x + y * y); },
                                               [](double x, double) { return x; },
                                               [](double, double y) { return y; });
    const auto g = LS::build_neighborhood_graph(pts, pwn_parameters());
    const auto f = LS::compute_concave_convex_features(pts, g, pwn_parameters());
    const auto s = relation_statistics(pts, g, f, interior);
    CHECK(s.mean < -0.01);
    for(std::size_t i = 0; i < pts.size(); ++i)
      CHECK(f.convex_share(i) == 0.);
  }

  SECTION("saddle z = x^2/p - y^2/q: concave, convex and planar relations mixed")
  {
    // Relation values scale with curvature times neighbor distance: curvature 2 at a spacing
    // of about 0.035 puts most relations beyond the planar threshold.
    const double p = 1., q = 1.;
    const Pwn_vector pts = sample_height_field(30, [&](double x, double y) { return x * x / p - y * y / q; },
                                               [&](double x, double) { return 2. * x / p; },
                                               [&](double, double y) { return -2. * y / q; }, 0.5);
    const auto g = LS::build_neighborhood_graph(pts, pwn_parameters());
    const auto f = LS::compute_concave_convex_features(pts, g, pwn_parameters());
    std::size_t mixed = 0, count = 0;
    double concave = 0., convex = 0., planar = 0.;
    for(std::size_t i = 0; i < pts.size(); ++i)
    {
      if(std::abs(pts[i].first.x()) > 0.4 || std::abs(pts[i].first.y()) > 0.4)
        continue;
      ++count;
      concave += f.concave_share(i);
      convex += f.convex_share(i);
      planar += f.share(i, LS::Relation_class::planar);
      if(f.concave_share(i) > 0. && f.convex_share(i) > 0.)
        ++mixed;
    }
    CHECK(double(mixed) / double(count) > 0.9);
    CHECK(concave / double(count) > 0.2);
    CHECK(convex / double(count) > 0.2);
    CHECK(planar / double(count) > 0.2);
    // Symmetric in x and y: as much concave as convex.
    CHECK(std::abs(concave - convex) / double(count) < 0.05);
  }
}

TEST_CASE("Histograms are shares that sum to one, and do not depend on the thread count", "[stage1]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::table, 6000, 2);
  const Pwn_vector pts = with_exact_normals(cloud);
  const auto g = LS::build_neighborhood_graph(pts, pwn_parameters());
  const auto seq = LS::compute_concave_convex_features<CGAL::Sequential_tag>(pts, g, pwn_parameters());
  const auto par = LS::compute_concave_convex_features<CGAL::Parallel_if_available_tag>(pts, g, pwn_parameters());
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    const auto& h = seq.histogram(i);
    double sum = 0.;
    for(float s : h)
    {
      CHECK(s >= 0.f);
      sum += s;
    }
    CHECK(sum == Approx(1.).epsilon(1e-5));
    CHECK(h == par.histogram(i));
  }
}

TEST_CASE("The crease where two convex blobs meet holds saddle feature points; the inside of a cup none",
          "[stage1][saddle]")
{
  SECTION("snowman crease")
  {
    const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::snowman, 6000, 1);
    const Pwn_vector pts = with_exact_normals(cloud);
    const auto g = LS::build_neighborhood_graph(pts, pwn_parameters());
    const auto f = LS::compute_concave_convex_features(pts, g, pwn_parameters());
    // A point is on a crease when one of its neighbors belongs to another part; sectors[c][s]
    // counts the saddle points of crease c (0: between spheres 0 and 1, 1: between 1 and 2)
    // in the azimuth sector s of 45 degrees.
    std::size_t saddle = 0, saddle_on_crease = 0;
    std::array<std::array<std::size_t, 8>, 2> sectors{};
    for(std::size_t i = 0; i < pts.size(); ++i)
    {
      if(!LS::is_saddle_feature_point(f, i))
        continue;
      ++saddle;
      int other = -1;
      for(auto j : g.neighbors(i))
        if(cloud.labels[j] != cloud.labels[i])
          other = cloud.labels[j];
      if(other < 0)
        continue;
      ++saddle_on_crease;
      const double azimuth = std::atan2(pts[i].first.y(), pts[i].first.x()) + CGAL_PI;
      const std::size_t sector = (std::min)(std::size_t(7), std::size_t(azimuth / (CGAL_PI / 4.)));
      ++sectors[std::size_t((std::min)(other, cloud.labels[i]))][sector];
    }
    CHECK(saddle > 20);
    CHECK(double(saddle_on_crease) / double(saddle) > 0.95);
    // Both creases, and more than one side of each, hold saddle points.
    for(const auto& crease : sectors)
      CHECK(std::count_if(crease.begin(), crease.end(), [](std::size_t count) { return count > 0; }) >= 4);
  }

  SECTION("a bowl-shaped concave surface with only concave and planar relations")
  {
    const Pwn_vector pts = sample_height_field(30, [](double x, double y) { return x * x + y * y; },
                                               [](double x, double) { return 2. * x; },
                                               [](double, double y) { return 2. * y; }, 0.5);
    const auto g = LS::build_neighborhood_graph(pts, pwn_parameters());
    const auto f = LS::compute_concave_convex_features(pts, g, pwn_parameters());
    std::size_t concave_enough = 0, interior = 0;
    for(std::size_t i = 0; i < pts.size(); ++i)
    {
      CHECK(!LS::is_saddle_feature_point(f, i));
      if(std::abs(pts[i].first.x()) < 0.4 && std::abs(pts[i].first.y()) < 0.4)
      {
        ++interior;
        concave_enough += f.concave_share(i) >= 0.48 && f.share(i, LS::Relation_class::planar) < 0.15;
      }
    }
    // Without the cup rule these points would all be taken for boundaries.
    CHECK(concave_enough > interior / 2);
  }

  SECTION("the generated cup: no saddle point on the inner wall away from the handle")
  {
    const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::cup, 12000, 1);
    const Pwn_vector pts = with_exact_normals(cloud);
    const auto g = LS::build_neighborhood_graph(pts, pwn_parameters());
    const auto f = LS::compute_concave_convex_features(pts, g, pwn_parameters());
    std::size_t handle_crease_saddle = 0;
    for(std::size_t i = 0; i < pts.size(); ++i)
    {
      bool on_crease = false;
      for(auto j : g.neighbors(i))
        on_crease = on_crease || cloud.labels[j] != cloud.labels[i];
      // Points whose every relation is concave or planar never qualify.
      if(f.convex_share(i) == 0.)
        CHECK(!LS::is_saddle_feature_point(f, i));
      if(on_crease && LS::is_saddle_feature_point(f, i))
        ++handle_crease_saddle;
    }
    CHECK(handle_crease_saddle > 0);
  }
}

// ---------------------------------------------------------------------------------------------
// Bad input
// ---------------------------------------------------------------------------------------------

TEST_CASE("Bad input gives a clear error naming the problem", "[stage0][stage1][bad_input]")
{
  const auto message_of = [](auto&& f) -> std::string {
    try
    {
      f();
    }
    catch(const LS::Invalid_input_error& e)
    {
      return e.what();
    }
    return "no error";
  };
  const auto contains = [](const std::string& text, const std::string& word) {
    return text.find(word) != std::string::npos;
  };

  std::vector<Point> empty;
  CHECK(contains(message_of([&] { LS::build_neighborhood_graph(empty); }), "empty"));

  std::vector<Point> few = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)};
  CHECK(contains(message_of([&] { LS::build_neighborhood_graph(few); }), "at least 17"));

  std::vector<Point> pts = LS::generate_sample_shape<K>(LS::Sample_shape::sphere, 500, 1).points;
  std::vector<Point> with_nan = pts;
  with_nan[42] = Point(std::numeric_limits<double>::quiet_NaN(), 0., 0.);
  CHECK(contains(message_of([&] { LS::build_neighborhood_graph(with_nan); }), "point 42"));
  std::vector<Point> with_inf = pts;
  with_inf[7] = Point(0., std::numeric_limits<double>::infinity(), 0.);
  CHECK(contains(message_of([&] { LS::build_neighborhood_graph(with_inf); }), "non-finite"));

  std::vector<Point> identical(100, Point(1., 2., 3.));
  CHECK(contains(message_of([&] { LS::build_neighborhood_graph(identical); }), "coincide"));

  CHECK(contains(message_of([&] { LS::build_neighborhood_graph(pts, LP::number_of_neighbors(1)); }),
                 "number_of_neighbors"));

  // Normals: missing, zero, non-finite.
  CGAL::Point_set_3<Point> no_normals;
  for(const Point& p : pts)
    no_normals.insert(p);
  const auto g = LS::build_neighborhood_graph(no_normals);
  CHECK(contains(message_of([&] { LS::compute_concave_convex_features(no_normals, g); }), "no normals"));

  Pwn_vector pwn;
  for(const Point& p : pts)
    pwn.emplace_back(p, p - CGAL::ORIGIN);
  pwn[3].second = Vector(0., 0., 0.);
  CHECK(contains(message_of([&] { LS::compute_concave_convex_features(pwn, g, pwn_parameters()); }),
                 "normal of point 3 is zero"));
  pwn[3].second = Vector(std::numeric_limits<double>::quiet_NaN(), 0., 0.);
  CHECK(contains(message_of([&] { LS::compute_concave_convex_features(pwn, g, pwn_parameters()); }),
                 "normal of point 3 is not finite"));

  // A graph of another point set.
  pwn[3].second = Vector(1., 0., 0.);
  Pwn_vector shorter(pwn.begin(), pwn.begin() + 400);
  CHECK(contains(message_of([&] { LS::compute_concave_convex_features(shorter, g, pwn_parameters()); }),
                 "graph has 500 points"));

  // Inconsistent thresholds.
  CHECK(contains(message_of([&] {
                   LS::Segmentation_options o;
                   o.features.thresholds.planar = 0.2;
                   o.features.thresholds.convex = 0.1;
                   LS::compute_concave_convex_features(pwn, g, LP::combine(pwn_parameters(), LP::segmentation_options(o)));
                 }),
                 "thresholds"));
}

TEST_CASE("Non-unit normals are normalized; duplicates never produce NaN shares", "[stage1][bad_input]")
{
  const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::sphere, 2000, 4);
  Pwn_vector unit = with_exact_normals(cloud), scaled = unit;
  for(auto& p : scaled)
    p.second = p.second * 7.5;
  const auto g = LS::build_neighborhood_graph(unit, pwn_parameters());
  const auto a = LS::compute_concave_convex_features(unit, g, pwn_parameters());
  const auto b = LS::compute_concave_convex_features(scaled, g, pwn_parameters());
  for(std::size_t i = 0; i < unit.size(); ++i)
    for(std::size_t c = 0; c < 5; ++c)
      CHECK(a.histogram(i)[c] == Approx(b.histogram(i)[c]).margin(1e-6));

  // Every point of the first half duplicated, one point repeated 40 times (more than k).
  Pwn_vector dup = unit;
  for(std::size_t i = 0; i < 1000; ++i)
    dup.push_back(unit[i]);
  for(int r = 0; r < 40; ++r)
    dup.push_back(unit[5]);
  const auto gd = LS::build_neighborhood_graph(dup, pwn_parameters());
  const auto fd = LS::compute_concave_convex_features(dup, gd, pwn_parameters());
  std::size_t undefined = 0;
  for(std::size_t i = 0; i < dup.size(); ++i)
  {
    double sum = 0.;
    for(float s : fd.histogram(i))
    {
      CHECK(std::isfinite(s));
      sum += s;
    }
    CHECK((sum == Approx(1.).epsilon(1e-5) || sum == 0.));
    for(std::size_t e = gd.entry_begin(i); e < gd.entry_end(i); ++e)
      if(fd.relation_class(e) == LS::Relation_class::undefined)
      {
        ++undefined;
        CHECK(dup[gd.target(e)].first == dup[i].first);
      }
  }
  CHECK(undefined > 0);

  // Normal estimation on a cloud with duplicates gives finite unit normals everywhere.
  Pwn_vector dup_no_normals = dup;
  LS::estimate_normals(dup_no_normals, pwn_parameters());
  for(const auto& p : dup_no_normals)
  {
    CHECK(std::isfinite(p.second.x()));
    CHECK(std::abs(std::sqrt(p.second.squared_length()) - 1.) < 1e-6);
  }
}

TEST_CASE("combine joins CGAL's and the package's named parameters; the later value wins", "[parameters]")
{
  const auto np = LP::combine(CGAL::parameters::point_map(Point_map()), LP::number_of_neighbors(12),
                              LP::granularity(0.7), LP::number_of_neighbors(20));
  CHECK(CGAL::parameters::choose_parameter(
          CGAL::parameters::get_parameter(np, LS::internal_np::granularity), 0.) == 0.7);
  CHECK(CGAL::parameters::choose_parameter(
          CGAL::parameters::get_parameter(np, LS::internal_np::number_of_neighbors), 0) == 20);
  CHECK(!CGAL::parameters::is_default_parameter<decltype(np), CGAL::internal_np::point_t>::value);
  CHECK(CGAL::parameters::is_default_parameter<decltype(np), CGAL::internal_np::normal_t>::value);
}

// ---------------------------------------------------------------------------------------------
// Reading files
// ---------------------------------------------------------------------------------------------

#include <CGAL/LCCH_segmentation/io.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace {

std::string write_temporary(const std::string& name, const std::string& content)
{
  const std::string path = (std::filesystem::temp_directory_path() / ("lcch_test_" + name)).string();
  std::ofstream out(path, std::ios::binary);
  out << content;
  return path;
}

std::string read_error(const std::string& path)
{
  CGAL::Point_set_3<Point> ps;
  try
  {
    LS::read_point_set(path, ps);
  }
  catch(const LS::Invalid_input_error& e)
  {
    return e.what();
  }
  return "no error";
}

} // namespace

TEST_CASE("read_point_set names the problem of unreadable files", "[io][bad_input]")
{
  const auto contains = [](const std::string& text, const std::string& word) {
    INFO(text);
    return text.find(word) != std::string::npos;
  };
  CHECK(contains(read_error("does_not_exist.ply"), "cannot open"));
  CHECK(contains(read_error(write_temporary("empty.ply", "")), "is empty"));
  CHECK(contains(read_error(write_temporary("points.txt", "0 0 0\n")), "unknown format"));
  CHECK(contains(read_error(write_temporary("header_only.ply",
                                            "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                                            "property float y\nproperty float z\nend_header\n")),
                 "holds no point"));
  // A binary PLY announcing 100 vertices but holding 3.
  std::string truncated = "ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty float x\n"
                          "property float y\nproperty float z\nend_header\n";
  truncated += std::string(36, '\0');
  CHECK(contains(read_error(write_temporary("truncated.ply", truncated)), "cannot parse"));
  CHECK(contains(read_error(write_temporary("garbage.ply", "ply\nthis is not a header\n")), "cannot parse"));
  // Text readers reject "nan"; a binary PLY can carry one.
  CHECK(contains(read_error(write_temporary("nan.xyz", "0 0 0\n1 0 0\nnan 1 0\n")), "cannot parse"));
  std::string with_nan = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                         "property float y\nproperty float z\nend_header\n";
  const float coordinates[9] = {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, std::numeric_limits<float>::quiet_NaN(), 1.f, 0.f};
  with_nan.append(reinterpret_cast<const char*>(coordinates), sizeof(coordinates));
  CHECK(contains(read_error(write_temporary("nan.ply", with_nan)), "point 2 has a non-finite coordinate"));
  CHECK(contains(read_error(write_temporary("text.xyz", "hello world\n")), "lcch_test_text.xyz'"));
}

TEST_CASE("read_point_set keeps the label property of the shipped samples", "[io]")
{
  CGAL::Point_set_3<Point> ps;
  LS::read_point_set(std::string(LCCH_SOURCE_DIR) + "/data/table.ply", ps);
  CHECK(ps.size() == 20000);
  CHECK(ps.has_normal_map());
  auto label = ps.property_map<int>("label");
  REQUIRE(label.second);
  std::set<int> labels;
  for(auto idx : ps)
    labels.insert(label.first[idx]);
  CHECK(labels == std::set<int>{0, 1, 2, 3, 4});

  // Zero normals everywhere are dropped so that normals get estimated.
  CHECK(!ps.empty());
  const std::string zero_normals = write_temporary(
    "zero_normals.xyz", "0 0 0 0 0 0\n1 0 0 0 0 0\n0 1 0 0 0 0\n");
  CGAL::Point_set_3<Point> z;
  LS::read_point_set(zero_normals, z);
  CHECK(z.size() == 3);
  CHECK(!z.has_normal_map());
}

TEST_CASE("Reference-density normalization makes relation values independent of the sampling density",
          "[stage1][normalization]")
{
  // On a sphere of radius 1, c_ij = |c_i - c_j|: with the paper's values the mean relation
  // halves when the point count quadruples; normalized to a reference density it stays.
  const auto mean_relation = [](std::size_t n, LS::Relation_normalization normalization) {
    const auto cloud = LS::generate_sample_shape<K>(LS::Sample_shape::sphere, n, 1);
    const Pwn_vector pts = with_exact_normals(cloud);
    const auto g = LS::build_neighborhood_graph(pts, pwn_parameters());
    LS::Segmentation_options o;
    o.features.normalization = normalization;
    o.features.reference_number_of_points = 3000.;
    const auto f = LS::compute_concave_convex_features(pts, g, LP::combine(pwn_parameters(), LP::segmentation_options(o)));
    double sum = 0.;
    for(std::size_t e = 0; e < g.number_of_entries(); ++e)
      sum += f.relation(e);
    return sum / double(g.number_of_entries());
  };
  const double none_sparse = mean_relation(2000, LS::Relation_normalization::none);
  const double none_dense = mean_relation(8000, LS::Relation_normalization::none);
  CHECK(none_dense / none_sparse == Approx(0.5).epsilon(0.1));
  const double ref_sparse = mean_relation(2000, LS::Relation_normalization::reference_density);
  const double ref_dense = mean_relation(8000, LS::Relation_normalization::reference_density);
  CHECK(ref_dense / ref_sparse == Approx(1.).epsilon(0.05));
  // At the reference density itself it matches the mean-spacing normalization.
  CHECK(mean_relation(3000, LS::Relation_normalization::reference_density) ==
        Approx(mean_relation(3000, LS::Relation_normalization::mean_spacing)).epsilon(1e-9));
}

TEST_CASE("Relation_normalization: names round-trip and a bad name is reported with the valid names",
          "[relations][names]")
{
  const std::vector<std::pair<LS::Relation_normalization, std::string>> expected = {
      {LS::Relation_normalization::none, "none"},
      {LS::Relation_normalization::mean_spacing, "mean_spacing"},
      {LS::Relation_normalization::reference_density, "reference_density"}};
  for(const auto& entry : expected)
  {
    CHECK(LS::to_string(entry.first) == entry.second);
    CHECK(LS::relation_normalization_from_string(entry.second) == entry.first);
  }
  // A name in the wrong case: the message quotes it and lists every valid name.
  CHECK_THROWS_AS(LS::relation_normalization_from_string("Mean_spacing"), std::invalid_argument);
  CHECK_THROWS_WITH(LS::relation_normalization_from_string("Mean_spacing"),
                    Catch::Contains("\"Mean_spacing\"") && Catch::Contains(expected[0].second) &&
                      Catch::Contains(expected[1].second) && Catch::Contains(expected[2].second));
  CHECK_THROWS_AS(LS::relation_normalization_from_string(""), std::invalid_argument);
  CHECK_THROWS_WITH(LS::to_string(LS::Relation_normalization(9)), Catch::Contains("Relation_normalization"));
}
