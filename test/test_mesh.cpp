// segment_mesh(): triangle meshes in, a segment per face out. The meshes are surfaces of
// revolution built here (a dumbbell, a snowman, a sphere) whose faces know their part, on
// CGAL::Surface_mesh and CGAL::Polyhedron_3.

#include <catch2/catch.hpp>

#include <CGAL/LCCH_segmentation/rand_index.h>
#include <CGAL/LCCH_segmentation/segment_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/IO/Color.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/OFF.h>
#include <CGAL/Surface_mesh/IO/PLY.h>
#include <CGAL/boost/graph/Euler_operations.h>

#if __has_include("psb/sampling.h")
#include "psb/sampling.h"
#define LCCH_TEST_HAS_PSB_SAMPLING 1
#endif

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <numeric>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace LS = CGAL::LCCH_segmentation;
namespace LP = CGAL::LCCH_segmentation::parameters;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;

namespace {

constexpr int sentinel = -7;
const double pi = std::acos(-1.);

// A triangle soup with the part of every face.
struct Soup
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > faces;
  std::vector<int> parts;
};

// A piece of a meridian, (r, z) at t in [0, 1], and the part of the surface it sweeps.
struct Profile_piece
{
  std::function<std::pair<double, double>(double)> at;
  int part;
  int steps;
};

// The sphere of centre (0, 0, c) and radius R between heights z0 < z1.
Profile_piece sphere_piece(double c, double R, double z0, double z1, int part, int steps)
{
  const double a = std::acos((std::max)(-1., (std::min)(1., (z0 - c) / R)));
  const double b = std::acos((std::max)(-1., (std::min)(1., (z1 - c) / R)));
  return {[=](double t) {
            const double phi = a + t * (b - a);
            return std::make_pair(R * std::sin(phi), c + R * std::cos(phi));
          },
          part, steps};
}

// The cylinder of radius r between heights z0 < z1.
Profile_piece cylinder_piece(double r, double z0, double z1, int part, int steps)
{
  return {[=](double t) { return std::make_pair(r, z0 + t * (z1 - z0)); }, part, steps};
}

// The closed surface swept by the meridian around the z axis, from its bottom pole (r = 0) to
// its top pole, with `segments` vertices per ring; faces oriented outward.
Soup revolve(const std::vector<Profile_piece>& pieces, std::size_t segments)
{
  std::vector<std::pair<double, double> > meridian;
  std::vector<int> segment_part; // of the meridian segment ending at each point after the first
  for(const Profile_piece& piece : pieces)
    for(int s = meridian.empty() ? 0 : 1; s <= piece.steps; ++s)
    {
      if(!meridian.empty())
        segment_part.push_back(piece.part);
      meridian.push_back(piece.at(double(s) / piece.steps));
    }
  const std::size_t P = meridian.size(), S = segments;
  Soup soup;
  soup.points.push_back(Point(0., 0., meridian.front().second));
  for(std::size_t k = 1; k + 1 < P; ++k)
    for(std::size_t j = 0; j < S; ++j)
    {
      const double angle = 2. * pi * double(j) / double(S);
      soup.points.push_back(
        Point(meridian[k].first * std::cos(angle), meridian[k].first * std::sin(angle), meridian[k].second));
    }
  soup.points.push_back(Point(0., 0., meridian.back().second));
  const std::size_t top = soup.points.size() - 1;
  const auto ring = [&](std::size_t k, std::size_t j) { return 1 + (k - 1) * S + j % S; };
  const auto add = [&](std::size_t a, std::size_t b, std::size_t c, int part) {
    soup.faces.push_back({a, b, c});
    soup.parts.push_back(part);
  };
  for(std::size_t j = 0; j < S; ++j)
    add(0, ring(1, j + 1), ring(1, j), segment_part[0]);
  for(std::size_t k = 1; k + 2 < P; ++k)
    for(std::size_t j = 0; j < S; ++j)
    {
      add(ring(k, j), ring(k, j + 1), ring(k + 1, j + 1), segment_part[k]);
      add(ring(k, j), ring(k + 1, j + 1), ring(k + 1, j), segment_part[k]);
    }
  for(std::size_t j = 0; j < S; ++j)
    add(top, ring(P - 2, j), ring(P - 2, j + 1), segment_part[P - 2]);
  return soup;
}

// Two spheres of radius 0.35 joined by a bar of radius 0.12, as the generator's dumbbell:
// parts 0 (sphere), 1 (bar), 2 (sphere); 3072 faces.
Soup dumbbell()
{
  const double R = 0.35, r = 0.12, c = 0.7, neck = c - std::sqrt(R * R - r * r);
  return revolve({sphere_piece(-c, R, -c - R, -neck, 0, 20), cylinder_piece(r, -neck, neck, 1, 8),
                  sphere_piece(c, R, neck, c + R, 2, 20)},
                 32);
}

// Two spheres of radii 0.5 and 0.35, centres 0.7 apart, meeting along a sharp concave crease:
// parts 0 (bottom) and 1 (top). `steps` rings per sphere.
Soup snowman(int steps = 24, std::size_t segments = 32)
{
  const double z = 0.441; // where the two spheres meet: z^2 + rho^2 = 0.25, (z - 0.7)^2 + rho^2 = 0.1225
  return revolve({sphere_piece(0., 0.5, -0.5, z, 0, steps), sphere_piece(0.7, 0.35, z, 1.05, 1, steps)}, segments);
}

Soup sphere() { return revolve({sphere_piece(0., 1., -1., 1., 0, 24)}, 32); }

template <typename PolygonMesh>
PolygonMesh to_mesh(const Soup& soup)
{
  PolygonMesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(soup.points, soup.faces, mesh);
  REQUIRE(num_faces(mesh) == soup.faces.size());
  return mesh;
}

// What segment_mesh() did on a Surface_mesh: the segment of every face in face order, or the
// error's message; `untouched` when every face still holds the sentinel.
struct Outcome
{
  std::size_t segments = 0;
  std::vector<int> labels;
  bool error = false;
  std::string message;
  bool untouched = true;
};

template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename NP = LP::Default_named_parameters>
Outcome segment(const Mesh& mesh, const NP& np = LP::default_values())
{
  Outcome o;
  Mesh copy = mesh; // the face map lives on a copy, so the input stays const
  auto map = copy.add_property_map<Mesh::Face_index, int>("f:segment", sentinel).first;
  try
  {
    o.segments = LS::segment_mesh<ConcurrencyTag>(static_cast<const Mesh&>(copy), map, np);
  }
  catch(const LS::Invalid_input_error& e)
  {
    o.error = true;
    o.message = e.what();
  }
  for(Mesh::Face_index f : faces(copy))
  {
    o.labels.push_back(map[f]);
    o.untouched = o.untouched && map[f] == sentinel;
  }
  return o;
}

// Every face has an id in 0..K-1, and every id is used.
void check_labelling(const Outcome& o, std::size_t number_of_faces)
{
  INFO(o.message);
  REQUIRE(!o.error);
  REQUIRE(o.labels.size() == number_of_faces);
  REQUIRE(o.segments >= 1);
  std::set<int> used(o.labels.begin(), o.labels.end());
  CHECK(*used.begin() == 0);
  CHECK(std::size_t(*used.rbegin()) + 1 == o.segments);
  CHECK(used.size() == o.segments);
}

auto samples(std::size_t n) { return LP::number_of_samples(n); }

} // namespace

TEST_CASE("Every face of a Surface_mesh gets an id in 0..K-1, all used; a Polyhedron_3 of the same faces gets the "
          "same labels",
          "[mesh][api]")
{
  const Soup soup = dumbbell();
  const Mesh mesh = to_mesh<Mesh>(soup);
  const Outcome o = segment(mesh, samples(6000));
  check_labelling(o, soup.faces.size());

  const Polyhedron polyhedron = to_mesh<Polyhedron>(soup);
  Polyhedron writable = polyhedron;
  auto map = get(CGAL::dynamic_face_property_t<int>(), writable);
  const std::size_t K = LS::segment_mesh(static_cast<const Polyhedron&>(writable), map, samples(6000));
  std::vector<int> labels;
  for(auto f : faces(writable))
    labels.push_back(get(map, f));
  CHECK(K == o.segments);
  CHECK(labels == o.labels);

  LS::Mesh_refinement_options refine;
  refine.refine_borders = true;
  const auto refined = LP::combine(samples(6000), LP::mesh_refinement_options(refine));
  const Outcome r = segment(mesh, refined);
  check_labelling(r, soup.faces.size());
  LS::segment_mesh(static_cast<const Polyhedron&>(writable), map, refined);
  labels.clear();
  for(auto f : faces(writable))
    labels.push_back(get(map, f));
  CHECK(labels == r.labels);
}

TEST_CASE("The positions come from vertex_point_map when it is given", "[mesh][api]")
{
  const Soup soup = dumbbell();
  const Mesh mesh = to_mesh<Mesh>(soup);
  const Outcome expected = segment(mesh, samples(4000));
  // The mesh's own points are not finite; the map holds the real ones.
  Mesh moved = mesh;
  auto real = moved.add_property_map<Mesh::Vertex_index, Point>("v:real").first;
  for(Mesh::Vertex_index v : vertices(moved))
  {
    real[v] = moved.point(v);
    moved.point(v) = Point(std::numeric_limits<double>::quiet_NaN(), 0., 0.);
  }
  const Outcome o =
    segment(moved, LP::combine(samples(4000), CGAL::parameters::vertex_point_map(real).geom_traits(K())));
  check_labelling(o, soup.faces.size());
  CHECK(o.labels == expected.labels);
}

TEST_CASE("A dumbbell is segmented into its spheres and bar, a snowman into its two balls", "[mesh][parts]")
{
  {
    const Soup soup = dumbbell();
    const Outcome o = segment(to_mesh<Mesh>(soup), samples(6000));
    check_labelling(o, soup.faces.size());
    CHECK(o.segments == 3);
    CHECK(LS::rand_index(o.labels, soup.parts) >= 0.97);
  }
  {
    const Soup soup = snowman();
    const Outcome o = segment(to_mesh<Mesh>(soup), samples(6000));
    check_labelling(o, soup.faces.size());
    CHECK(o.segments == 2);
    CHECK(LS::rand_index(o.labels, soup.parts) >= 0.97);
  }
}

TEST_CASE("At the defaults, the mesh is sampled at 20000 points, whose normals are estimated as a point set's",
          "[mesh][defaults]")
{
  const Soup soup = dumbbell();
  LS::Segmentation_report report;
  const Outcome o = segment(to_mesh<Mesh>(soup), LP::segmentation_report(&report));
  check_labelling(o, soup.faces.size());
  CHECK(report.input_points == LS::default_number_of_samples);
  CHECK(report.normals_estimated);
  CHECK(o.segments == 3);
  CHECK(LS::rand_index(o.labels, soup.parts) >= 0.97);
}

TEST_CASE("The mesh's orientation does not matter: inverted faces give the same parts", "[mesh][defaults]")
{
  const Soup soup = dumbbell();
  Soup inverted = soup;
  for(auto& f : inverted.faces)
    std::swap(f[0], f[1]);
  const Outcome outward = segment(to_mesh<Mesh>(soup), samples(6000));
  const Outcome inward = segment(to_mesh<Mesh>(inverted), samples(6000));
  check_labelling(inward, soup.faces.size());
  CHECK(inward.segments == outward.segments);
  CHECK(LS::rand_index(inward.labels, soup.parts) >= 0.97);
}

TEST_CASE("A face takes the majority label of its samples, ties to the smallest; a face without a sample the label "
          "of the sample nearest to its centroid",
          "[mesh][transfer]")
{
  // Four faces of a strip along x; faces 2 and 3 have no sample.
  const std::vector<LS::internal::Triangle> triangles = {
    {{LS::internal::Point(0, 0, 0), LS::internal::Point(1, 0, 0), LS::internal::Point(0, 1, 0)}},
    {{LS::internal::Point(1, 0, 0), LS::internal::Point(1, 1, 0), LS::internal::Point(0, 1, 0)}},
    {{LS::internal::Point(1, 0, 0), LS::internal::Point(2, 0, 0), LS::internal::Point(1, 1, 0)}},
    {{LS::internal::Point(5, 0, 0), LS::internal::Point(6, 0, 0), LS::internal::Point(5, 1, 0)}}};
  LS::internal::Mesh_samples samples;
  samples.points = {LS::internal::Point(0.2, 0.2, 0), LS::internal::Point(0.3, 0.2, 0),
                    LS::internal::Point(0.2, 0.3, 0), LS::internal::Point(0.8, 0.8, 0),
                    LS::internal::Point(0.9, 0.6, 0)};
  samples.faces = {0, 0, 0, 1, 1};
  const std::vector<std::size_t> sample_labels = {2, 1, 2, 3, 1};
  const std::vector<std::size_t> majority = LS::internal::majority_face_labels(4, samples.faces, sample_labels);
  CHECK(majority == std::vector<std::size_t>{2, 1, LS::no_region, LS::no_region});
  const std::vector<std::size_t> labels =
    LS::internal::face_labels_from_samples<CGAL::Sequential_tag>(triangles, samples, sample_labels);
  // Face 2's centroid (4/3, 1/3) is nearest to sample 4 (0.9, 0.6); face 3's too.
  CHECK(labels == std::vector<std::size_t>{2, 1, 1, 1});
}

TEST_CASE("With fewer samples than faces, segment_mesh() gives each face its samples' majority or its nearest "
          "sample's label",
          "[mesh][transfer]")
{
  const Soup soup = dumbbell();
  const Mesh mesh = to_mesh<Mesh>(soup);
  const std::size_t n = 1500, seed = 5;
  const Outcome o = segment(mesh, LP::combine(samples(n), LP::random_seed(seed)));
  check_labelling(o, soup.faces.size());

  // The same samples and the same segmentation of them, by hand.
  const auto triangles = LS::internal::mesh_triangles(mesh, get(CGAL::vertex_point, mesh));
  const LS::internal::Mesh_samples s = LS::internal::sample_triangles(triangles, n, seed);
  std::vector<std::size_t> indices(n), sample_labels(n);
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  LS::segment_point_set(indices, CGAL::make_property_map(sample_labels),
                        CGAL::parameters::point_map(CGAL::make_property_map(s.points)));
  std::vector<std::size_t> count(triangles.size(), 0);
  for(std::size_t f : s.faces)
    ++count[f];
  std::size_t without = 0;
  std::vector<std::size_t> expected(triangles.size());
  for(std::size_t f = 0; f < triangles.size(); ++f)
  {
    if(count[f] > 0)
    {
      std::vector<std::size_t> votes(LS::internal::number_of_ids(sample_labels), 0);
      for(std::size_t i = 0; i < n; ++i)
        if(s.faces[i] == f)
          ++votes[sample_labels[i]];
      expected[f] = std::size_t(std::max_element(votes.begin(), votes.end()) - votes.begin());
      continue;
    }
    ++without;
    const auto c = LS::internal::triangle_centroid(triangles[f]);
    std::size_t nearest = 0;
    for(std::size_t i = 1; i < n; ++i)
      if(CGAL::squared_distance(s.points[i], c) < CGAL::squared_distance(s.points[nearest], c))
        nearest = i;
    expected[f] = sample_labels[nearest];
  }
  CHECK(without > triangles.size() / 3);
  // The same partition: segment_mesh() numbers the segments by first appearance.
  std::vector<std::size_t> got(o.labels.begin(), o.labels.end());
  CHECK(LS::internal::relabel_by_first_appearance(expected, LS::internal::number_of_ids(expected)) == got);
}

#ifdef LCCH_TEST_HAS_PSB_SAMPLING
TEST_CASE("The samples are those of the benchmark runner's sample_uniform() for the same seed, bit for bit",
          "[mesh][sampling]")
{
  const Soup soup = snowman();
  psb::Mesh psb_mesh;
  for(const Point& p : soup.points)
    psb_mesh.vertices.push_back({p.x(), p.y(), p.z()});
  for(const auto& f : soup.faces)
    psb_mesh.faces.push_back({int(f[0]), int(f[1]), int(f[2])});
  const Mesh mesh = to_mesh<Mesh>(soup);
  for(const std::uint64_t seed : {std::uint64_t(1), psb::model_seed(1, 17)})
  {
    const psb::Samples expected = psb::sample_uniform(psb_mesh, 3000, seed);
    const LS::internal::Mesh_samples got =
      LS::internal::sample_triangles(LS::internal::mesh_triangles(mesh, get(CGAL::vertex_point, mesh)), 3000, seed);
    REQUIRE(got.points.size() == expected.size());
    bool same = true;
    for(std::size_t i = 0; i < expected.size(); ++i)
      same = same && got.faces[i] == std::size_t(expected.faces[i]) && got.points[i].x() == expected.points[i][0] &&
             got.points[i].y() == expected.points[i][1] && got.points[i].z() == expected.points[i][2];
    CHECK(same);
  }
}
#endif

TEST_CASE("Labels do not depend on the thread count; the same seed gives the same labels, another seed a valid "
          "labelling",
          "[mesh][determinism]")
{
  const Soup soup = dumbbell();
  const Mesh mesh = to_mesh<Mesh>(soup);
  const auto np = LP::combine(samples(4000), LP::random_seed(3));
  const Outcome sequential = segment<CGAL::Sequential_tag>(mesh, np);
  const Outcome parallel = segment<CGAL::Parallel_if_available_tag>(mesh, np);
  const Outcome again = segment<CGAL::Parallel_if_available_tag>(mesh, np);
  check_labelling(sequential, soup.faces.size());
  CHECK(sequential.labels == parallel.labels);
  CHECK(parallel.labels == again.labels);
  const Outcome other = segment(mesh, LP::combine(samples(4000), LP::random_seed(4)));
  check_labelling(other, soup.faces.size());
  // The seed is the sampling's: another seed, other samples.
  const auto triangles = LS::internal::mesh_triangles(mesh, get(CGAL::vertex_point, mesh));
  CHECK(LS::internal::sample_triangles(triangles, 100, 3).points == LS::internal::sample_triangles(triangles, 100, 3).points);
  CHECK(LS::internal::sample_triangles(triangles, 100, 3).points != LS::internal::sample_triangles(triangles, 100, 4).points);
  CHECK(LS::rand_index(other.labels, soup.parts) >= 0.95);
  // With the refinement too.
  LS::Mesh_refinement_options refine;
  refine.refine_borders = true;
  const auto refined = LP::combine(np, LP::mesh_refinement_options(refine));
  CHECK(segment<CGAL::Sequential_tag>(mesh, refined).labels == segment<CGAL::Parallel_if_available_tag>(mesh, refined).labels);
}

TEST_CASE("Zero-area faces, an open mesh, removed faces, two components and isolated vertices give valid labellings",
          "[mesh][robustness]")
{
  LS::Mesh_refinement_options refine;
  refine.refine_borders = true;
  SECTION("zero-area faces take a label; the refinement takes them too")
  {
    // Face 100 (a, b, c) becomes (a, m, c), (m, b, c) and the flat (a, b, m), m the midpoint of
    // ab; a needle (two vertices at one position) is added the same way on face 200's edge.
    Soup soup = dumbbell();
    std::size_t degenerate = 0;
    for(const std::size_t face : {std::size_t(100), std::size_t(200)})
    {
      const std::vector<std::size_t> t = soup.faces[face];
      const Point m = face == 100 ? CGAL::midpoint(soup.points[t[0]], soup.points[t[1]]) : soup.points[t[0]];
      soup.points.push_back(m);
      const std::size_t mi = soup.points.size() - 1;
      soup.faces[face] = {t[0], mi, t[2]};
      soup.faces.push_back({mi, t[1], t[2]});
      soup.faces.push_back({t[0], t[1], mi});
      soup.parts.push_back(soup.parts[face]);
      soup.parts.push_back(soup.parts[face]);
      degenerate += 1;
    }
    const Mesh mesh = to_mesh<Mesh>(soup);
    const auto triangles = LS::internal::mesh_triangles(mesh, get(CGAL::vertex_point, mesh));
    std::size_t zero = 0;
    for(const auto& t : triangles)
      zero += LS::internal::triangle_area(t) == 0. ? 1 : 0;
    CHECK(zero >= degenerate);
    check_labelling(segment(mesh, samples(4000)), soup.faces.size());
    const Outcome refined = segment(mesh, LP::combine(samples(4000), LP::mesh_refinement_options(refine)));
    check_labelling(refined, soup.faces.size());
    CHECK(LS::rand_index(refined.labels, soup.parts) >= 0.95);
  }
  SECTION("an open mesh: the dumbbell without its top cap")
  {
    Soup soup = dumbbell();
    soup.faces.resize(soup.faces.size() - 32 * 5);
    soup.parts.resize(soup.faces.size());
    const Mesh mesh = to_mesh<Mesh>(soup);
    REQUIRE(!CGAL::is_closed(mesh));
    check_labelling(segment(mesh, samples(4000)), soup.faces.size());
    check_labelling(segment(mesh, LP::combine(samples(4000), LP::mesh_refinement_options(refine))), soup.faces.size());
  }
  SECTION("a Surface_mesh with removed faces not yet collected")
  {
    Mesh mesh = to_mesh<Mesh>(dumbbell());
    std::vector<Mesh::Face_index> removed(faces(mesh).begin(), faces(mesh).begin() + 40);
    for(Mesh::Face_index f : removed)
      CGAL::Euler::remove_face(halfedge(f, mesh), mesh);
    REQUIRE(mesh.has_garbage());
    // (num_faces() of a Surface_mesh counts the removed faces too.)
    check_labelling(segment(mesh, samples(4000)), mesh.number_of_faces());
    check_labelling(segment(mesh, LP::combine(samples(4000), LP::mesh_refinement_options(refine))),
                    mesh.number_of_faces());
  }
  SECTION("two components: no segment spans both")
  {
    Soup soup = sphere(), other = sphere();
    const std::size_t offset = soup.points.size(), first = soup.faces.size();
    for(const Point& p : other.points)
      soup.points.push_back(p + K::Vector_3(5., 0., 0.));
    for(auto f : other.faces)
    {
      for(std::size_t& v : f)
        v += offset;
      soup.faces.push_back(f);
    }
    const Outcome o = segment(to_mesh<Mesh>(soup), samples(4000));
    check_labelling(o, soup.faces.size());
    CHECK(o.segments >= 2);
    const std::set<int> a(o.labels.begin(), o.labels.begin() + std::ptrdiff_t(first));
    const std::set<int> b(o.labels.begin() + std::ptrdiff_t(first), o.labels.end());
    std::vector<int> common;
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
    CHECK(common.empty());
  }
  SECTION("isolated vertices, even one that is not finite, are ignored")
  {
    const Soup soup = dumbbell();
    const Mesh mesh = to_mesh<Mesh>(soup);
    Mesh with_isolated = mesh;
    with_isolated.add_vertex(Point(100., 100., 100.));
    with_isolated.add_vertex(Point(std::numeric_limits<double>::quiet_NaN(), 0., 0.));
    const Outcome a = segment(mesh, samples(4000));
    const Outcome b = segment(with_isolated, samples(4000));
    check_labelling(b, soup.faces.size());
    CHECK(a.labels == b.labels);
  }
}

TEST_CASE("Bad input is an Invalid_input_error naming the problem, and the face map stays untouched",
          "[mesh][bad_input]")
{
  const auto fails_with = [](const Outcome& o, const std::string& words) {
    INFO(o.message);
    CHECK(o.error);
    CHECK(o.message.find(words) != std::string::npos);
    CHECK(o.untouched);
  };
  fails_with(segment(Mesh()), "the mesh has no face");
  {
    // A quad after 10 triangles.
    Soup soup = dumbbell();
    soup.faces.resize(10);
    const std::size_t a = soup.points.size();
    for(const Point& p : {Point(5, 0, 0), Point(6, 0, 0), Point(6, 1, 0), Point(5, 1, 0)})
      soup.points.push_back(p);
    soup.faces.push_back({a, a + 1, a + 2, a + 3});
    Mesh mesh;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(soup.points, soup.faces, mesh);
    const Outcome o = segment(mesh);
    fails_with(o, "face 10 has 4 vertices");
    fails_with(o, "triangulate_faces()");
  }
  {
    Mesh mesh = to_mesh<Mesh>(dumbbell());
    const Mesh::Vertex_index v(7);
    mesh.point(v) = Point(0., std::numeric_limits<double>::infinity(), 0.);
    fails_with(segment(mesh), "vertex 7 has a non-finite coordinate");
    mesh.point(v) = Point(0., std::numeric_limits<double>::quiet_NaN(), 0.);
    fails_with(segment(mesh), "vertex 7 has a non-finite coordinate");
    mesh.point(v) = Point(0., 1e120, 0.);
    fails_with(segment(mesh), "vertex 7 has a coordinate of magnitude above 1e100");
  }
  {
    // Finite coordinates whose areas overflow.
    Mesh mesh = to_mesh<Mesh>(sphere());
    for(Mesh::Vertex_index v : vertices(mesh))
      mesh.point(v) = CGAL::ORIGIN + 1e90 * (mesh.point(v) - CGAL::ORIGIN);
    fails_with(segment(mesh), "overflows double precision");
  }
  {
    // Every face flat: the sphere squashed onto a line.
    Mesh mesh = to_mesh<Mesh>(sphere());
    for(Mesh::Vertex_index v : vertices(mesh))
      mesh.point(v) = Point(mesh.point(v).z(), 0., 0.);
    fails_with(segment(mesh), "zero area");
  }
  const Mesh mesh = to_mesh<Mesh>(sphere());
  fails_with(segment(mesh, samples(10)), "number_of_samples must be at least");
  fails_with(segment(mesh, LP::random_seed(-1)), "random_seed must be non-negative");
  LS::Mesh_refinement_options bad;
  bad.smoothness = -1.;
  fails_with(segment(mesh, LP::mesh_refinement_options(bad)), "smoothness");
  bad = LS::Mesh_refinement_options();
  bad.concavity_angle = 0.;
  fails_with(segment(mesh, LP::mesh_refinement_options(bad)), "concavity_angle");
  fails_with(segment(mesh, LP::combine(samples(4000), LP::granularity(2.))), "granularity");
}

TEST_CASE("The callback receives the advancement; returning false stops and leaves the face map untouched",
          "[mesh][callback]")
{
  const Mesh mesh = to_mesh<Mesh>(sphere());
  std::vector<double> seen;
  const Outcome done = segment(mesh, LP::combine(samples(2000), CGAL::parameters::callback(std::function<bool(double)>(
                                                                  [&](double t) {
                                                                    seen.push_back(t);
                                                                    return true;
                                                                  }))));
  check_labelling(done, num_faces(mesh));
  REQUIRE(!seen.empty());
  CHECK(std::is_sorted(seen.begin(), seen.end()));
  CHECK(seen.back() == 1.);
  CHECK(std::count(seen.begin(), seen.end(), 1.) == 1);
  const Outcome stopped = segment(
    mesh, LP::combine(samples(2000), CGAL::parameters::callback(std::function<bool(double)>([](double) { return false; }))));
  CHECK(!stopped.error);
  CHECK(stopped.segments == 0);
  CHECK(stopped.untouched);
}

namespace {

// The dual graph of a mesh and the mean length of its edges.
struct Dual
{
  std::vector<LS::internal::Triangle> triangles;
  LS::internal::Dual_graph graph;
  double mean_edge = 0.;
};

Dual dual_of(const Mesh& mesh)
{
  Dual d;
  d.triangles = LS::internal::mesh_triangles(mesh, get(CGAL::vertex_point, mesh));
  d.graph = LS::internal::dual_graph(mesh, get(CGAL::vertex_point, mesh), LS::internal::Face_numbers<Mesh>(mesh),
                                     d.triangles);
  d.mean_edge = std::accumulate(d.graph.lengths.begin(), d.graph.lengths.end(), 0.) / double(d.graph.lengths.size());
  return d;
}

} // namespace

TEST_CASE("The dual graph has an edge per interior mesh edge; only the snowman's crease is concave", "[mesh][refine]")
{
  const Soup soup = snowman();
  const Mesh mesh = to_mesh<Mesh>(soup);
  const Dual d = dual_of(mesh);
  CHECK(d.graph.edges.size() == num_edges(mesh));
  for(std::size_t e = 0; e < d.graph.edges.size(); ++e)
  {
    const bool crease = soup.parts[d.graph.edges[e].first] != soup.parts[d.graph.edges[e].second];
    INFO("edge " << e);
    if(crease)
      CHECK(d.graph.concave_angles[e] > 50. * pi / 180.);
    else
      CHECK(d.graph.concave_angles[e] < 1e-6); // the quads of a ring are planar, up to rounding
  }
}

TEST_CASE("The refinement moves a border put one ring of faces off a concave crease back onto it, gives a stray "
          "face its surroundings' label, and leaves one part alone",
          "[mesh][refine]")
{
  const LS::Mesh_refinement_options options;
  SECTION("a border one ring off the crease")
  {
    const Soup soup = snowman();
    const Mesh mesh = to_mesh<Mesh>(soup);
    const Dual d = dual_of(mesh);
    const std::vector<std::size_t> truth(soup.parts.begin(), soup.parts.end());
    // The top ball's first ring of faces (those touching the bottom ball) goes to the bottom ball.
    std::vector<std::size_t> labels = truth;
    std::size_t moved = 0;
    for(const auto& e : d.graph.edges)
      for(const std::size_t f : {e.first, e.second})
        if(truth[e.first] != truth[e.second] && truth[f] == 1 && labels[f] == 1)
        {
          labels[f] = 0;
          ++moved;
        }
    REQUIRE(moved == 32);
    LS::internal::refine_face_borders(d.triangles, d.graph, d.mean_edge, options, labels);
    CHECK(labels == truth);
    // The crease holds the border: starting there, it stays.
    labels = truth;
    LS::internal::refine_face_borders(d.triangles, d.graph, d.mean_edge, options, labels);
    CHECK(labels == truth);
    // Without smoothness the data term keeps every face's label.
    LS::Mesh_refinement_options none;
    none.smoothness = 0.;
    labels = truth;
    labels[0] = 1;
    const std::vector<std::size_t> start = labels;
    LS::internal::refine_face_borders(d.triangles, d.graph, d.mean_edge, none, labels);
    CHECK(labels == start);
  }
  SECTION("a stray face on a smooth surface, and one part")
  {
    const Mesh mesh = to_mesh<Mesh>(sphere());
    const Dual d = dual_of(mesh);
    std::vector<std::size_t> labels(d.triangles.size(), 0);
    labels[500] = 1;
    LS::internal::refine_face_borders(d.triangles, d.graph, d.mean_edge, options, labels);
    CHECK(labels == std::vector<std::size_t>(d.triangles.size(), 0));
    LS::internal::refine_face_borders(d.triangles, d.graph, d.mean_edge, options, labels);
    CHECK(labels == std::vector<std::size_t>(d.triangles.size(), 0));
    LS::Mesh_refinement_options refine;
    refine.refine_borders = true;
    const Outcome o = segment(mesh, LP::combine(samples(3000), LP::mesh_refinement_options(refine)));
    check_labelling(o, d.triangles.size());
    CHECK(o.segments == 1);
  }
}

TEST_CASE("segment_mesh() with the refinement: never more segments than without, every face labelled, parts found",
          "[mesh][refine]")
{
  LS::Mesh_refinement_options refine;
  refine.refine_borders = true;
  for(const Soup& soup : {dumbbell(), snowman()})
  {
    const Mesh mesh = to_mesh<Mesh>(soup);
    const Outcome plain = segment(mesh, samples(4000));
    const Outcome refined = segment(mesh, LP::combine(samples(4000), LP::mesh_refinement_options(refine)));
    check_labelling(refined, soup.faces.size());
    CHECK(refined.segments <= plain.segments);
    CHECK(LS::rand_index(refined.labels, soup.parts) >= LS::rand_index(plain.labels, soup.parts) - 0.01);
    CHECK(LS::rand_index(refined.labels, soup.parts) >= 0.97);
  }
}

TEST_CASE("data/dumbbell.off is the dumbbell of these tests; the example segment_surface_mesh finds its three parts",
          "[mesh][example]")
{
  const std::string file = std::string(LCCH_SOURCE_DIR) + "/data/dumbbell.off";
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > faces;
  REQUIRE(CGAL::IO::read_polygon_soup(file, points, faces));
  const Soup soup = dumbbell();
  REQUIRE(points.size() == soup.points.size());
  CHECK(faces == soup.faces);
  double largest = 0.;
  for(std::size_t i = 0; i < points.size(); ++i)
    largest = (std::max)(largest, std::sqrt(CGAL::squared_distance(points[i], soup.points[i])));
  CHECK(largest < 1e-15); // written with 17 digits by data/make_dumbbell.py, the same formulas
#ifdef LCCH_SEGMENT_SURFACE_MESH_EXECUTABLE
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "lcch_test_mesh_example";
  std::filesystem::create_directories(dir);
  const std::filesystem::path output = dir / "dumbbell_segments.off", log = dir / "stdout.txt";
  std::filesystem::remove(output);
  const std::string command = std::string("'") + LCCH_SEGMENT_SURFACE_MESH_EXECUTABLE + "' '" + file + "' '" +
                              output.string() + "' > '" + log.string() + "'";
  const int raw = std::system(command.c_str());
  REQUIRE(WIFEXITED(raw));
  CHECK(WEXITSTATUS(raw) == 0);
  std::ifstream printed(log);
  const std::string out((std::istreambuf_iterator<char>(printed)), std::istreambuf_iterator<char>());
  INFO(out);
  CHECK(out.find("Number of segments: 3\n") != std::string::npos);
  Mesh mesh;
  std::ifstream in(output);
  REQUIRE(CGAL::IO::read_OFF(in, mesh));
  CHECK(mesh.number_of_faces() == soup.faces.size());
  const auto colour = mesh.property_map<Mesh::Face_index, CGAL::IO::Color>("f:color");
  REQUIRE(colour.second);
  // The colours are the segments: three, and they are the dumbbell's parts.
  std::vector<CGAL::IO::Color> seen;
  std::vector<int> labels;
  for(Mesh::Face_index f : mesh.faces())
  {
    const auto it = std::find(seen.begin(), seen.end(), colour.first[f]);
    labels.push_back(int(it - seen.begin()));
    if(it == seen.end())
      seen.push_back(colour.first[f]);
  }
  CHECK(seen.size() == 3);
  CHECK(LS::rand_index(labels, soup.parts) >= 0.9);
#ifdef LCCH_RENDER_EXECUTABLE
  // lcch_render draws segmented meshes: the OFF by its face colours, a PLY by its face labels.
  Mesh labelled;
  {
    std::ifstream again(output);
    REQUIRE(CGAL::IO::read_OFF(again, labelled));
  }
  auto label = labelled.add_property_map<Mesh::Face_index, int>("f:label", 0).first;
  std::size_t f = 0;
  for(Mesh::Face_index face : labelled.faces())
    label[face] = labels[f++];
  auto colours = labelled.property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").first;
  labelled.remove_property_map(colours);
  const std::filesystem::path ply = dir / "dumbbell_segments.ply";
  {
    std::ofstream out_ply(ply, std::ios::binary);
    REQUIRE(CGAL::IO::write_PLY(out_ply, labelled));
  }
  const auto render = [&](const std::filesystem::path& in, const std::string& extra) {
    const std::filesystem::path png = dir / (in.filename().string() + ".png");
    std::filesystem::remove(png);
    const std::string call = std::string("'") + LCCH_RENDER_EXECUTABLE + "' '" + in.string() + "' -o '" + png.string() +
                             "' " + extra + " > '" + log.string() + "' 2>&1";
    const int status = std::system(call.c_str());
    std::ifstream said(log);
    const std::string text((std::istreambuf_iterator<char>(said)), std::istreambuf_iterator<char>());
    return std::make_tuple(WIFEXITED(status) ? WEXITSTATUS(status) : -1, text, std::filesystem::exists(png));
  };
  for(const std::filesystem::path& in : {output, ply})
  {
    const auto [status, text, drawn] = render(in, "--views 2 --size 64");
    INFO(text);
    CHECK(status == 0);
    CHECK(drawn);
    CHECK(text.find("3008 faces, 3 labels") != std::string::npos);
  }
  const auto [status, text, drawn] = render(ply, "--label-property segment");
  CHECK(status == 1);
  CHECK(!drawn);
  CHECK(text.find("no numeric face property 'segment'") != std::string::npos);
#endif
  std::filesystem::remove_all(dir);
#endif
}
