// Tests of the Princeton Segmentation Benchmark scoring (benchmark/psb/).
//
// Hand-made meshes with scores worked out by hand, edge cases, I/O, reports, and the human-vs-human
// table of the data README (skipped when the data folder is absent).
#include <catch2/catch.hpp>

#include "psb/dataset.h"
#include "psb/evaluate.h"
#include "psb/folds.h"
#include "psb/mesh.h"
#include "psb/metrics.h"
#include "psb/oracle_merge.h"
#include "psb/report.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#ifndef LCCH_PSB_DATA_DIR
#define LCCH_PSB_DATA_DIR ""
#endif

using Catch::Detail::Approx;

namespace {

// Unit square in the z=0 plane split along its diagonal (0,2):
//   f0 = (0,1,2), f1 = (0,2,3), both of area 1/2.
psb::Mesh two_triangles() {
  psb::Mesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.faces = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// Unit cube [0,1]^3, vertex index x + 2y + 4z, each of the 6 sides split into 2 triangles:
// 12 faces of area 1/2, total area 6. `side[f]` is the side of face f:
// 0 -x, 1 +x, 2 -y, 3 +y, 4 -z (bottom), 5 +z (top).
struct Cube {
  psb::Mesh mesh;
  std::vector<int> side;
};

Cube cube() {
  Cube c;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) c.mesh.vertices.push_back({double(x), double(y), double(z)});
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (int s = 0; s < 6; ++s) {
    const int* q = quads[s];
    c.mesh.faces.push_back({q[0], q[1], q[2]});
    c.mesh.faces.push_back({q[0], q[2], q[3]});
    c.side.push_back(s);
    c.side.push_back(s);
  }
  return c;
}

// Labels from a side -> segment map.
std::vector<int> by_side(const Cube& c, const std::vector<int>& segment_of_side) {
  std::vector<int> l;
  for (int s : c.side) l.push_back(segment_of_side[s]);
  return l;
}

// Every triangle of the cube has its centroid at distance sqrt(1/36 + 1/36 + 1/4) = sqrt(11)/6
// from the cube's centre (in-plane offset (1/6, 1/6), normal offset 1/2), so the average radius is
// sqrt(11)/6.
const double cube_radius = std::sqrt(11.0) / 6.0;

void check_same(const psb::Scores& a, const psb::Scores& b) {
  REQUIRE(a.cd.has_value() == b.cd.has_value());
  if (a.cd) CHECK(*a.cd == Approx(*b.cd));
  CHECK(a.rm == Approx(b.rm));
  CHECK(a.rf == Approx(b.rf));
  CHECK(a.hd == Approx(b.hd));
  CHECK(a.gce == Approx(b.gce));
  CHECK(a.lce == Approx(b.lce));
  CHECK(a.ri == Approx(b.ri));
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("lcch_psb_test_" + name)).string();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

}  // namespace

TEST_CASE("psb: context of the two-triangle square", "[psb]") {
  const psb::MeshContext ctx(two_triangles());
  CHECK(ctx.num_faces == 2);
  CHECK(ctx.total_area == Approx(1.0));
  // Face centroids (2/3,1/3,0) and (1/3,2/3,0); area-weighted centroid (1/2,1/2,0);
  // both at distance sqrt(2)/6.
  CHECK(ctx.centroid[0] == Approx(0.5));
  CHECK(ctx.centroid[1] == Approx(0.5));
  CHECK(ctx.average_radius == Approx(std::sqrt(2.0) / 6.0));
  // One interior edge (0,2); 5 edges in the vertex graph.
  REQUIRE(ctx.face_pairs.size() == 1);
  CHECK(ctx.face_pairs[0].v0 == 0);
  CHECK(ctx.face_pairs[0].v1 == 2);
  CHECK(ctx.adjacency.size() == 10);
}

TEST_CASE("psb: two triangles, each its own segment vs one segment", "[psb]") {
  const psb::MeshContext ctx(two_triangles());
  const psb::Segmentation each = psb::prepare(ctx, {0, 1});
  const psb::Segmentation one = psb::prepare(ctx, {0, 0});
  CHECK(each.cut_vertices == std::vector<int>{0, 2});  // the diagonal's vertices
  CHECK_FALSE(one.has_cut());

  const psb::Scores s = psb::compare(ctx, each, one);
  CHECK_FALSE(s.cd.has_value());  // no cut on one side: no value
  // The single face pair is split by `each` and not by `one`: 1 - RI = 1/1.
  CHECK(s.ri == Approx(1.0));
  // Overlaps: (0,0) = 1/2, (1,0) = 1/2. Reference `one`: best overlap 1/2 -> Rm = (1 - 1/2)/1.
  // Evaluated `each`: best overlaps 1/2 + 1/2 -> Rf = 0. HD = 1/4.
  CHECK(s.rm == Approx(0.5));
  CHECK(s.rf == Approx(0.0).margin(1e-15));
  CHECK(s.hd == Approx(0.25));
  // Both sides trivial (one segment / one segment per face): GCE = LCE = 0.
  CHECK(s.gce == 0.0);
  CHECK(s.lce == 0.0);

  const psb::Scores self = psb::compare(ctx, each, each);
  REQUIRE(self.cd.has_value());
  CHECK(*self.cd == 0.0);
  CHECK(self.ri == 0.0);
  CHECK(self.hd == Approx(0.0).margin(1e-15));
}

TEST_CASE("psb: cube, top vs bottom", "[psb]") {
  const Cube c = cube();
  const psb::MeshContext ctx(c.mesh);
  CHECK(ctx.num_faces == 12);
  CHECK(ctx.total_area == Approx(6.0));
  CHECK(ctx.average_radius == Approx(cube_radius));
  CHECK(ctx.face_pairs.size() == 18);  // closed: every one of the 18 edges has two faces

  // top: the +z side (2 faces, area 1) vs the rest (10 faces, area 5); bottom: the same with -z.
  const psb::Segmentation top = psb::prepare(ctx, by_side(c, {1, 1, 1, 1, 1, 0}));
  const psb::Segmentation bottom = psb::prepare(ctx, by_side(c, {1, 1, 1, 1, 0, 1}));
  CHECK(top.cut_vertices == std::vector<int>{4, 5, 6, 7});     // the z = 1 square
  CHECK(bottom.cut_vertices == std::vector<int>{0, 1, 2, 3});  // the z = 0 square

  const psb::Scores s = psb::compare(ctx, top, bottom);
  // CD: each of the 8 cut vertices is one vertical edge (length 1) from the other side's cut:
  // (4*1 + 4*1) / 8 / radius = 6/sqrt(11).
  REQUIRE(s.cd.has_value());
  CHECK(*s.cd == Approx(6.0 / std::sqrt(11.0)));
  // Rand: C(12,2) = 66 pairs. Same-segment pairs: top C(2,2)+C(10,2) = 46, bottom 46.
  // Cells: (top-side, rest) 2 faces, (rest, bottom-side) 2, (rest, rest) 8 -> 1 + 1 + 28 = 30.
  // Disagreements 46 + 46 - 2*30 = 32: 1 - RI = 32/66 = 16/33.
  CHECK(s.ri == Approx(16.0 / 33.0));
  // Overlap areas: (top-side, rest) 1, (rest, bottom-side) 1, (rest, rest) 4.
  // Reference segments' best overlaps: bottom-side 1, rest 4 -> Rm = (6 - 5)/6; Rf the same.
  CHECK(s.rm == Approx(1.0 / 6.0));
  CHECK(s.rf == Approx(1.0 / 6.0));
  CHECK(s.hd == Approx(1.0 / 6.0));
  // E with areas: cell (top-side, rest), 2 faces: E12 = 1 - 1/1 = 0, E21 = 1 - 1/5 = 4/5;
  // cell (rest, bottom-side), 2 faces: E12 = 4/5, E21 = 0; cell (rest, rest), 8 faces:
  // E12 = E21 = 1 - 4/5 = 1/5. Sums 2*4/5 + 8/5 = 16/5 both ways: GCE = (16/5)/12 = 4/15;
  // LCE = (8 * 1/5)/12 = 2/15.
  CHECK(s.gce == Approx(4.0 / 15.0));
  CHECK(s.lce == Approx(2.0 / 15.0));
  // Face-count variant: cell (top,rest): E12 = 0, E21 = 1 - 2/10; (rest,bottom): E12 = 4/5, E21 = 0;
  // (rest,rest): 1 - 8/10 both: the same numbers here since all faces have equal areas.
  const psb::ConsistencyError ce_count = psb::consistency_error(ctx, top, bottom, false);
  CHECK(ce_count.gce == Approx(4.0 / 15.0));
  CHECK(ce_count.lce == Approx(2.0 / 15.0));
  // The one-shot convenience overload gives the same scores.
  check_same(psb::compare(c.mesh, by_side(c, {1, 1, 1, 1, 1, 0}), by_side(c, {1, 1, 1, 1, 0, 1})), s);
}

TEST_CASE("psb: CD split by the distance of each cut vertex to the other cut", "[psb]") {
  const Cube c = cube();
  const psb::MeshContext ctx(c.mesh);
  // a: the top, the -x side and the rest; b: the top and the rest. a's cut vertices are the z = 1
  // square (4, 5, 6, 7), on b's cut, and the -x side's 0 and 2, one vertical edge below it; b's
  // are 4, 5, 6, 7, on a's. CD = (0 + 1 + 1) / (6 + 4) / radius.
  const psb::Segmentation a = psb::prepare(ctx, by_side(c, {2, 1, 1, 1, 1, 0}));
  const psb::Segmentation b = psb::prepare(ctx, by_side(c, {1, 1, 1, 1, 1, 0}));
  REQUIRE(psb::cut_discrepancy(ctx, a, b).has_value());
  CHECK(*psb::cut_discrepancy(ctx, a, b) == Approx(0.2 / cube_radius));

  const auto parts = psb::cut_discrepancy_parts(ctx, a, b, {0.5, 2.0});
  REQUIRE(parts.has_value());
  REQUIRE(parts->from_a.size() == 3);
  // On the other cut: the four vertices of each side, at no cost.
  CHECK(parts->share_a[0] == Approx(0.4));
  CHECK(parts->share_b[0] == Approx(0.4));
  CHECK(parts->from_a[0] == 0.0);
  // One edge away: a's two extra vertices carry the whole CD.
  CHECK(parts->share_a[1] == Approx(0.2));
  CHECK(parts->from_a[1] == Approx(0.2 / cube_radius));
  CHECK(parts->share_b[1] == 0.0);
  CHECK(parts->from_a[2] == 0.0);
  CHECK(parts->share_a[2] + parts->share_b[2] == 0.0);

  // With the bins swapped the same terms land in the other side's vectors.
  const auto swapped = psb::cut_discrepancy_parts(ctx, b, a, {0.5, 2.0});
  REQUIRE(swapped.has_value());
  CHECK(swapped->from_b[1] == Approx(parts->from_a[1]));
  CHECK(swapped->share_a[0] == Approx(parts->share_b[0]));

  // A single bin holds everything; no cut on one side gives no value, like CD.
  const auto one = psb::cut_discrepancy_parts(ctx, a, b, {});
  REQUIRE(one.has_value());
  CHECK(one->from_a[0] + one->from_b[0] == Approx(*psb::cut_discrepancy(ctx, a, b)));
  const psb::Segmentation whole = psb::prepare(ctx, std::vector<int>(12, 0));
  CHECK_FALSE(psb::cut_discrepancy_parts(ctx, a, whole, {1.0}).has_value());
  CHECK_THROWS_AS(psb::cut_discrepancy_parts(ctx, a, b, {2.0, 0.5}), std::invalid_argument);
}

TEST_CASE("psb: cube, two vs three segments (a refinement)", "[psb]") {
  const Cube c = cube();
  const psb::MeshContext ctx(c.mesh);
  const psb::Segmentation top = psb::prepare(ctx, by_side(c, {1, 1, 1, 1, 1, 0}));
  // three: top side, bottom side, the 4 lateral sides; it refines `top`.
  const psb::Segmentation three = psb::prepare(ctx, by_side(c, {2, 2, 2, 2, 1, 0}));
  CHECK(three.num_segments == 3);
  CHECK(three.cut_vertices.size() == 8);

  const psb::Scores s = psb::compare(ctx, top, three);
  // CD: top's 4 cut vertices are cut vertices of `three` (distance 0); of three's 8, the top 4
  // are at 0 and the bottom 4 at 1 from top's cut: 4 / 12 / radius = 2/sqrt(11).
  REQUIRE(s.cd.has_value());
  CHECK(*s.cd == Approx(2.0 / std::sqrt(11.0)));
  // Rand: same-segment pairs 46 (top) and 1 + 1 + 28 = 30 (three); cells are three's segments
  // (30). Disagreements 46 + 30 - 60 = 16: 1 - RI = 16/66 = 8/33.
  CHECK(s.ri == Approx(8.0 / 33.0));
  // Reference `three`: best overlaps 1 + 1 + 4 = 6 -> Rm = 0. Evaluated `top`: best overlaps
  // 1 (top side) + 4 (rest vs lateral) = 5 -> Rf = 1/6. HD = 1/12.
  CHECK(s.rm == Approx(0.0).margin(1e-15));
  CHECK(s.rf == Approx(1.0 / 6.0));
  CHECK(s.hd == Approx(1.0 / 12.0));
  // A refinement has zero consistency error: each segment of `three` lies inside one of `top`.
  CHECK(s.gce == Approx(0.0).margin(1e-15));
  CHECK(s.lce == Approx(0.0).margin(1e-15));
}

TEST_CASE("psb: cube, one segment and one segment per face", "[psb]") {
  const Cube c = cube();
  const psb::MeshContext ctx(c.mesh);
  const psb::Segmentation top = psb::prepare(ctx, by_side(c, {1, 1, 1, 1, 1, 0}));
  const psb::Segmentation one = psb::prepare(ctx, std::vector<int>(12, 7));  // any id: relabelled to 0
  std::vector<int> ids(12);
  for (int f = 0; f < 12; ++f) ids[f] = 3 * f;  // non-contiguous ids on purpose
  const psb::Segmentation each = psb::prepare(ctx, ids);
  CHECK(one.num_segments == 1);
  CHECK(one.labels == std::vector<int>(12, 0));
  CHECK(each.num_segments == 12);
  CHECK(each.cut_vertices.size() == 8);

  // One segment vs top.
  {
    const psb::Scores s = psb::compare(ctx, one, top);
    CHECK_FALSE(s.cd.has_value());
    // 66 + 46 - 2*46 = 20 disagreements: 1 - RI = 20/66 = 10/33.
    CHECK(s.ri == Approx(10.0 / 33.0));
    // Reference `top`: best overlaps 1 + 5 -> Rm = 0; evaluated `one`: best 5 -> Rf = 1/6.
    CHECK(s.rm == Approx(0.0).margin(1e-15));
    CHECK(s.rf == Approx(1.0 / 6.0));
    CHECK(s.hd == Approx(1.0 / 12.0));
    CHECK(s.gce == 0.0);  // one side has one segment
    CHECK(s.lce == 0.0);
  }
  // One segment per face vs top.
  {
    const psb::Scores s = psb::compare(ctx, each, top);
    // `each` cuts every edge: all 8 vertices; to top's cut (z = 1) the top 4 are at 0, the bottom
    // 4 at 1; top's 4 are at 0 from each's cut: 4 / 12 / radius = 2/sqrt(11).
    REQUIRE(s.cd.has_value());
    CHECK(*s.cd == Approx(2.0 / std::sqrt(11.0)));
    // 0 + 46 - 0 = 46 disagreements: 46/66 = 23/33.
    CHECK(s.ri == Approx(23.0 / 33.0));
    // Reference `top`: best overlaps 1/2 + 1/2 -> Rm = 5/6; evaluated `each`: 12 * 1/2 -> Rf = 0.
    CHECK(s.rm == Approx(5.0 / 6.0));
    CHECK(s.rf == Approx(0.0).margin(1e-15));
    CHECK(s.hd == Approx(5.0 / 12.0));
    CHECK(s.gce == 0.0);  // one side has a segment per face
    CHECK(s.lce == 0.0);
  }
}

TEST_CASE("psb: identical segmentations score 0, symmetric metrics are symmetric", "[psb]") {
  const Cube c = cube();
  const psb::MeshContext ctx(c.mesh);
  std::mt19937 rng(12345);
  std::vector<psb::Segmentation> segs;
  segs.push_back(psb::prepare(ctx, by_side(c, {1, 1, 1, 1, 1, 0})));
  segs.push_back(psb::prepare(ctx, by_side(c, {2, 2, 2, 2, 1, 0})));
  segs.push_back(psb::prepare(ctx, by_side(c, {0, 1, 2, 3, 4, 5})));
  segs.push_back(psb::prepare(ctx, by_side(c, {0, 0, 1, 1, 2, 2})));
  for (int r = 0; r < 6; ++r) {
    std::vector<int> l(12);
    std::uniform_int_distribution<int> d(0, 2 + r);
    for (int& x : l) x = d(rng);
    segs.push_back(psb::prepare(ctx, l));
  }
  for (const auto& a : segs) {
    const psb::Scores s = psb::compare(ctx, a, a);
    if (a.has_cut()) {
      REQUIRE(s.cd.has_value());
      CHECK(*s.cd == 0.0);
    }
    CHECK(s.rm == Approx(0.0).margin(1e-12));
    CHECK(s.rf == Approx(0.0).margin(1e-12));
    CHECK(s.hd == Approx(0.0).margin(1e-12));
    CHECK(s.gce == Approx(0.0).margin(1e-12));
    CHECK(s.lce == Approx(0.0).margin(1e-12));
    CHECK(s.ri == 0.0);
    for (const auto& b : segs) {
      const psb::Scores ab = psb::compare(ctx, a, b);
      const psb::Scores ba = psb::compare(ctx, b, a);
      REQUIRE(ab.cd.has_value() == ba.cd.has_value());
      if (ab.cd) CHECK(*ab.cd == Approx(*ba.cd));
      // CD's parts by distance add up to it.
      const auto parts = psb::cut_discrepancy_parts(ctx, a, b, {0.5, 1.0, 1.5});
      REQUIRE(parts.has_value() == ab.cd.has_value());
      if (parts) {
        double cd = 0, share = 0;
        for (std::size_t k = 0; k < 4; ++k) {
          cd += parts->from_a[k] + parts->from_b[k];
          share += parts->share_a[k] + parts->share_b[k];
        }
        CHECK(cd == Approx(*ab.cd));
        CHECK(share == Approx(1.0));
      }
      CHECK(ab.hd == Approx(ba.hd));
      CHECK(ab.rm == Approx(ba.rf));  // the directional ones swap
      CHECK(ab.rf == Approx(ba.rm));
      CHECK(ab.gce == Approx(ba.gce));
      CHECK(ab.lce == Approx(ba.lce));
      CHECK(ab.ri == Approx(ba.ri));
      // Ranges, and LCE <= GCE.
      CHECK(ab.ri >= 0.0);
      CHECK(ab.ri <= 1.0);
      CHECK(ab.lce <= ab.gce + 1e-12);
      CHECK(ab.hd <= 1.0);
    }
  }
}

TEST_CASE("psb: the sparse contingency path (K1*K2 >> F) agrees with the formulas", "[psb]") {
  // n x n grid of squares, 2 triangles each: F = 2 n^2 = 7200; one segment per face gives
  // K1*K2 = 7200^2, far above the dense limit.
  const int n = 60;
  psb::Mesh m;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) m.vertices.push_back({double(x), double(y), 0.0});
  const auto v = [n](int x, int y) { return y * (n + 1) + x; };
  std::vector<int> half;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      m.faces.push_back({v(x, y), v(x + 1, y), v(x + 1, y + 1)});
      m.faces.push_back({v(x, y), v(x + 1, y + 1), v(x, y + 1)});
      half.push_back(x < n / 2 ? 0 : 1);
      half.push_back(x < n / 2 ? 0 : 1);
    }
  const psb::MeshContext ctx(m);
  const std::size_t F = ctx.num_faces;
  std::vector<int> ids(F);
  for (std::size_t f = 0; f < F; ++f) ids[f] = static_cast<int>(F - 1 - f);
  const psb::Segmentation each = psb::prepare(ctx, ids);
  const psb::Segmentation halves = psb::prepare(ctx, half);
  const psb::Contingency t = psb::contingency(ctx, each, each);
  CHECK(t.cells.size() == F);
  const psb::Scores self = psb::compare(ctx, each, each);
  CHECK(self.ri == 0.0);
  CHECK(self.hd == Approx(0.0).margin(1e-12));
  const psb::Scores s = psb::compare(ctx, each, halves);
  // Disagreements: the pairs inside each half, 2*C(F/2, 2), over C(F, 2).
  const double Fd = static_cast<double>(F), h = Fd / 2.0;
  CHECK(s.ri == Approx(2.0 * h * (h - 1) / (Fd * (Fd - 1.0))));
  // Reference halves: best overlaps 1/2 + 1/2 of area 3600 -> Rm = (3600 - 1)/3600; Rf = 0.
  CHECK(s.rm == Approx((3600.0 - 1.0) / 3600.0));
  CHECK(s.rf == Approx(0.0).margin(1e-12));
  CHECK(s.gce == 0.0);
  // CD: halves' cut is the column x = 30 (61 vertices), all of them also cut vertices of `each`
  // (distance 0). `each` cuts every interior edge, so its cut vertices are all vertices but the
  // corners (n,0) and (0,n), which lie on boundary edges only (the diagonals run (x,y)-(x+1,y+1)).
  // Along grid edges a vertex is |x - 30| from the column (each edge, of length 1 or sqrt 2,
  // changes x by at most 1).
  double sum = 0;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) sum += std::abs(x - n / 2);
  sum -= 2 * (n / 2);  // the two corners, each at distance 30
  const double count = ((n + 1.0) * (n + 1.0) - 2.0) + (n + 1.0);
  REQUIRE(s.cd.has_value());
  CHECK(*s.cd == Approx(sum / count / ctx.average_radius));
}

// A random labelling of the cube's 12 faces (ids from `pick`) and three random human
// segmentations of it (ids from `pick` modulo 3), drawn in that order from `rng`.
void random_case(const psb::MeshContext& ctx, std::mt19937& rng, std::uniform_int_distribution<int>& pick,
                 std::vector<int>& labels, std::vector<psb::Segmentation>& humans) {
  labels.assign(12, 0);
  for (int& l : labels) l = pick(rng);
  humans.clear();
  for (int h = 0; h < 3; ++h) {
    std::vector<int> hl(12);
    for (int& l : hl) l = pick(rng) % 3;
    humans.push_back(psb::prepare(ctx, hl));
  }
}

TEST_CASE("psb: oracle merge of a refinement gives the human segmentation back", "[psb][oracle]") {
  const Cube c = cube();
  const psb::MeshContext ctx(c.mesh);
  const std::vector<int> sides = by_side(c, {0, 1, 2, 3, 4, 5});
  const std::vector<psb::Segmentation> human = {psb::prepare(ctx, sides)};
  std::vector<int> per_face(12);
  for (int f = 0; f < 12; ++f) per_face[std::size_t(f)] = 11 - f;  // ids in any order
  const psb::Oracle_merge_result r = psb::oracle_merge(ctx, per_face, human);
  CHECK(r.segments_before == 12);
  CHECK(r.segments_after == 6);
  CHECK(r.error_before == Approx(6.0 / 66.0));  // the 6 face pairs of a side, of 66
  CHECK(r.error_after == 0.0);
  // The same partition as the human one (ids may differ).
  for (int f = 0; f < 12; ++f)
    for (int g = 0; g < 12; ++g)
      CHECK((r.labels[std::size_t(f)] == r.labels[std::size_t(g)]) == (c.side[std::size_t(f)] == c.side[std::size_t(g)]));
  // Already the human one: nothing to merge.
  const psb::Oracle_merge_result same = psb::oracle_merge(ctx, sides, human);
  CHECK(same.segments_after == 6);
  CHECK(same.error_after == 0.0);
  CHECK_THROWS_AS(psb::oracle_merge(ctx, sides, {}), std::invalid_argument);
  CHECK_THROWS_AS(psb::oracle_merge(ctx, std::vector<int>(11, 0), human), std::invalid_argument);
}

TEST_CASE("psb: oracle merge joins adjacent segments only, coarsens, and never raises 1-RI", "[psb][oracle]") {
  const Cube c = cube();
  const psb::MeshContext ctx(c.mesh);
  // A human segment made of two opposite sides (top and bottom, which share no edge) and the ring
  // of the four others: merging the six sides can join the ring, but never top with bottom.
  const std::vector<psb::Segmentation> caps = {psb::prepare(ctx, by_side(c, {1, 1, 1, 1, 0, 0}))};
  const psb::Oracle_merge_result r = psb::oracle_merge(ctx, by_side(c, {0, 1, 2, 3, 4, 5}), caps);
  CHECK(r.segments_after == 3);
  CHECK(r.labels[8] != r.labels[10]);  // faces 8, 9 bottom, 10, 11 top
  CHECK(r.labels[0] == r.labels[2]);
  CHECK(r.labels[0] == r.labels[6]);
  CHECK(r.error_after < r.error_before);
  CHECK(r.error_after > 0.0);

  // Random segmentations against several random humans: the result is a coarsening of the input,
  // its error is the mean of rand_index_error() over the humans, and it is not above the input's.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, 4);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<int> labels;
    std::vector<psb::Segmentation> humans;
    random_case(ctx, rng, pick, labels, humans);
    const psb::Oracle_merge_result m = psb::oracle_merge(ctx, labels, humans);
    CHECK(m.error_after <= m.error_before + 1e-12);
    CHECK(m.segments_after <= m.segments_before);
    for (int f = 0; f < 12; ++f)
      for (int g = 0; g < 12; ++g)
        if (labels[std::size_t(f)] == labels[std::size_t(g)]) CHECK(m.labels[std::size_t(f)] == m.labels[std::size_t(g)]);
    double mean = 0;
    const psb::Segmentation merged = psb::prepare(ctx, m.labels);
    for (const auto& h : humans) mean += psb::rand_index_error(ctx, merged, h) / 3.0;
    CHECK(m.error_after == Approx(mean));
    // Deterministic.
    CHECK(psb::oracle_merge(ctx, labels, humans).labels == m.labels);
  }
}

// The weighted objective, computed independently of oracle_merge() with metrics.h.
double weighted_objective(const psb::MeshContext& ctx, const std::vector<int>& labels,
                          const std::vector<psb::Segmentation>& humans, const psb::Oracle_merge_weights& w) {
  const psb::Segmentation s = psb::prepare(ctx, labels);
  double sum = 0;
  for (const auto& h : humans) {
    const psb::Scores r = psb::compare(ctx, s, h);
    sum += r.ri + w.gce * r.gce + w.lce * r.lce;
  }
  return sum / static_cast<double>(humans.size());
}

// The weighted greedy merging done the slow way, every candidate union scored with metrics.h:
// the labels it ends with (ids of the input's compacted segments, a union keeping the smaller),
// or nothing when two candidates of some step score within 1e-9 (a tie that rounding may break
// either way).
std::optional<std::vector<int>> reference_greedy(const psb::MeshContext& ctx, const std::vector<int>& input,
                                                 const std::vector<psb::Segmentation>& humans,
                                                 const psb::Oracle_merge_weights& w) {
  std::vector<int> labels = psb::prepare(ctx, input, false).labels;
  double current = weighted_objective(ctx, labels, humans, w);
  for (;;) {
    std::set<std::pair<int, int>> pairs;
    for (const auto& p : ctx.face_pairs) {
      const int a = labels[std::size_t(p.f0)], b = labels[std::size_t(p.f1)];
      if (a != b) pairs.insert({std::min(a, b), std::max(a, b)});
    }
    std::vector<double> scores;
    double best = current;
    std::pair<int, int> choice{-1, -1};
    for (const auto& [a, b] : pairs) {
      std::vector<int> joined = labels;
      for (int& l : joined)
        if (l == b) l = a;
      const double o = weighted_objective(ctx, joined, humans, w);
      scores.push_back(o);
      if (o < best) {
        best = o;
        choice = {a, b};
      }
    }
    for (double o : scores)
      if (std::abs(o - best) < 1e-9 && o != best) return std::nullopt;
    if (choice.first < 0) {
      for (double o : scores)
        if (std::abs(o - current) < 1e-9) return std::nullopt;
      return labels;
    }
    if (std::count(scores.begin(), scores.end(), best) > 1) return std::nullopt;
    for (int& l : labels)
      if (l == choice.second) l = choice.first;
    current = best;
  }
}

TEST_CASE("psb: weighted oracle merge trades 1-RI against the consistency errors", "[psb][oracle]") {
  const Cube c = cube();
  const psb::MeshContext ctx(c.mesh);
  // Two halves, sides {0, 1, 4} and {2, 3, 5}. One human draws them exactly, the other halves the
  // cube across them ({0, 2, 4} and {1, 3, 5}): against it the halves have a GCE above 0, and the
  // whole cube, which merging them gives, has GCE and LCE 0 against both.
  const std::vector<int> halves = by_side(c, {0, 0, 1, 1, 0, 1});
  const std::vector<psb::Segmentation> humans = {psb::prepare(ctx, halves),
                                                 psb::prepare(ctx, by_side(c, {0, 1, 0, 1, 0, 1}))};
  const std::vector<int> whole(12, 0);
  const psb::Scores across = psb::compare(ctx, psb::prepare(ctx, halves), humans[1]);
  REQUIRE(across.gce > 0.0);
  REQUIRE(across.lce > 0.0);
  const double ri_halves = weighted_objective(ctx, halves, humans, {});
  const double ri_whole = weighted_objective(ctx, whole, humans, {});
  REQUIRE(ri_whole > ri_halves);  // 1-RI alone keeps the halves
  CHECK(psb::oracle_merge(ctx, halves, humans).segments_after == 2);
  // The halves' mean GCE is across.gce / 2: they merge once w_GCE exceeds the 1-RI they cost over
  // that, and not below it. The same for w_LCE.
  const double gce_flip = (ri_whole - ri_halves) / (across.gce / 2.0);
  const double lce_flip = (ri_whole - ri_halves) / (across.lce / 2.0);
  const psb::Oracle_merge_result below = psb::oracle_merge(ctx, halves, humans, {0.9 * gce_flip, 0.0});
  const psb::Oracle_merge_result above = psb::oracle_merge(ctx, halves, humans, {1.1 * gce_flip, 0.0});
  CHECK(below.segments_after == 2);
  CHECK(above.segments_after == 1);
  CHECK(above.error_after == Approx(ri_whole));
  CHECK(above.objective_before == Approx(weighted_objective(ctx, halves, humans, {1.1 * gce_flip, 0.0})));
  CHECK(above.objective_after == Approx(ri_whole));
  CHECK(psb::oracle_merge(ctx, halves, humans, {0.0, 0.9 * lce_flip}).segments_after == 2);
  CHECK(psb::oracle_merge(ctx, halves, humans, {0.0, 1.1 * lce_flip}).segments_after == 1);
  // Both weights 0: 1-RI alone, as without weights.
  const psb::Oracle_merge_result zero = psb::oracle_merge(ctx, by_side(c, {0, 1, 2, 3, 4, 5}), humans, {0.0, 0.0});
  CHECK(zero.labels == psb::oracle_merge(ctx, by_side(c, {0, 1, 2, 3, 4, 5}), humans).labels);
  CHECK(zero.objective_after == Approx(zero.error_after));
  CHECK(zero.objective_before == Approx(zero.error_before));
  CHECK_THROWS_AS(psb::oracle_merge(ctx, halves, humans, {-1.0, 0.0}), std::invalid_argument);
  CHECK_THROWS_AS(psb::oracle_merge(ctx, halves, humans, {0.0, std::nan("")}), std::invalid_argument);

  // Random segmentations against random humans: the result is a coarsening whose objective (as
  // metrics.h computes it) is not above the input's, and no union of two adjacent segments of it
  // lowers that objective further (the greedy merging stopped at a local minimum).
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> pick(0, 5);
  const psb::Oracle_merge_weights weights[] = {{1.0, 0.0}, {0.0, 2.0}, {0.5, 1.5}};
  int merged_more = 0, compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<int> labels;
    std::vector<psb::Segmentation> hs;
    random_case(ctx, rng, pick, labels, hs);
    const psb::Oracle_merge_result plain = psb::oracle_merge(ctx, labels, hs);
    for (const auto& w : weights) {
      const psb::Oracle_merge_result m = psb::oracle_merge(ctx, labels, hs, w);
      CHECK(m.segments_after <= m.segments_before);
      for (int f = 0; f < 12; ++f)
        for (int g = 0; g < 12; ++g)
          if (labels[std::size_t(f)] == labels[std::size_t(g)]) CHECK(m.labels[std::size_t(f)] == m.labels[std::size_t(g)]);
      const double after = weighted_objective(ctx, m.labels, hs, w);
      CHECK(m.objective_after == Approx(after));
      CHECK(m.objective_before == Approx(weighted_objective(ctx, labels, hs, w)));
      CHECK(after <= m.objective_before + 1e-12);
      for (const auto& p : ctx.face_pairs) {
        const int a = m.labels[std::size_t(p.f0)], b = m.labels[std::size_t(p.f1)];
        if (a == b) continue;
        std::vector<int> joined = m.labels;
        for (int& l : joined)
          if (l == b) l = a;
        CHECK(weighted_objective(ctx, joined, hs, w) >= after - 1e-9);
      }
      // The same unions as the greedy merging scored with metrics.h, wherever no near-tie makes
      // the order a matter of rounding.
      const auto reference = reference_greedy(ctx, labels, hs, w);
      if (reference) {
        ++compared;
        const psb::Segmentation expected = psb::prepare(ctx, *reference, false);
        CHECK(m.segments_after == expected.num_segments);
        for (int f = 0; f < 12; ++f)
          for (int g = 0; g < 12; ++g)
            CHECK((m.labels[std::size_t(f)] == m.labels[std::size_t(g)]) ==
                  ((*reference)[std::size_t(f)] == (*reference)[std::size_t(g)]));
      }
      if (m.segments_after < plain.segments_after) ++merged_more;
    }
  }
  // The consistency errors forgive coarsenings, so the weights merge further than 1-RI alone.
  CHECK(merged_more > 0);
  // Most cases have no near-tie, so the comparison with the slow greedy merging was made.
  CHECK(compared >= 60);
}

TEST_CASE("psb: OFF and SEG input/output", "[psb]") {
  const std::string off = temp_path("quad.off");
  // A comment, counts on their own line, a quad (fan-triangulated into 2 faces), a triangle
  // with trailing colour values.
  write_text(off,
             "OFF\n# a comment\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0 # trailing comment\n0.5 0.5 1\n"
             "4 0 1 2 3\n3 0 1 4 255 0 0\n");
  const psb::Mesh m = psb::read_off(off);
  REQUIRE(m.vertices.size() == 5);
  REQUIRE(m.faces.size() == 3);
  CHECK(m.faces[0] == std::array<int, 3>{0, 1, 2});
  CHECK(m.faces[1] == std::array<int, 3>{0, 2, 3});
  CHECK(m.faces[2] == std::array<int, 3>{0, 1, 4});
  CHECK(psb::face_area(m, 0) == Approx(0.5));
  CHECK(psb::face_centroid(m, 1)[1] == Approx(2.0 / 3.0));

  const auto throws_naming = [&](const std::string& text, const std::string& what) {
    write_text(off, text);
    try {
      psb::read_off(off);
      FAIL("no exception for: " << what);
    } catch (const std::runtime_error& e) {
      const std::string msg = e.what();
      CHECK(msg.find(off) != std::string::npos);
      CHECK(msg.find(what) != std::string::npos);
    }
  };
  throws_naming("", "empty file");
  throws_naming("PLY\n3 1 0\n", "expected an 'OFF' header");
  throws_naming("OFF\n3 x 0\n", "bad element count");
  throws_naming("OFF\n3 1 0\n0 0 0\n1 0 0\n", "unexpected end of file");
  throws_naming("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "out of range");
  throws_naming("OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n", "expected 3 finite coordinates");
  throws_naming("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "vertex count >= 3");
  throws_naming("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "expected 3 vertex indices");
  CHECK_THROWS_WITH(psb::read_off(temp_path("does_not_exist.off")), Catch::Contains("cannot open"));

  // .seg round trip; write_seg makes ids contiguous, keeping their order.
  const std::string seg = temp_path("labels.seg");
  psb::write_seg(seg, {5, 5, 9, 2});
  CHECK(psb::read_seg(seg, 4) == std::vector<int>{1, 1, 2, 0});
  CHECK(psb::read_seg(seg, psb::any_face_count).size() == 4);
  CHECK_THROWS_WITH(psb::read_seg(seg, 5), Catch::Contains("holds 4 segment ids, the mesh has 5 faces"));
  write_text(seg, "0\n1\n-1\n");
  CHECK_THROWS_WITH(psb::read_seg(seg, 3), Catch::Contains("out of range"));
  write_text(seg, "0\n1\nabc\n");
  CHECK_THROWS_WITH(psb::read_seg(seg, 3), Catch::Contains("expected an integer segment id"));
  write_text(seg, "0\r\n1\r\n\r\n");  // CRLF and a trailing blank line are fine
  CHECK(psb::read_seg(seg, 2) == std::vector<int>{0, 1});
  CHECK_THROWS(psb::write_seg(seg, {0, -1}));
  CHECK_THROWS_AS(psb::prepare(psb::MeshContext(two_triangles()), {0, 1, 2}), std::invalid_argument);
  std::filesystem::remove(off);
  std::filesystem::remove(seg);
}

TEST_CASE("psb: categories and model selection", "[psb]") {
  CHECK(psb::categories().size() == 19);
  CHECK(psb::category_of(1) == "Human");
  CHECK(psb::category_of(40) == "Cup");
  CHECK(psb::category_of(270).empty());  // Spring: not in the release
  CHECK(psb::category_of(385) == "Fourleg");
  const std::vector<int> available = {1, 2, 3, 21, 22, 301, 385};
  CHECK(psb::select_models("all", available) == available);
  CHECK(psb::select_models("1-2,385", available) == std::vector<int>{1, 2, 385});
  CHECK(psb::select_models("cup, Bust,1", available) == std::vector<int>{1, 21, 22, 301});
  CHECK(psb::select_models("99", available).empty());
  CHECK_THROWS_AS(psb::select_models("Spring", available), std::invalid_argument);
}

TEST_CASE("psb: several data folders read as one set; a model in two folders is an error", "[psb]") {
  const std::filesystem::path root = temp_path("two_folders");
  std::filesystem::remove_all(root);
  const auto add_model = [&](const std::string& folder, int id) {
    std::filesystem::create_directories(root / folder / "off");
    std::filesystem::create_directories(root / folder / "seg" / std::to_string(id));
    write_text((root / folder / "off" / (std::to_string(id) + ".off")).string(), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    write_text((root / folder / "seg" / std::to_string(id) / (std::to_string(id) + "_0.seg")).string(), "0\n");
  };
  add_model("psb", 1);
  add_model("psb", 21);
  add_model("extra", 6);
  const psb::Data_folders both(std::vector<std::string>{(root / "psb").string(), (root / "extra").string()});
  CHECK(both.models() == std::vector<int>{1, 6, 21});
  CHECK(both.folder_of(6) == (root / "extra").string());
  CHECK(both.folder_of(21) == (root / "psb").string());
  CHECK(psb::load_model(both, 6).humans.size() == 1);
  CHECK_THAT(both.describe(), Catch::Contains("psb'") && Catch::Contains(" and ") && Catch::Contains("extra'"));
  // A model in two folders: which one to score would be a guess.
  add_model("extra", 21);
  CHECK_THROWS_WITH(both.models(), Catch::Contains("model 21 has a mesh in both"));
  std::filesystem::remove_all(root);
}

TEST_CASE("psb: the 5-fold check chooses on four folds and scores on the fifth", "[psb][folds]") {
  // Folds by the index within the category: ids 1 and 6 are fold 0, 5 is fold 4, 26 fold 0.
  CHECK(psb::fold_of(1) == 0);
  CHECK(psb::fold_of(6) == 0);
  CHECK(psb::fold_of(5) == 4);
  CHECK(psb::fold_of(9) == 3);
  CHECK(psb::fold_of(26) == 0);
  CHECK(psb::fold_of(389) == 3);
  CHECK_THROWS(psb::fold_of(270));
  // Ten models, two per fold. Variant b is better than a on every fold but fold 2, where it is
  // much worse (dyadic scores, so that the means tie exactly where the comment says).
  psb::Variant_scores a{"a", {{}}}, b{"b", {{}}};
  for (int id = 1; id <= 10; ++id) {
    const int model = id <= 5 ? id : 20 + id - 5;  // ids 1-5 of Human, 21-25 of Cup
    a.seeds[0][model] = 0.25;
    b.seeds[0][model] = psb::fold_of(model) == 2 ? 0.625 : 0.125;
  }
  const psb::Fold_check c = psb::check_folds({a, b}, 0);
  CHECK(c.means[0] == 0.25);
  CHECK(c.means[1] == Approx(0.225));  // b is the better variant on all ten models
  // Holding fold 2 out, b wins on the other folds (0.125 against 0.25) and is scored on fold 2
  // (0.625). Holding any other fold out, b's mean over the other four is
  // (3 * 2 * 0.125 + 2 * 0.625) / 8 = 0.25, a tie, which goes to the earlier variant, a.
  CHECK(c.chosen == std::vector<int>{0, 0, 1, 0, 0});
  CHECK(c.held_out == Approx((8 * 0.25 + 2 * 0.625) / 10.));
  // A variant scored on other models is an error.
  psb::Variant_scores short_b = b;
  short_b.seeds[0].erase(3);
  CHECK_THROWS_WITH(psb::check_folds({a, short_b}, 0), Catch::Contains("other models"));
}

TEST_CASE("psb: CSV and Markdown reports take several methods", "[psb]") {
  const auto scores = [](int model, double ri, std::optional<double> cd) {
    psb::ModelScores s;
    s.model = model;
    s.category = psb::category_of(model);
    s.ri = ri;
    s.cd = cd;
    s.num_segments = 4;
    s.comparisons = 3;
    return s;
  };
  std::vector<psb::MethodResults> methods = {
      {"Human", {scores(1, 0.1, 0.2), scores(2, 0.3, std::nullopt), scores(21, 0.2, 0.4)}},
      {"Ours", {scores(1, 0.5, 0.6), scores(21, 0.7, 0.8)}}};
  std::ostringstream csv;
  psb::write_csv(csv, methods, 3);
  const std::string c = csv.str();
  CHECK(c.rfind("model,category,Human.CD,Human.Rm,Human.Rf,Human.HD,Human.GCE,Human.LCE,Human.1-RI,"
                "Human.segments,Human.comparisons,Ours.CD,",
                0) == 0);
  CHECK(c.find("\n2,Human,,0.000,") != std::string::npos);  // no CD for model 2
  CHECK(c.find(",0.300,4.000,3,,,,,,,,,\n") != std::string::npos);  // model 2 missing for Ours

  std::ostringstream md;
  psb::write_markdown(md, methods);
  const std::string t = md.str();
  CHECK(t.find("## 1 - Rand Index (1-RI)") != std::string::npos);
  CHECK(t.find("| category | models | Human | Ours |") != std::string::npos);
  CHECK(t.find("| Human | 2 | 0.2000 | 0.5000 |") != std::string::npos);  // 1-RI of the Human category
  CHECK(t.find("| All | 3 | 0.2000 | 0.6000 |") != std::string::npos);    // mean over models
  CHECK(t.find("| Human | 2 | 0.2000 | 0.6000 |") != std::string::npos);  // CD: model 2 has none
  CHECK(psb::category_mean(methods[0].models, "All", psb::Metric::CD) == Approx(0.3));
  methods[1].name = "Human";
  CHECK_THROWS(psb::write_csv(csv, methods));
}

// The README's reference figures, human vs human on the 95 models of the data folder:
// category -> {1-RI, CD, GCE, LCE, HD} (the "1-RI, all 380 models" column is not reproducible here).
TEST_CASE("psb: human mode reproduces the README table on the 95 models", "[psb][data]") {
  const std::string dir = LCCH_PSB_DATA_DIR;
  if (dir.empty() || !std::filesystem::is_directory(std::filesystem::path(dir) / "off") ||
      !std::filesystem::is_directory(std::filesystem::path(dir) / "seg")) {
    WARN("SKIPPED: Princeton benchmark data not found at '" << dir
                                                            << "' (needs off/ and seg/; set LCCH_PSB_DATA_DIR)");
    return;
  }
  const std::map<std::string, std::array<double, 5>> table = {
      {"Human", {0.0870, 0.2432, 0.1111, 0.0794, 0.1849}},   {"Cup", {0.1224, 0.5352, 0.0248, 0.0152, 0.0583}},
      {"Glasses", {0.1300, 0.2493, 0.0432, 0.0318, 0.1168}}, {"Airplane", {0.1199, 0.1203, 0.1121, 0.0660, 0.1289}},
      {"Ant", {0.0424, 0.0919, 0.0411, 0.0291, 0.0735}},     {"Chair", {0.0915, 0.1288, 0.0651, 0.0345, 0.0822}},
      {"Octopus", {0.0247, 0.0764, 0.0308, 0.0205, 0.0471}}, {"Table", {0.1132, 0.1146, 0.0147, 0.0093, 0.0553}},
      {"Teddy", {0.0572, 0.0494, 0.0550, 0.0365, 0.0532}},   {"Hand", {0.1002, 0.1670, 0.0973, 0.0585, 0.1077}},
      {"Plier", {0.0512, 0.0831, 0.0733, 0.0521, 0.0702}},   {"Fish", {0.1557, 0.1398, 0.0819, 0.0521, 0.0922}},
      {"Bird", {0.0664, 0.0930, 0.0682, 0.0456, 0.0681}},    {"Armadillo", {0.0763, 0.1564, 0.1105, 0.0705, 0.1728}},
      {"Bust", {0.2076, 0.2870, 0.0882, 0.0589, 0.1463}},    {"Mech", {0.0582, 0.0866, 0.0177, 0.0118, 0.0292}},
      {"Bearing", {0.0249, 0.0830, 0.0056, 0.0029, 0.0272}}, {"Vase", {0.1232, 0.1715, 0.0723, 0.0490, 0.0906}},
      {"Fourleg", {0.1986, 0.2187, 0.1771, 0.1159, 0.2016}}, {"All", {0.0974, 0.1629, 0.0679, 0.0442, 0.0951}}};

  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<int> models = psb::available_models(dir);
  REQUIRE(models.size() == 95);
  struct Result {
    psb::ModelScores scores;
    std::size_t unreachable = 0;
  };
  const auto results = psb::for_each_model(
      models,
      [&](int id) {
        const psb::ModelData d = psb::load_model(dir, id);
        Result r;
        if (d.humans.size() < 2) return r;  // caught below: no comparisons
        // The CD caveat of metrics.h (cut vertices unreachable from the other side's cut) never
        // applies here: every vertex has a finite distance to every human cut.
        for (const auto& h : d.humans)
          for (double x : h.distance_to_cut)
            if (!std::isfinite(x)) ++r.unreachable;
        r.scores = psb::score_humans(d);
        return r;
      },
      0);
  std::vector<psb::ModelScores> scores;
  std::size_t unreachable = 0;
  for (const auto& r : results) {
    CHECK(r.scores.comparisons > 0);
    scores.push_back(r.scores);
    unreachable += r.unreachable;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(unreachable == 0);

  // Tolerance: the README figures are rounded to 4 decimals, so a faithful implementation is within
  // 0.00005 of each (measured: at most 0.00005 on every cell); 0.0001 leaves room for summation
  // order and libm differences only. It still tells the variants apart: GCE/LCE with face counts
  // instead of areas (the benchmark's other variant) miss by up to 0.0035 (Vase GCE). The
  // integer-division quirk of the original 1-RI (see metrics.h) moves no cell by more than
  // 0.000014 and is invisible at this precision. The brief asks 0.001 for 1-RI; the tighter bound
  // holds and is what is checked, for all five columns.
  const double tol = 1e-4;
  std::ostringstream report;
  report.setf(std::ios::fixed);
  report.precision(4);
  report << "human vs human, " << models.size() << " models, " << seconds << " s; ours/README\n"
         << "category   1-RI          CD            GCE           LCE           HD\n";
  std::vector<std::string> rows;
  for (const auto& c : psb::categories()) rows.push_back(c.name);
  rows.push_back("All");
  for (const auto& row : rows) {
    const auto& ref = table.at(row);
    const psb::Metric ms[5] = {psb::Metric::RI, psb::Metric::CD, psb::Metric::GCE, psb::Metric::LCE, psb::Metric::HD};
    report << row << std::string(11 - row.size(), ' ');
    for (int k = 0; k < 5; ++k) {
      const auto v = psb::category_mean(scores, row, ms[k]);
      REQUIRE(v.has_value());
      report << *v << "/" << ref[k] << " ";
      INFO(row << " metric #" << k << ": " << *v << " vs README " << ref[k]);
      CHECK(std::abs(*v - ref[k]) <= tol);
    }
    report << "\n";
  }
  // Human mode: Rm and Rf average to the same value (every pair is scored both ways).
  const auto rm = psb::category_mean(scores, "All", psb::Metric::Rm);
  const auto rf = psb::category_mean(scores, "All", psb::Metric::Rf);
  CHECK(*rm == Approx(*rf));
  std::cout << report.str() << std::flush;  // plain stdout: Catch would wrap it at 80 columns
}
