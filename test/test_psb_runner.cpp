// Tests of the Princeton Segmentation Benchmark runner (benchmark/psb/runner.h and friends):
// the sampler, the transfer of point labels to faces, the shard selection, the result CSV and
// its merge, the command line, and an end-to-end run on one model per category (skipped when
// the data folder is absent).
#include <catch2/catch.hpp>

#include "psb/border_analysis.h"
#include "psb/chart.h"
#include "psb/corruption.h"
#include "psb/dataset.h"
#include "psb/label_transfer.h"
#include "psb/mesh.h"
#include "psb/methods.h"
#include "psb/results.h"
#include "psb/runner.h"
#include "psb/sampling.h"

// The manual's example of the stages chained by hand, without its main().
#define LCCH_SEGMENT_STAGE_BY_STAGE_NO_MAIN
#include "segment_stage_by_stage.cpp"

#include <CGAL/LCCH_segmentation/rand_index.h>
#include <CGAL/LCCH_segmentation/sample_shapes.h>
#include <CGAL/LCCH_segmentation/segment_point_set.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#ifndef LCCH_PSB_DATA_DIR
#define LCCH_PSB_DATA_DIR ""
#endif

namespace fs = std::filesystem;
using Catch::Detail::Approx;

namespace {

// Three separate right triangles in the z = 0 plane with legs 1, sqrt(10), sqrt(1000) (areas
// 0.5, 5, 500), and a zero-area face (three collinear vertices) between them.
psb::Mesh uneven_mesh() {
  psb::Mesh m;
  const double legs[3] = {1.0, std::sqrt(10.0), std::sqrt(1000.0)};
  double x = 0;
  for (double l : legs) {
    const int b = static_cast<int>(m.vertices.size());
    m.vertices.push_back({x, 0, 0});
    m.vertices.push_back({x + l, 0, 0});
    m.vertices.push_back({x, l, 0});
    m.faces.push_back({b, b + 1, b + 2});
    x += l + 1;
    if (m.faces.size() == 1) {  // the degenerate face, second in order
      const int d = static_cast<int>(m.vertices.size());
      m.vertices.push_back({0, -1, 0});
      m.vertices.push_back({1, -1, 0});
      m.vertices.push_back({2, -1, 0});
      m.faces.push_back({d, d + 1, d + 2});
    }
  }
  return m;
}

// Barycentric coordinates of p in face f (p assumed in its plane), by areas.
std::array<double, 3> barycentric(const psb::Mesh& m, int f, const psb::Point3& p) {
  const auto& a = m.vertices[m.faces[f][0]];
  const auto& b = m.vertices[m.faces[f][1]];
  const auto& c = m.vertices[m.faces[f][2]];
  const auto cross_norm = [](const psb::Point3& u, const psb::Point3& v, const psb::Point3& w) {
    const double e[3] = {v[0] - u[0], v[1] - u[1], v[2] - u[2]}, g[3] = {w[0] - u[0], w[1] - u[1], w[2] - u[2]};
    const double x = e[1] * g[2] - e[2] * g[1], y = e[2] * g[0] - e[0] * g[2], z = e[0] * g[1] - e[1] * g[0];
    return std::sqrt(x * x + y * y + z * z);
  };
  const double total = cross_norm(a, b, c);
  return {cross_norm(p, b, c) / total, cross_norm(a, p, c) / total, cross_norm(a, b, p) / total};
}

// A unit cube with 12 faces (two per side), vertex index x + 2y + 4z.
psb::Mesh cube() {
  psb::Mesh m;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) m.vertices.push_back({double(x), double(y), double(z)});
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    m.faces.push_back({q[0], q[1], q[2]});
    m.faces.push_back({q[0], q[2], q[3]});
  }
  return m;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("lcch_test_psb_runner_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The Princeton benchmark folder; empty, after a warning, when it holds no model (the test skips).
std::string psb_data_or_skip() {
  const std::string data = LCCH_PSB_DATA_DIR;
  if (data.empty() || psb::available_models(data).empty()) {
    WARN("SKIPPED: no Princeton benchmark data in '" << data << "' (set LCCH_PSB_DATA_DIR)");
    return std::string();
  }
  return data;
}

psb::Result_row make_row(int model, const std::string& method, double ri) {
  psb::Result_row r;
  r.model = model;
  r.category = psb::category_of(model);
  r.method = method;
  r.scores.model = model;
  r.scores.category = r.category;
  r.scores.comparisons = 3;
  r.scores.ri = ri;
  r.scores.hd = ri / 2;
  r.scores.gce = ri / 3;
  r.scores.lce = ri / 4;
  r.scores.num_segments = 4;
  if (method != psb::human_method_name()) {
    r.scores.cd = ri * 2;
    r.scores.cd_comparisons = 3;
    r.points = 2000;
    r.stage_times = {{"segment", 0.5}, {"transfer", 0.25}};
    r.total_time = 0.75;
    r.peak_rss_mb = 42;
  }
  r.faces = 100;
  return r;
}

}  // namespace

// ------------------------------------------------------------------------------------------
// Sampler
// ------------------------------------------------------------------------------------------

TEST_CASE("sampler: count, faces, every sample on its face", "[psb_runner][sampling]") {
  const psb::Mesh m = cube();
  const psb::Samples s = psb::sample_uniform(m, 5000, 7);
  REQUIRE(s.size() == 5000);
  REQUIRE(s.faces.size() == 5000);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const int f = s.faces[i];
    REQUIRE(f >= 0);
    REQUIRE(f < static_cast<int>(m.faces.size()));
    const auto w = barycentric(m, f, s.points[i]);
    // In the face's plane: the three sub-areas add up to the face's area, each in [0, 1].
    REQUIRE(w[0] + w[1] + w[2] == Approx(1.0).epsilon(1e-9));
    for (double x : w) {
      REQUIRE(x >= -1e-12);
      REQUIRE(x <= 1 + 1e-12);
    }
    // A cube side is axis-aligned: one coordinate is exactly 0 or 1, as its vertices'.
    const psb::Point3 n = psb::face_normal(m, f);
    for (int k = 0; k < 3; ++k)
      if (std::abs(n[k]) > 0.5) REQUIRE(s.points[i][k] == Approx(m.vertices[m.faces[f][0]][k]).margin(1e-12));
  }
  REQUIRE(psb::sample_uniform(m, 0, 7).size() == 0);
  psb::Mesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.faces = {{0, 1, 2}};
  REQUIRE_THROWS_AS(psb::sample_uniform(flat, 10, 1), std::invalid_argument);
}

TEST_CASE("sampler: uniform by area over faces of very different areas", "[psb_runner][sampling]") {
  const psb::Mesh m = uneven_mesh();
  const std::vector<double> areas = psb::face_areas(m);
  REQUIRE(areas[1] == 0.0);
  const double total = areas[0] + areas[2] + areas[3];
  const std::size_t n = 400000;
  const psb::Samples s = psb::sample_uniform(m, n, 12345);
  std::vector<std::size_t> count(m.faces.size(), 0);
  for (int f : s.faces) ++count[f];
  CHECK(count[1] == 0);  // the zero-area face never gets a sample
  for (std::size_t f : {0u, 2u, 3u}) {
    const double p = areas[f] / total;  // 0.001, 0.01, 0.989
    const double expected = p * n, sigma = std::sqrt(n * p * (1 - p));
    INFO("face " << f << ": " << count[f] << " samples, expected " << expected << " +- " << sigma);
    CHECK(std::abs(static_cast<double>(count[f]) - expected) < 5 * sigma);
  }
  // Uniform inside a face: the midpoints cut the big triangle into 4 triangles of equal area.
  std::size_t corner[3] = {0, 0, 0}, inner = 0, in_face = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.faces[i] != 3) continue;
    ++in_face;
    const auto w = barycentric(m, 3, s.points[i]);
    if (w[0] > 0.5) ++corner[0];
    else if (w[1] > 0.5) ++corner[1];
    else if (w[2] > 0.5) ++corner[2];
    else ++inner;
  }
  const double q = in_face / 4.0, sq = std::sqrt(in_face * 0.25 * 0.75);
  for (std::size_t c : corner) CHECK(std::abs(static_cast<double>(c) - q) < 5 * sq);
  CHECK(std::abs(static_cast<double>(inner) - q) < 5 * sq);
}

TEST_CASE("sampler: deterministic for a seed and a model", "[psb_runner][sampling]") {
  const psb::Mesh m = cube();
  const psb::Samples a = psb::sample_uniform(m, 1000, psb::model_seed(1, 42));
  const psb::Samples b = psb::sample_uniform(m, 1000, psb::model_seed(1, 42));
  CHECK(a.points == b.points);
  CHECK(a.faces == b.faces);
  const psb::Samples c = psb::sample_uniform(m, 1000, psb::model_seed(2, 42));
  const psb::Samples d = psb::sample_uniform(m, 1000, psb::model_seed(1, 43));
  CHECK(a.points != c.points);
  CHECK(a.points != d.points);
  // The stream does not depend on the count: a shorter run is a prefix of a longer one.
  const psb::Samples e = psb::sample_uniform(m, 10, psb::model_seed(1, 42));
  CHECK(std::equal(e.points.begin(), e.points.end(), a.points.begin()));
  // Pinned values: xoshiro256** seeded by splitmix64 (checked against an independent
  // implementation), the same on every platform.
  psb::Random_generator rng(1);
  CHECK(rng.next() == 12966619160104079557ull);
  CHECK(rng.next() == 9600361134598540522ull);
  CHECK(psb::model_seed(1, 1) == 2569293373224866520ull);
  std::set<std::uint64_t> seeds;
  for (int model = 1; model <= 400; ++model) seeds.insert(psb::model_seed(1, model));
  CHECK(seeds.size() == 400);
}

// ------------------------------------------------------------------------------------------
// Label transfer
// ------------------------------------------------------------------------------------------

TEST_CASE("label transfer: majority, ties to the smallest label, faces without samples", "[psb_runner][transfer]") {
  const psb::Mesh m = cube();  // faces 0,1 side -x; 2,3 +x; 4,5 -y; 6,7 +y; 8,9 -z; 10,11 +z
  psb::Samples s;
  std::vector<int> labels;
  std::map<int, int> on_face;
  const auto add = [&](int face, int label) {
    // Distinct points inside the face: the centroid moved toward one vertex, a bit more each
    // time, so that "the nearest sample" is never a tie.
    const int k = on_face[face]++;
    const auto c = psb::face_centroid(m, face);
    const auto& v = m.vertices[m.faces[face][k % 3]];
    const double t = 0.1 + 0.13 * k;
    s.points.push_back({c[0] + t * (v[0] - c[0]), c[1] + t * (v[1] - c[1]), c[2] + t * (v[2] - c[2])});
    s.faces.push_back(face);
    labels.push_back(label);
  };
  // face 0: majority 2 among {2, 5, 2}
  add(0, 2);
  add(0, 5);
  add(0, 2);
  // face 1: tie {3, 1, 3, 1} -> 1
  add(1, 3);
  add(1, 1);
  add(1, 3);
  add(1, 1);
  // face 2: three-way tie {9, 7, 8} -> 7
  add(2, 9);
  add(2, 7);
  add(2, 8);
  // faces 3, 6: single samples
  add(3, 4);
  add(6, 6);
  std::size_t empty = 0;
  const std::vector<int> f = psb::transfer_labels_to_faces(m, s, labels, &empty);
  REQUIRE(f.size() == m.faces.size());
  CHECK(f[0] == 2);
  CHECK(f[1] == 1);
  CHECK(f[2] == 7);
  CHECK(f[3] == 4);
  CHECK(f[6] == 6);
  CHECK(empty == 7);  // faces 4, 5, 7, 8, 9, 10, 11
  // A face without samples takes the label of the sample nearest to its centroid.
  for (std::size_t face = 0; face < m.faces.size(); ++face) {
    if (face <= 3 || face == 6) continue;
    const auto c = psb::face_centroid(m, face);
    std::size_t best = 0;
    for (std::size_t i = 1; i < s.size(); ++i)
      if (psb::distance(s.points[i], c) < psb::distance(s.points[best], c)) best = i;
    INFO("face " << face);
    CHECK(f[face] == labels[best]);
  }
  for (int l : f) CHECK(l >= 0);

  std::vector<int> bad = labels;
  bad[0] = -1;
  CHECK_THROWS_AS(psb::transfer_labels_to_faces(m, s, bad), std::invalid_argument);
  CHECK_THROWS_AS(psb::transfer_labels_to_faces(m, s, std::vector<int>(3, 0)), std::invalid_argument);
}

TEST_CASE("label transfer: unlabelled points take the nearest labelled point's label", "[psb_runner][transfer]") {
  const psb::Point_list pts = {{0, 0, 0}, {1, 0, 0}, {10, 0, 0}, {11, 0, 0}, {0.4, 0, 0}, {10.6, 0, 0}};
  std::vector<int> labels = {3, -1, 8, -1, -5, -1};
  CHECK(psb::fill_unlabelled(pts, labels) == 4);
  CHECK(labels == std::vector<int>{3, 3, 8, 8, 3, 8});
  std::vector<int> none(pts.size(), -1);
  CHECK_THROWS_AS(psb::fill_unlabelled(pts, none), std::invalid_argument);
  std::vector<int> all(pts.size(), 0);
  CHECK(psb::fill_unlabelled(pts, all) == 0);
}

// ------------------------------------------------------------------------------------------
// Shards, command line, results and merge
// ------------------------------------------------------------------------------------------

TEST_CASE("shards: positions i mod n, a partition of the selection", "[psb_runner][shard]") {
  std::vector<int> models;
  for (const auto& c : psb::categories())
    for (int k = 0; k < 5; ++k) models.push_back(c.first + k);
  REQUIRE(models.size() == 95);
  for (int n : {1, 2, 3, 8, 95, 100}) {
    std::vector<int> all;
    for (int i = 0; i < n; ++i) {
      const std::vector<int> part = psb::shard_models(models, {i, n});
      for (std::size_t k = 0; k < part.size(); ++k) CHECK(part[k] == models[i + k * n]);
      all.insert(all.end(), part.begin(), part.end());
    }
    std::sort(all.begin(), all.end());
    CHECK(all == models);  // every model once
  }
  const psb::Shard s = psb::parse_shard("3/8");
  CHECK(s.index == 3);
  CHECK(s.count == 8);
  for (const char* bad : {"8/8", "-1/4", "1", "a/b", "1/0", "1/2x", ""})
    CHECK_THROWS_AS(psb::parse_shard(bad), std::invalid_argument);
  CHECK(psb::results_csv_name({}) == "results.csv");
  CHECK(psb::results_csv_name({2, 5}) == "results.shard-2-of-5.csv");
}

TEST_CASE("command line", "[psb_runner][options]") {
  const psb::Runner_options o = psb::parse_arguments(
      {"--data", "D", "--out", "O", "--models", "Cup,1-3", "--points", "500", "--seed", "9", "--methods",
       "one_segment,cgal_sdf", "--threads", "2", "--shard", "1/4", "--face-normals", "--param", "k=16", "--param",
       "threshold=0.5=x"});
  CHECK(o.data.dirs == std::vector<std::string>{"D"});
  CHECK(o.out_dir == "O");
  CHECK(o.models == "Cup,1-3");
  CHECK(o.points == 500);
  CHECK(o.seed == 9);
  CHECK(o.methods == std::vector<std::string>{"one_segment", "cgal_sdf"});
  CHECK(o.threads == 2);
  CHECK(o.shard.index == 1);
  CHECK(o.shard.count == 4);
  CHECK(o.face_normals);
  CHECK(o.params == psb::Method_parameters{{"k", "16"}, {"threshold", "0.5=x"}});
  const psb::Runner_options d = psb::parse_arguments({"--data", "D", "--out", "O"});
  CHECK(d.points == 20000);
  CHECK(d.seed == 1);
  CHECK(d.methods == std::vector<std::string>{"lcch", "cgal_sdf", "one_segment"});
  CHECK_FALSE(d.face_normals);
  const psb::Runner_options m = psb::parse_arguments({"--merge", "A", "B", "--out", "O"});
  CHECK(m.merge);
  CHECK(m.merge_inputs == std::vector<std::string>{"A", "B"});
  using V = std::vector<std::string>;
  CHECK_THROWS_AS(psb::parse_arguments(V{"--data", "D"}), std::invalid_argument);
  CHECK_THROWS_AS(psb::parse_arguments(V{"--data", "D", "--out", "O", "--methods", "magic"}), std::invalid_argument);
  CHECK_THROWS_AS(psb::parse_arguments(V{"--data", "D", "--out", "O", "--methods", "lcch,lcch"}), std::invalid_argument);
  CHECK_THROWS_AS(psb::parse_arguments(V{"--data", "D", "--out", "O", "--param", "novalue"}), std::invalid_argument);
  CHECK_THROWS_AS(psb::parse_arguments(V{"--data", "D", "--out", "O", "--points", "-5"}), std::invalid_argument);
  CHECK_THROWS_AS(psb::parse_arguments(V{"--data", "D", "--out", "O", "--bogus"}), std::invalid_argument);
  CHECK_THROWS_AS(psb::parse_arguments(V{"--merge", "--out", "O"}), std::invalid_argument);
#ifndef LCCH_HAVE_PCL
  CHECK_THROWS_AS(psb::parse_arguments(V{"--data", "D", "--out", "O", "--methods", "pcl_lccp"}), std::invalid_argument);
#endif
}

TEST_CASE("command line of every benchmark program: option by option, errors name the option", "[psb_runner][options]") {
  const auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::vector<std::string> argv_text = {"psb_tool", "--points", "12", "--merge", "A", "B", "--out"};
  std::vector<char*> argv;
  for (std::string& s : argv_text) argv.push_back(&s[0]);
  psb::Arguments args(int(argv.size()), argv.data());
  REQUIRE(args.next());
  CHECK(args.option() == "--points");
  CHECK(args.count() == 12);
  REQUIRE(args.next());
  CHECK(args.option() == "--merge");
  std::vector<std::string> inputs;
  while (args.value_follows()) inputs.push_back(args.value());
  CHECK(inputs == std::vector<std::string>{"A", "B"});
  REQUIRE(args.next());
  CHECK(args.option() == "--out");
  CHECK_FALSE(args.value_follows());
  CHECK(message([&] { args.value(); }) == "missing value after --out");
  CHECK_FALSE(args.next());

  for (const char* bad : {"-1", "", "3x", "x"}) {
    psb::Arguments counts(std::vector<std::string>{"--seed", bad});
    REQUIRE(counts.next());
    CHECK(message([&] { counts.count(); }) == "--seed: expected a non-negative integer, got '" + std::string(bad) + "'");
  }
  psb::Arguments none(0, nullptr);
  CHECK_FALSE(none.next());
}

TEST_CASE("lcch parameters: the options by their names, a bad name or value is reported with the key",
          "[psb_runner][options]") {
  psb::Method_instance m = psb::make_method("lcch");
  REQUIRE(m.point);
  psb::Stage_times times;
  const psb::Point_list no_points;
  const auto message = [&](const psb::Method_parameters& params) {
    try {
      m.point->segment(no_points, nullptr, params, times);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  const std::string bad_normalization = message({{"features.normalization", "by_density"}});
  CHECK_THAT(bad_normalization, Catch::Contains("features.normalization") && Catch::Contains("by_density") &&
                                  Catch::Contains("none") && Catch::Contains("mean_spacing") &&
                                  Catch::Contains("reference_density"));
  const std::string bad_method = message({{"simplification_method", "Grid"}});
  CHECK_THAT(bad_method, Catch::Contains("simplification_method") && Catch::Contains("\"Grid\"") &&
                           Catch::Contains("random") && Catch::Contains("grid"));
  // Valid names pass the option parsing: what fails then is the empty cloud, not the option.
  for (const char* name : {"none", "mean_spacing", "reference_density"}) {
    const std::string e = message({{"features.normalization", name}});
    CHECK_THAT(e, !Catch::Contains("parameter") && Catch::Contains("empty"));
  }
  for (const char* name : {"random", "grid"}) {
    const std::string e = message({{"simplification_method", name}});
    CHECK_THAT(e, !Catch::Contains("parameter") && Catch::Contains("empty"));
  }
  // Every setting's name is a key, and so are the pipeline's named parameters.
  const CGAL::LCCH_segmentation::Segmentation_options defaults;
  for (const std::string& name : CGAL::LCCH_segmentation::option_names())
    CHECK_THAT(message({{name, CGAL::LCCH_segmentation::option_value(defaults, name)}}), Catch::Contains("empty"));
  for (const auto& kv : psb::Method_parameters{
           {"number_of_neighbors", "16"}, {"granularity", "0.5"}, {"simplification_size", "20000"}, {"last_stage", "5"}})
    CHECK_THAT(message({kv}), Catch::Contains("empty"));
  CHECK_THAT(message({{"graph_cut_smoothness", "2"}}),
             Catch::Contains("lcch: ") && Catch::Contains("unknown option 'graph_cut_smoothness'"));
  CHECK_THAT(message({{"graph_cut.smoothness", "two"}}),
             Catch::Contains("graph_cut.smoothness") && Catch::Contains("expects a number"));
  CHECK_THAT(message({{"granularity", "fine"}}), Catch::Contains("granularity") && Catch::Contains("expects a number"));
  // The refinement of segment_mesh() (the clean run's) by its own keys.
  REQUIRE(m.mesh);
  for (const auto& kv : psb::Method_parameters{{"mesh_refinement.refine_borders", "true"},
                                               {"mesh_refinement.smoothness", "1"},
                                               {"mesh_refinement.concavity_angle", "30"}})
    CHECK_THAT(message({kv}), Catch::Contains("empty"));
  CHECK_THAT(message({{"mesh_refinement.refine_borders", "yes"}}),
             Catch::Contains("mesh_refinement.refine_borders") && Catch::Contains("true or false"));
  psb::Mesh_run run;
  run.points = 100;
  run.params = {{"mesh_refinement.concavity_angle", "0"}};
  psb::Stage_times mesh_times;
  CHECK_THROWS_WITH(m.mesh->segment(cube(), run, mesh_times), Catch::Contains("concavity_angle"));
}

TEST_CASE("results CSV: round trip", "[psb_runner][results]") {
  std::vector<psb::Result_row> rows = {make_row(1, "Human", 0.1), make_row(1, "one_segment", 0.6),
                                       make_row(21, "Human", 0.12), make_row(21, "one_segment", 0.3)};
  rows[3].stage_times.push_back({"normals", 0.125});
  rows.push_back(make_row(21, "one_segment", 0.35));
  rows.back().corruption = "onesided+noise:1";
  rows[3].scores.cd.reset();
  psb::Result_row failed = make_row(41, "one_segment", 0);
  failed.scores = psb::ModelScores{};
  failed.error = "it broke, \"badly\"";
  rows.push_back(failed);
  std::stringstream ss;
  psb::write_results_csv(ss, rows);
  const std::string header = ss.str().substr(0, ss.str().find('\n'));
  CHECK(header ==
        "model,category,method,corruption,CD,Rm,Rf,HD,GCE,LCE,1-RI,segments,points,time_segment,time_transfer,time_normals,"
        "total_time,peak_rss_mb,faces,comparisons,error");
  const std::vector<psb::Result_row> back = psb::read_results_csv(ss, "test");
  REQUIRE(back.size() == rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    INFO("row " << i);
    CHECK(back[i].model == rows[i].model);
    CHECK(back[i].category == rows[i].category);
    CHECK(back[i].method == rows[i].method);
    CHECK(back[i].corruption == rows[i].corruption);
    CHECK(back[i].scores.ri == Approx(rows[i].scores.ri));
    CHECK(back[i].scores.cd.has_value() == rows[i].scores.cd.has_value());
    CHECK(back[i].scores.comparisons == rows[i].scores.comparisons);
    CHECK(back[i].points == rows[i].points);
    CHECK(back[i].stage_times.size() == rows[i].stage_times.size());
    CHECK(back[i].total_time.has_value() == rows[i].total_time.has_value());
    CHECK(back[i].error == rows[i].error);
  }
}

TEST_CASE("merge: shard CSVs give back the whole run, summary and charts", "[psb_runner][merge]") {
  const fs::path dir = fresh_dir("merge");
  const std::vector<int> models = {1, 2, 21, 22, 41};
  std::vector<psb::Result_row> whole;
  for (int id : models)
    for (const char* method : {"Human", "one_segment", "cgal_sdf"}) whole.push_back(make_row(id, method, 0.01 * id));
  // Two shards in one folder, as a Slurm array writes them.
  for (int i = 0; i < 2; ++i) {
    std::vector<psb::Result_row> part;
    for (int id : psb::shard_models(models, {i, 2}))
      for (const auto& r : whole)
        if (r.model == id) part.push_back(r);
    psb::write_results_csv((dir / psb::results_csv_name({i, 2})).string(), part);
  }
  // A third folder repeating model 41: its rows are dropped as duplicates.
  const fs::path extra = fresh_dir("merge_extra");
  psb::write_results_csv((extra / "results.csv").string(), {make_row(41, "one_segment", 0.99)});

  psb::Runner_options o = psb::parse_arguments({"--merge", dir.string(), extra.string(), "--out", (dir / "merged").string()});
  std::ostringstream log;
  const psb::Merge_result m = psb::run_merge(o, log);
  CHECK(m.files.size() == 3);
  CHECK(m.duplicates == 1);
  REQUIRE(m.rows.size() == whole.size());
  psb::sort_rows(whole);
  for (std::size_t i = 0; i < whole.size(); ++i) {
    CHECK(m.rows[i].model == whole[i].model);
    CHECK(m.rows[i].method == whole[i].method);
    CHECK(m.rows[i].scores.ri == Approx(whole[i].scores.ri));
  }
  const std::vector<psb::Result_row> back = psb::read_results_csv((dir / "merged" / "results.csv").string());
  CHECK(back.size() == whole.size());
  CHECK(psb::method_order(back) == std::vector<std::string>{"Human", "one_segment", "cgal_sdf"});
  for (const char* f : {"summary.md", "chart_cd.png", "chart_ce.png", "chart_hd.png", "chart_ri.png", "fig10.png"})
    CHECK(fs::file_size(dir / "merged" / f) > 100);
  std::ifstream md(dir / "merged" / "summary.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  CHECK(text.find("| category | models | Human | one_segment | cgal_sdf |") != std::string::npos);
  CHECK(text.find("## 1 - Rand Index (1-RI)") != std::string::npos);
  CHECK(text.find("| All | 5 |") != std::string::npos);
  // A folder without results is an error, not an empty merge.
  const fs::path empty = fresh_dir("merge_empty");
  o.merge_inputs = {empty.string()};
  CHECK_THROWS_AS(psb::run_merge(o, log), std::runtime_error);
}

TEST_CASE("charts: PNG files with the expected size", "[psb_runner][chart]") {
  const fs::path dir = fresh_dir("chart");
  psb::chart::Bar_chart c;
  c.title = "test";
  c.groups = {"Human", "lcch", "cgal_sdf"};
  c.series = {{"1-RI", {0.1, std::nullopt, 0.2}}};
  const psb::chart::Image img = psb::chart::render_bar_chart(c);
  psb::chart::write_png((dir / "c.png").string(), img);
  std::ifstream f(dir / "c.png", std::ios::binary);
  unsigned char sig[8] = {};
  f.read(reinterpret_cast<char*>(sig), 8);
  const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  CHECK(std::equal(sig, sig + 8, png));
  CHECK(psb::chart::text_width("abc", 2) == (3 * 6 - 1) * 2);
  CHECK_THROWS_AS(psb::chart::write_png((dir / "no" / "such" / "x.png").string(), img), std::runtime_error);
}

TEST_CASE("thumbnails: colours matched to the reference, a PNG per model, listed in the summary", "[psb_runner][thumbnails]") {
  const psb::Mesh m = cube();  // 12 faces, all of equal area
  const std::vector<int> human = {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2};
  // The same partition under other ids, plus a split of segment 2 into two.
  const std::vector<int> method = {7, 7, 7, 7, 3, 3, 3, 3, 5, 5, 9, 9};
  const std::vector<int> matched = psb::match_colors(m, method, human);
  CHECK(std::vector<int>(matched.begin(), matched.begin() + 8) == std::vector<int>(human.begin(), human.begin() + 8));
  CHECK(matched[8] == matched[9]);
  CHECK(matched[10] == matched[11]);
  CHECK(((matched[8] == 2) != (matched[10] == 2)));  // one half keeps colour 2, the other a new one
  CHECK((std::min)(matched[8], matched[10]) == 2);
  CHECK((std::max)(matched[8], matched[10]) == 3);

  const lcch_render::Image image = psb::render_thumbnail(m, {{"human", human}, {"lcch", method}}, human, 64);
  CHECK(image.width == 2 * 64);
  CHECK(image.height > 64);
  const fs::path dir = fresh_dir("thumbnails");
  fs::create_directories(dir / psb::thumbnail_folder());
  psb::write_thumbnail((dir / psb::thumbnail_folder() / "7.png").string(), image);
  psb::Result_row row;
  row.model = 7;
  row.category = "Human";
  row.method = "lcch";
  std::ostringstream summary;
  psb::write_thumbnail_section(summary, dir.string(), {row});
  CHECK(summary.str().find("![7](thumbnails/7.png)") != std::string::npos);
  row.model = 8;  // no file: no section
  std::ostringstream none;
  psb::write_thumbnail_section(none, dir.string(), {row});
  CHECK(none.str().empty());
}

// ------------------------------------------------------------------------------------------
// End to end on the data
// ------------------------------------------------------------------------------------------

TEST_CASE("lcch without --param runs segment_point_set() at the library's defaults", "[psb_runner][defaults]") {
  using K = CGAL::Simple_cartesian<double>;
  namespace LS = CGAL::LCCH_segmentation;
  LS::Labeled_point_cloud<K> cloud = LS::generate_sample_shape<K>(LS::Sample_shape::table, 4000, 3);
  psb::Point_list points, normals;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    points.push_back({cloud.points[i].x(), cloud.points[i].y(), cloud.points[i].z()});
    normals.push_back({cloud.normals[i].x(), cloud.normals[i].y(), cloud.normals[i].z()});
  }
  std::vector<std::size_t> indices(points.size());
  for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = i;
  for (const bool with_normals : {true, false}) {
    INFO("with normals: " << with_normals);
    psb::Stage_times times;
    const std::vector<int> runner =
        psb::make_lcch_method()->segment(points, with_normals ? &normals : nullptr, psb::Method_parameters{}, times);
    std::vector<int> library(points.size(), -1);
    if (with_normals)
      LS::segment_point_set(indices, CGAL::make_property_map(library),
                            CGAL::parameters::point_map(CGAL::make_property_map(cloud.points))
                                .normal_map(CGAL::make_property_map(cloud.normals)));
    else
      LS::segment_point_set(indices, CGAL::make_property_map(library),
                            CGAL::parameters::point_map(CGAL::make_property_map(cloud.points)));
    CHECK(std::set<int>(library.begin(), library.end()).size() > 1);
    CHECK(runner == library);
  }
}

TEST_CASE("lcch's clean run is segment_mesh() on the mesh as a user calls it, refined or not; its corrupted runs "
          "segment the points",
          "[psb_runner][mesh]") {
  using K = CGAL::Simple_cartesian<double>;
  using Surface_mesh = CGAL::Surface_mesh<K::Point_3>;
  namespace LS = CGAL::LCCH_segmentation;
  namespace LP = CGAL::LCCH_segmentation::parameters;
  const fs::path dir = fresh_dir("lcch_mesh");
  fs::create_directories(dir / "off");
  fs::create_directories(dir / "seg" / "1");
  const fs::path off = fs::path(LCCH_SOURCE_DIR) / "data" / "dumbbell.off";
  fs::copy_file(off, dir / "off" / "1.off");
  Surface_mesh mesh;
  REQUIRE(CGAL::IO::read_polygon_mesh(off.string(), mesh));
  psb::write_seg((dir / "seg" / "1" / "1_0.seg").string(), std::vector<int>(mesh.number_of_faces(), 0));

  for (const bool refine : {false, true}) {
    INFO("refined: " << refine);
    const std::string out = (dir / (refine ? "refined" : "plain")).string();
    std::vector<std::string> args = {"--data", dir.string(), "--out", out, "--points", "4000", "--seed", "2",
                                     "--methods", "lcch", "--corrupt", "noise:0.5", "--progress", "none"};
    if (refine) args.insert(args.end(), {"--param", "mesh_refinement.refine_borders=true"});
    std::ostringstream log;
    const psb::Run_result r = psb::run_benchmark(psb::parse_arguments(args), log);
    REQUIRE(r.failures == 0);
    const std::vector<int> runner = psb::read_seg((fs::path(out) / "lcch" / "1.seg").string(), mesh.number_of_faces());

    LS::Mesh_refinement_options refinement;
    refinement.refine_borders = refine;
    auto segments = mesh.add_property_map<Surface_mesh::Face_index, std::size_t>("f:segment", 0).first;
    const std::size_t K_user =
        LS::segment_mesh(mesh, segments,
                         LP::combine(LP::number_of_samples(4000), LP::random_seed(psb::model_seed(2, 1)),
                                     LP::mesh_refinement_options(refinement)));
    std::vector<int> user;
    for (auto f : mesh.faces()) user.push_back(static_cast<int>(segments[f]));
    mesh.remove_property_map(segments);
    CHECK(K_user > 1);
    CHECK(runner == user);

    // Under a corruption the points are no longer on the faces: the point pipeline runs on them.
    std::size_t corrupted_rows = 0;
    for (const auto& row : r.rows)
      if (row.method == "lcch" && row.corruption == "noise:0.5") {
        ++corrupted_rows;
        CHECK(row.error.empty());
        CHECK(row.points == 4000);
      }
    CHECK(corrupted_rows == 1);
  }
}

TEST_CASE("human_points: a point method that copies a human, through the sampling and the transfer",
          "[psb_runner][human_points]") {
  // Model 1 of a benchmark folder of its own: the cube, with three human segmentations.
  const fs::path dir = fresh_dir("human_points");
  fs::create_directories(dir / "off");
  fs::create_directories(dir / "seg" / "1");
  const psb::Mesh mesh = cube();
  {
    std::ofstream off(dir / "off" / "1.off");
    off << "OFF\n" << mesh.vertices.size() << " " << mesh.faces.size() << " 0\n";
    for (const auto& v : mesh.vertices) off << v[0] << " " << v[1] << " " << v[2] << "\n";
    for (const auto& f : mesh.faces) off << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  }
  const std::vector<std::vector<int>> humans = {{0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2},
                                                {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1},
                                                {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1}};
  for (std::size_t k = 0; k < humans.size(); ++k)
    psb::write_seg((dir / "seg" / "1" / ("1_" + std::to_string(k) + ".seg")).string(), humans[k]);
  const psb::ModelData data = psb::load_model(dir.string(), 1);
  REQUIRE(data.humans.size() == 3);

  // Every face sampled: the transfer gives each human back, so the row is the mean of the humans'
  // scores as methods, against all three humans, their own segmentation included. A copy agrees
  // with itself, so that is 2/3 of the humans' mutual figures (the Human row, which leaves the
  // pair of a human with itself out).
  const psb::Samples dense = psb::sample_uniform(mesh, 3000, 5);
  REQUIRE(std::set<int>(dense.faces.begin(), dense.faces.end()).size() == 12);
  std::vector<int> first;
  const psb::ModelScores through = psb::score_humans_through_points(data, dense, &first);
  const psb::ModelScores own = psb::score_humans(data);
  REQUIRE(own.ri > 0.0);
  REQUIRE(own.gce > 0.0);
  double ri = 0, gce = 0, lce = 0, hd = 0;
  for (const auto& h : humans) {
    const psb::ModelScores m = psb::score_against_humans(data, h);
    ri += m.ri / 3.0;
    gce += m.gce / 3.0;
    lce += m.lce / 3.0;
    hd += m.hd / 3.0;
  }
  CHECK(first == humans[0]);
  CHECK(through.comparisons == 9);
  CHECK(through.ri == Approx(ri));
  CHECK(through.gce == Approx(gce));
  CHECK(through.lce == Approx(lce));
  CHECK(through.hd == Approx(hd));
  CHECK(through.ri == Approx(own.ri * 2.0 / 3.0));
  CHECK(through.gce == Approx(own.gce * 2.0 / 3.0));
  CHECK(through.num_segments == Approx(own.num_segments));

  // One sample, on face 5: every face takes its label, each copy is one segment, so the row is
  // one segment's scores.
  psb::Samples one;
  one.points = {{0.5, 0.5, 0.5}};
  one.faces = {5};
  const psb::ModelScores single = psb::score_humans_through_points(data, one, &first);
  CHECK(first == std::vector<int>(12, humans[0][5]));
  const psb::ModelScores whole = psb::score_against_humans(data, std::vector<int>(12, 0));
  CHECK(single.ri == Approx(whole.ri));
  CHECK(single.hd == Approx(whole.hd));
  CHECK(single.num_segments == 1);
  CHECK(single.ri > through.ri);

  psb::ModelData none = data;
  none.humans.clear();
  CHECK_THROWS_AS(psb::score_humans_through_points(none, dense), std::invalid_argument);

  // Through the runner: a row of its own, scored as above, and the first human's copy as .seg.
  struct Case {
    const char* points;
    double ri;
    std::vector<int> seg;
  };
  for (const Case& c : {Case{"3000", ri, humans[0]}, Case{"1", whole.ri, {}}}) {
    std::ostringstream log;
    const psb::Run_result r = psb::run_benchmark(
        psb::parse_arguments({"--data", dir.string(), "--out", (dir / "out").string(), "--models", "1", "--points",
                              c.points, "--methods", "human_points,one_segment", "--progress", "none"}),
        log);
    INFO(log.str() << " points " << c.points);
    CHECK(r.failures == 0);
    bool found = false;
    for (const auto& row : r.rows)
      if (row.method == "human_points") {
        found = true;
        CHECK(row.error.empty());
        CHECK(row.scores.ri == Approx(c.ri));
        CHECK(row.scores.comparisons == 9);
        CHECK_FALSE(row.total_time.has_value());  // not a method: no time
      }
    CHECK(found);
    const std::vector<int> seg = psb::read_seg((dir / "out" / "human_points" / "1.seg").string(), 12);
    if (!c.seg.empty())
      CHECK(seg == c.seg);
    else
      CHECK(std::set<int>(seg.begin(), seg.end()).size() == 1);
  }
}

TEST_CASE("borders: AUC by ranks, ties count half, none without both kinds", "[psb_runner][borders]") {
  CHECK(psb::rank_auc({1, 2, 3, 4}, {0, 0, 1, 1}) == 1.0);
  CHECK(psb::rank_auc({4, 3, 2, 1}, {0, 0, 1, 1}) == 0.0);
  // 0.35 is above 0.1 and below 0.4, 0.8 above both: 3 of the 4 pairs.
  CHECK(psb::rank_auc({0.1, 0.4, 0.35, 0.8}, {0, 0, 1, 1}) == Approx(0.75));
  CHECK(psb::rank_auc({1, 1}, {1, 0}) == Approx(0.5));
  // A tie between a positive and one of two negatives: (1 + 0.5) / 2.
  CHECK(psb::rank_auc({2, 1, 2}, {1, 0, 0}) == Approx(0.75));
  CHECK(std::isnan(psb::rank_auc({1, 2}, {1, 1})));
  CHECK_THROWS_AS(psb::rank_auc({1, 2}, {1}), std::invalid_argument);
}

TEST_CASE("borders: the humans' separation of each pair by majority labels", "[psb_runner][borders]") {
  const std::vector<std::size_t> labels = {0, 0, 1, 1, 2, 2, 2};
  // Human 1 joins segments 0 and 1; human 2 joins 1 and 2 (segment 2's majority is 2: two of three).
  const std::vector<std::vector<int>> humans = {{5, 5, 5, 5, 7, 7, 7}, {1, 1, 2, 2, 2, 2, 9}};
  std::vector<psb::Border_pair> pairs(3);
  pairs[0].a = 0, pairs[0].b = 1;
  pairs[1].a = 1, pairs[1].b = 2;
  pairs[2].a = 0, pairs[2].b = 2;
  psb::set_separation(pairs, labels, humans);
  CHECK(pairs[0].separated == 0.5);
  CHECK(pairs[1].separated == 0.5);
  CHECK(pairs[2].separated == 1.0);
  psb::set_separation(pairs, labels, {});
  CHECK(std::isnan(pairs[0].separated));
  CHECK_THROWS_AS(psb::set_separation(pairs, labels, {{1, 2}}), std::invalid_argument);
}

TEST_CASE("borders: the logistic fit weighs the informative column, held out by folds", "[psb_runner][borders]") {
  // y follows the first column up to a band of overlap; the second column is unrelated.
  const int n = 400;
  Eigen::MatrixXd x(n, 2);
  std::vector<char> y(n);
  std::vector<int> fold(n);
  std::uint64_t state = 7;
  for (int r = 0; r < n; ++r) {
    const double u = double(psb::splitmix64(state) >> 11) / 9007199254740992.0;
    const double v = double(psb::splitmix64(state) >> 11) / 9007199254740992.0;
    x(r, 0) = 10. * u;
    x(r, 1) = v;
    y[r] = x(r, 0) + 2. * (v - 0.5) > 5. ? 1 : 0;  // v also blurs the boundary, a little
    fold[r] = r % 5;
  }
  const psb::Logistic_model m = psb::fit_logistic(x, y);
  CHECK(m.weight[0] > 0.);
  CHECK(std::abs(m.weight[0]) > 3. * std::abs(m.weight[1]));
  const std::vector<double> held_out = psb::cross_validated_logistic(x, y, fold, 5);
  CHECK(psb::rank_auc(held_out, y) > 0.95);
  // The unrelated column alone ranks no better than chance, give or take.
  const std::vector<double> noise = psb::cross_validated_logistic(x.col(1), y, fold, 5);
  CHECK(psb::rank_auc(held_out, y) > psb::rank_auc(noise, y) + 0.2);
}

TEST_CASE("borders: the measures of a pair are stage 5's, and its rule decides as the merging does",
          "[psb_runner][borders]") {
  using K = CGAL::Simple_cartesian<double>;
  namespace LS = CGAL::LCCH_segmentation;
  const LS::Weak_cut_merging_options defaults;
  int merged = 0, kept = 0;
  const std::size_t stride = LS::Sdf_options().sample_stride;
  // One pair, as sampled or, with `escaped`, with the rays of every point of its first segment
  // escaped, as on a one-sided view; `check` takes each pair both ways.
  const auto check_pair = [&](const psb::Border_inputs& in, const std::vector<std::size_t>& labels, int shape,
                              bool escaped) {
    std::vector<double> sdf = in.sdf;
    if (escaped)
      for (std::size_t i = 0; i < labels.size(); ++i)
        if (labels[i] == 0) sdf[i] = LS::no_sdf_value;
    const std::vector<psb::Border_pair> pairs =
        psb::border_pairs(in.points, in.graph, in.features, sdf, labels, defaults, stride);
    REQUIRE(pairs.size() == 1);
    const psb::Border_pair& p = pairs[0];
    const std::size_t first = std::size_t(std::count(labels.begin(), labels.end(), std::size_t(0)));
    CHECK(p.smaller == std::min(first, labels.size() - first));
    CHECK(p.part_score == Approx(p.score * std::sqrt(double(p.smaller) / double(labels.size()))));
    CHECK(p.mean_weight > 0.);
    CHECK(p.mean_weight <= 1.);
    CHECK(p.sdf_ratio >= 1.);
    // A segment without a median thickness is alike to any.
    if (escaped) CHECK(p.sdf_ratio == 1.);
    const std::vector<std::size_t> after =
        LS::merge_across_weak_cuts(in.graph, in.features, labels, sdf, defaults, stride);
    const bool one = std::set<std::size_t>(after.begin(), after.end()).size() == 1;
    INFO("shape " << shape << (escaped ? ", rays escaped" : "") << ": score " << p.score << ", part score "
                  << p.part_score << ", mean weight " << p.mean_weight << ", SDF ratio " << p.sdf_ratio);
    CHECK(psb::merges_as_a_pair(p, defaults) == one);
    (one ? merged : kept) += 1;
  };
  const auto check = [&](LS::Sample_shape shape, auto in_first) {
    const LS::Labeled_point_cloud<K> cloud = LS::generate_sample_shape<K>(shape, 4000, 5);
    std::vector<CGAL::LCCH_segmentation::internal::Point> points;
    for (const auto& p : cloud.points) points.emplace_back(p.x(), p.y(), p.z());
    std::vector<std::size_t> labels(points.size());
    for (std::size_t i = 0; i < labels.size(); ++i) labels[i] = in_first(cloud, i) ? 0 : 1;
    const psb::Border_inputs in = psb::border_inputs(points);
    check_pair(in, labels, int(shape), false);
    check_pair(in, labels, int(shape), true);
  };
  // A snowman's head against the rest: a concave crease. A sphere's cap: a smooth border.
  check(LS::Sample_shape::snowman, [](const auto& c, std::size_t i) { return c.labels[i] == 2; });
  check(LS::Sample_shape::snowman, [](const auto& c, std::size_t i) { return c.labels[i] == 0; });
  // Above a share t of the height: a hemisphere (t = 0.5) and a cap of a fifth of the height.
  const auto above = [](double t) {
    return [t](const auto& c, std::size_t i) {
      double low = c.points[0].z(), high = low;
      for (const auto& q : c.points) low = std::min(low, q.z()), high = std::max(high, q.z());
      return c.points[i].z() > low + t * (high - low);
    };
  };
  check(LS::Sample_shape::sphere, above(0.5));
  check(LS::Sample_shape::sphere, above(0.8));
  check(LS::Sample_shape::dumbbell, [](const auto& c, std::size_t i) { return c.points[i].x() > 0.; });
  CHECK(merged > 0);
  CHECK(kept > 0);
}

TEST_CASE("borders: on a model, every border of a human's own segmentation is drawn by that human",
          "[psb_runner][borders][data]") {
  const std::string data = psb_data_or_skip();
  if (data.empty()) return;
  const int model = 181;  // a hand: fingers and palm
  const psb::ModelData d = psb::load_model(data, model);
  REQUIRE(d.humans.size() > 1);
  const fs::path dir = fresh_dir("borders");
  psb::write_seg((dir / "181.seg").string(), d.humans[0].labels);
  const psb::Model_borders b = psb::model_borders(data, dir.string(), model, 5000, 1);
  CHECK(b.category == "Hand");
  REQUIRE(b.pairs.size() >= 4);
  // The segments are the human's, each once, by their ids in the file.
  const std::set<int> human_ids(d.humans[0].labels.begin(), d.humans[0].labels.end());
  CHECK(std::set<int>(b.segment_id.begin(), b.segment_id.end()).size() == b.segment_id.size());
  for (int id : b.segment_id) CHECK(human_ids.count(id) == 1);
  for (const auto& p : b.pairs) {
    INFO("segments " << p.a << ", " << p.b);
    REQUIRE(p.a < b.segment_id.size());
    REQUIRE(p.b < b.segment_id.size());
    CHECK(p.separated >= 1. / double(d.humans.size()));  // the first human separates them
    CHECK(p.score > 0.);
    CHECK(p.edges >= 10.);
  }
  CHECK_THROWS_AS(psb::model_borders(data, (dir / "none").string(), model, 5000, 1), std::runtime_error);
}

TEST_CASE("end to end: the mean number of segments over the Princeton models rises with the granularity",
          "[psb_runner][data][granularity]") {
  const std::string data = psb_data_or_skip();
  if (data.empty()) return;
  std::string first_of_each;
  for (const auto& c : psb::categories()) first_of_each += (first_of_each.empty() ? "" : ",") + std::to_string(c.first);
  const fs::path out = fresh_dir("granularity");
  const auto mean_segments = [&](const std::string& granularity) {
    std::ostringstream log;
    const psb::Run_result r = psb::run_benchmark(
        psb::parse_arguments({"--data", data, "--out", (out / granularity).string(), "--models", first_of_each,
                              "--points", "8000", "--methods", "lcch", "--threads", "2", "--progress", "none",
                              "--param", "granularity=" + granularity}),
        log);
    INFO(log.str());
    REQUIRE(r.failures == 0);
    double sum = 0;
    std::size_t count = 0;
    for (const auto& row : r.rows)
      if (row.method == "lcch") {
        sum += row.scores.num_segments;
        ++count;
      }
    REQUIRE(count == 19);
    return sum / double(count);
  };
  const double coarse = mean_segments("0"), middle = mean_segments("0.5"), fine = mean_segments("1");
  INFO("mean segments " << coarse << ", " << middle << ", " << fine << " at granularity 0, 0.5, 1");
  CHECK(coarse < middle);
  CHECK(middle < fine);
}

TEST_CASE("a Princeton model moved by 1e6: the stages chained by hand give segment_point_set()'s labels",
          "[psb_runner][data][api]") {
  const std::string data = psb_data_or_skip();
  if (data.empty()) return;
  using K = CGAL::Simple_cartesian<double>;
  namespace LS = CGAL::LCCH_segmentation;
  const psb::ModelData d = psb::load_model(data, 1);
  const psb::Samples samples = psb::sample_uniform(d.mesh, 20000, psb::model_seed(1, 1));
  const std::vector<psb::Point3> normals = psb::sample_face_normals(d.mesh, samples);
  const auto segment_both = [&](double offset, std::vector<std::size_t>& by_hand) {
    CGAL::Point_set_3<K::Point_3> points;
    points.add_normal_map();
    for (std::size_t i = 0; i < samples.size(); ++i)
      points.insert(K::Point_3(samples.points[i][0] + offset, samples.points[i][1] - offset,
                               samples.points[i][2] + 0.5 * offset),
                    K::Vector_3(normals[i][0], normals[i][1], normals[i][2]));
    std::vector<std::size_t> whole(points.size());
    LS::segment_point_set(points, CGAL::make_property_map(whole));
    by_hand = segment_stage_by_stage(points);
    return whole;
  };
  std::vector<std::size_t> by_hand, by_hand_here;
  const std::vector<std::size_t> whole = segment_both(1e6, by_hand);
  CHECK(by_hand == whole);
  // Moved by 1e6 the coordinates lose about 20 bits; the parts stay those of the model at home.
  const std::vector<std::size_t> here = segment_both(0., by_hand_here);
  CHECK(by_hand_here == here);
  INFO("Rand index between the model moved and at home: " << LS::rand_index(whole, here));
  CHECK(LS::rand_index(whole, here) > 0.95);
}

TEST_CASE("end to end: one model per category, one_segment on all, cgal_sdf on three", "[psb_runner][data]") {
  const std::string data = psb_data_or_skip();
  if (data.empty()) return;
  const auto t0 = std::chrono::steady_clock::now();
  std::string first_of_each;
  for (const auto& c : psb::categories()) first_of_each += (first_of_each.empty() ? "" : ",") + std::to_string(c.first);
  const fs::path out = fresh_dir("e2e");

  // Run A: the 19 models, one_segment, in parallel. Run B: three small meshes with cgal_sdf.
  std::ostringstream log_a, log_b;
  psb::Runner_options a = psb::parse_arguments({"--data", data, "--out", (out / "a").string(), "--models",
                                                first_of_each, "--points", "2000", "--methods", "one_segment",
                                                "--threads", "2", "--progress", "lines"});
  const psb::Run_result ra = psb::run_benchmark(a, log_a);
  psb::Runner_options b = psb::parse_arguments({"--data", data, "--out", (out / "b").string(), "--models",
                                                "341,241,1", "--points", "2000", "--methods", "cgal_sdf,one_segment",
                                                "--threads", "2", "--progress", "lines"});
  const psb::Run_result rb = psb::run_benchmark(b, log_b);
  INFO(log_a.str() << log_b.str());

  REQUIRE(ra.models.size() == 19);
  CHECK(ra.failures == 0);
  CHECK(rb.failures == 0);
  REQUIRE(ra.rows.size() == 19 * 2);  // Human + one_segment per model
  REQUIRE(rb.rows.size() == 3 * 3);
  // One progress line per model when stderr is not a terminal.
  const std::string lines_a = log_a.str();  // one string: begin() and end() of two copies would not pair
  CHECK(std::count(lines_a.begin(), lines_a.end(), '\n') >= 19);

  // Every .seg file is there, has one label per face, every face labelled.
  const auto check_segs = [&](const fs::path& dir, const psb::Run_result& r, const std::string& method) {
    for (int id : r.models) {
      const psb::Mesh mesh = psb::read_off(psb::off_path(data, id));
      const fs::path seg = dir / method / (std::to_string(id) + ".seg");
      INFO(seg);
      REQUIRE(fs::exists(seg));
      const std::vector<int> labels = psb::read_seg(seg.string(), mesh.faces.size());  // throws on a wrong count
      for (int l : labels) REQUIRE(l >= 0);
      if (method == "one_segment") CHECK(*std::max_element(labels.begin(), labels.end()) == 0);
    }
  };
  check_segs(out / "a", ra, "one_segment");
  check_segs(out / "b", rb, "cgal_sdf");
  check_segs(out / "b", rb, "one_segment");

  for (const auto& r : ra.rows) {
    INFO(r.model << " " << r.method);
    CHECK(r.error.empty());
    CHECK(r.scores.comparisons > 0);
    if (r.method == "one_segment") {
      CHECK(r.scores.num_segments == 1);
      CHECK_FALSE(r.scores.cd.has_value());  // no cut
      CHECK(r.points == 2000);
      CHECK(r.total_time.has_value());
      CHECK(r.peak_rss_mb.value_or(0) > 0);
    }
  }
  for (const auto& r : rb.rows)
    if (r.method == "cgal_sdf") {
      INFO(r.model);
      CHECK(r.scores.num_segments > 1);
      CHECK(r.scores.cd.has_value());
      // The row scores the .seg file it wrote.
      const psb::ModelData d = psb::load_model(data, r.model);
      const psb::ModelScores direct = psb::score_against_humans(
          d, psb::read_seg((out / "b" / "cgal_sdf" / (std::to_string(r.model) + ".seg")).string(), d.mesh.faces.size()));
      CHECK(direct.ri == Approx(r.scores.ri));
      CHECK(direct.hd == Approx(r.scores.hd));
      CHECK(*direct.cd == Approx(*r.scores.cd));
    }

  // The same model and seed give the same samples, hence the same one_segment scores, in both runs.
  for (const auto& x : ra.rows)
    for (const auto& y : rb.rows)
      if (x.model == y.model && x.method == y.method) CHECK(x.scores.ri == y.scores.ri);

  // Files of a whole run; a merge of both runs has every method.
  for (const auto& dir : {out / "a", out / "b"})
    for (const char* f : {"results.csv", "summary.md", "fig10.png", "chart_ri.png"}) CHECK(fs::exists(dir / f));
  CHECK(psb::read_results_csv((out / "a" / "results.csv").string()).size() == ra.rows.size());
  const psb::Merge_result m = psb::run_merge(
      psb::parse_arguments({"--merge", (out / "a").string(), (out / "b").string(), "--out", (out / "m").string()}),
      log_a);
  CHECK(m.rows.size() == 19 * 2 + 3);  // b's Human and one_segment rows repeat a's
  CHECK(m.duplicates == 6);
  CHECK(psb::method_order(m.rows) == std::vector<std::string>{"Human", "one_segment", "cgal_sdf"});

  // A shard writes only its share and its own CSV.
  psb::Runner_options s = a;
  s.shard = {1, 4};
  s.out_dir = (out / "s").string();
  const psb::Run_result rs = psb::run_benchmark(s, log_a);
  CHECK(rs.models == psb::shard_models(ra.models, {1, 4}));
  CHECK(fs::exists(out / "s" / "results.shard-1-of-4.csv"));
  CHECK_FALSE(fs::exists(out / "s" / "summary.md"));

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "test_psb_runner end to end: " << seconds << " s\n";
}

// ------------------------------------------------------------------------------------------
// Corruptions (psb_benchmark --corrupt)
// ------------------------------------------------------------------------------------------

namespace {

// The box [0,sx] x [0,sy] x [0,sz], each side an n x n grid of quads cut in two triangles,
// oriented outward; vertices shared, so the mesh is one closed surface. Side s (0..5: -x, +x,
// -y, +y, -z, +z) holds the faces [2 n^2 s, 2 n^2 (s + 1)).
psb::Mesh grid_box(int n, double sx, double sy, double sz) {
  psb::Mesh m;
  std::map<std::array<int, 3>, int> index;
  const double size[3] = {sx, sy, sz};
  const auto vertex = [&](std::array<int, 3> g) {
    const auto it = index.find(g);
    if (it != index.end()) return it->second;
    const int v = static_cast<int>(m.vertices.size());
    m.vertices.push_back({size[0] * g[0] / n, size[1] * g[1] / n, size[2] * g[2] / n});
    index[g] = v;
    return v;
  };
  for (int a = 0; a < 3; ++a)
    for (int high = 0; high < 2; ++high) {
      // (u, v) with e_u x e_v = e_a on the high side, swapped on the low one: outward normals.
      const int u = high ? (a + 1) % 3 : (a + 2) % 3, w = high ? (a + 2) % 3 : (a + 1) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const auto corner = [&](int di, int dj) {
            std::array<int, 3> g{};
            g[a] = high ? n : 0;
            g[u] = i + di;
            g[w] = j + dj;
            return vertex(g);
          };
          const int c00 = corner(0, 0), c10 = corner(1, 0), c11 = corner(1, 1), c01 = corner(0, 1);
          m.faces.push_back({c00, c10, c11});
          m.faces.push_back({c00, c11, c01});
        }
    }
  return m;
}

// A benchmark folder of boxes: models 1, 2 and 3 (proportions 1:1:1, 2:1:1, 1:1:3), each with
// two human segmentations: by side, and lower half against upper half.
fs::path box_dataset(const std::string& name) {
  const fs::path dir = fresh_dir(name);
  fs::create_directories(dir / "off");
  const double sizes[3][3] = {{1, 1, 1}, {2, 1, 1}, {1, 1, 3}};
  for (int id = 1; id <= 3; ++id) {
    const psb::Mesh m = grid_box(8, sizes[id - 1][0], sizes[id - 1][1], sizes[id - 1][2]);
    std::ofstream off(dir / "off" / (std::to_string(id) + ".off"));
    off << "OFF\n" << m.vertices.size() << ' ' << m.faces.size() << " 0\n";
    for (const auto& v : m.vertices) off << v[0] << ' ' << v[1] << ' ' << v[2] << '\n';
    for (const auto& f : m.faces) off << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
    const fs::path seg = dir / "seg" / std::to_string(id);
    fs::create_directories(seg);
    std::vector<int> by_side(m.faces.size()), by_height(m.faces.size());
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
      by_side[f] = static_cast<int>(f / 128);
      by_height[f] = psb::face_centroid(m, f)[2] < sizes[id - 1][2] / 2 ? 0 : 1;
    }
    psb::write_seg((seg / (std::to_string(id) + "_0.seg")).string(), by_side);
    psb::write_seg((seg / (std::to_string(id) + "_1.seg")).string(), by_height);
  }
  return dir;
}

psb::Corrupted_samples corrupt_by(const psb::Mesh& m, const psb::Samples& clean, const std::string& condition,
                                  std::uint64_t seed = 1, int model = 1) {
  return psb::corrupt(m, clean, psb::parse_corruption(condition), seed, model);
}

double dot(const psb::Point3& a, const psb::Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The message of the std::invalid_argument that parsing `text` throws ("" when none).
std::string corrupt_error(const std::string& text) {
  try {
    psb::parse_corruption_list(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("corrupt: the modes, their composition by '+', and clear errors", "[psb_runner][corrupt][options]") {
  const std::vector<psb::Corruption> list = psb::parse_corruption_list("noise:0.5, noise:1.0,ramp:10,holes:8,"
                                                                       "holes:8:0.1,stray:0.01,onesided,onesided+noise:1");
  std::vector<std::string> names;
  for (const auto& c : list) names.push_back(psb::corruption_name(c));
  CHECK(names == std::vector<std::string>{"noise:0.5", "noise:1", "ramp:10", "holes:8", "holes:8:0.1", "stray:0.01",
                                          "onesided", "onesided+noise:1"});
  REQUIRE(list[7].steps.size() == 2);
  CHECK(list[7].steps[0].kind == psb::Corruption_kind::onesided);
  CHECK(list[7].steps[1].kind == psb::Corruption_kind::noise);
  CHECK(list[7].steps[1].amount == 1);
  CHECK(list[4].steps[0].radius == 0.1);
  CHECK(list[3].steps[0].radius == 0.05);
  CHECK(list[6].restricts_faces());
  CHECK(list[7].restricts_faces());
  CHECK_FALSE(list[0].restricts_faces());

  CHECK_THAT(corrupt_error("blur:1"), Catch::Contains("unknown mode 'blur'") && Catch::Contains("noise:S") &&
                                          Catch::Contains("onesided"));
  CHECK_THAT(corrupt_error("noise"), Catch::Contains("noise needs a value"));
  CHECK_THAT(corrupt_error("noise:abc"), Catch::Contains("'abc' is not a number"));
  CHECK_THAT(corrupt_error("noise:1x"), Catch::Contains("not a number"));
  CHECK_THAT(corrupt_error("noise:nan"), Catch::Contains("not a number"));
  CHECK_THAT(corrupt_error("noise:-1"), Catch::Contains("positive"));
  CHECK_THAT(corrupt_error("noise:1:2"), Catch::Contains("too many values"));
  CHECK_THAT(corrupt_error("ramp:0.5"), Catch::Contains("at least 1"));
  CHECK_THAT(corrupt_error("holes:2.5"), Catch::Contains("whole number"));
  CHECK_THAT(corrupt_error("holes:0"), Catch::Contains("whole number"));
  CHECK_THAT(corrupt_error("holes:8:0"), Catch::Contains("radius"));
  CHECK_THAT(corrupt_error("holes:8:2"), Catch::Contains("radius"));
  CHECK_THAT(corrupt_error("stray:0"), Catch::Contains("stray share"));
  CHECK_THAT(corrupt_error("stray:5"), Catch::Contains("stray share"));
  CHECK_THAT(corrupt_error("onesided:1"), Catch::Contains("takes no value"));
  CHECK_THAT(corrupt_error("onesided++noise:1"), Catch::Contains("empty step"));
  CHECK_THAT(corrupt_error("noise:1+"), Catch::Contains("empty step"));
  CHECK_THAT(corrupt_error(" , "), Catch::Contains("empty list"));

  // On the command line: repeatable, appended in order, a condition given twice is an error.
  using V = std::vector<std::string>;
  const psb::Runner_options o =
      psb::parse_arguments(V{"--data", "D", "--out", "O", "--corrupt", "noise:1,onesided", "--corrupt", "ramp:10"});
  REQUIRE(o.corruptions.size() == 3);
  CHECK(psb::corruption_name(o.corruptions[2]) == "ramp:10");
  CHECK(psb::parse_arguments(V{"--data", "D", "--out", "O"}).corruptions.empty());
  CHECK_THROWS_AS(psb::parse_arguments(V{"--data", "D", "--out", "O", "--corrupt", "noise:1,noise:1.0"}),
                  std::invalid_argument);
  CHECK_THROWS_AS(psb::parse_arguments(V{"--data", "D", "--out", "O", "--corrupt", "fog"}), std::invalid_argument);
  CHECK_THROWS_AS(psb::parse_arguments(V{"--data", "D", "--out", "O", "--corrupt"}), std::invalid_argument);
}

TEST_CASE("corrupt: the spacing is the median distance to the nearest other sample", "[psb_runner][corrupt]") {
  // A grid of step 0.25: every point's nearest other point is 0.25 away.
  std::vector<psb::Point3> grid;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 3; ++k) grid.push_back({0.25 * i, 0.25 * j, 0.25 * k});
  CHECK(psb::median_spacing(grid) == Approx(0.25).epsilon(1e-12));
  // Random points: the same as a brute-force search (the mean of the two middle values of an
  // even count).
  psb::Random_generator rng(3);
  std::vector<psb::Point3> cloud(1000);
  for (auto& p : cloud) p = {rng.uniform(), rng.uniform(), 0.1 * rng.uniform()};
  std::vector<double> nearest;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    double best = 1e300;
    for (std::size_t j = 0; j < cloud.size(); ++j)
      if (j != i) best = std::min(best, psb::distance(cloud[i], cloud[j]));
    nearest.push_back(best);
  }
  std::sort(nearest.begin(), nearest.end());
  CHECK(psb::median_spacing(cloud) == Approx(0.5 * (nearest[499] + nearest[500])).epsilon(1e-12));
  // An exact duplicate is another sample at distance 0, not the point itself.
  CHECK(psb::median_spacing({{0, 0, 0}, {0, 0, 0}, {1, 0, 0}}) == 0);
  CHECK(psb::median_spacing({{0, 0, 0}, {2, 0, 0}}) == 2);
  CHECK_THROWS_AS(psb::median_spacing({{0, 0, 0}}), std::invalid_argument);
}

TEST_CASE("corrupt: noise:S moves every coordinate by a Gaussian of S spacings", "[psb_runner][corrupt]") {
  const psb::Mesh m = grid_box(8, 1, 1, 1);
  const psb::Samples clean = psb::sample_uniform(m, 20000, 5);
  const double spacing = psb::median_spacing(clean.points);
  const psb::Corrupted_samples half = corrupt_by(m, clean, "noise:0.5"), one = corrupt_by(m, clean, "noise:1");
  REQUIRE(half.samples.size() == clean.size());
  REQUIRE(one.samples.size() == clean.size());
  CHECK(half.samples.faces == clean.faces);
  // m = 3n deviates; with the mean known (0), sum x^2 / m estimates sigma^2 with a relative
  // standard deviation of sqrt(2 / m) (0.6 % here): 5 of them is the tolerance.
  const double sigma = 0.5 * spacing, m3 = 3.0 * static_cast<double>(clean.size());
  double sum = 0, sum2 = 0;
  for (std::size_t i = 0; i < clean.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const double x = half.samples.points[i][k] - clean.points[i][k];
      sum += x;
      sum2 += x * x;
      // noise:1 draws the same deviates, twice as far.
      REQUIRE(one.samples.points[i][k] - clean.points[i][k] == Approx(2 * x).epsilon(1e-6).margin(1e-12));
    }
  const double variance_ratio = sum2 / m3 / (sigma * sigma);
  INFO("spacing " << spacing << ", measured sigma / requested " << std::sqrt(variance_ratio));
  CHECK(std::abs(variance_ratio - 1) < 5 * std::sqrt(2 / m3));
  CHECK(std::abs(sum / m3) < 5 * sigma / std::sqrt(m3));
  // At 20,000 points on this box (area 6, diagonal sqrt 3), about 0.5 / sqrt(n / area) apart.
  CHECK(spacing > 0.3 * std::sqrt(6.0 / 20000));
  CHECK(spacing < 0.8 * std::sqrt(6.0 / 20000));
}

TEST_CASE("corrupt: the ramp keeps a point with probability falling linearly from 1 to 1/R",
          "[psb_runner][corrupt]") {
  const psb::Mesh m = grid_box(8, 2, 1, 1);
  const psb::Samples clean = psb::sample_uniform(m, 20000, 6);
  const psb::Corrupted_samples c = corrupt_by(m, clean, "ramp:10");
  REQUIRE(c.directions.size() == 1);
  const psb::Point3 d = c.directions[0];
  CHECK(dot(d, d) == Approx(1.0));
  std::vector<double> t(clean.size());
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = dot(clean.points[i], d);
  const double lo = *std::min_element(t.begin(), t.end()), hi = *std::max_element(t.begin(), t.end());
  std::vector<char> kept(clean.size(), 0);
  for (long s : c.source) kept[static_cast<std::size_t>(s)] = 1;
  // In each tenth of the extent, the points kept against the expected sum of probabilities,
  // within 5 binomial standard deviations.
  for (int bin = 0; bin < 10; ++bin) {
    double expected = 0, variance = 0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double u = (t[i] - lo) / (hi - lo);
      if (std::min(9, static_cast<int>(u * 10)) != bin) continue;
      const double p = 1 - 0.9 * u;
      expected += p;
      variance += p * (1 - p);
      count += kept[i];
    }
    INFO("tenth " << bin << ": kept " << count << ", expected " << expected);
    CHECK(std::abs(static_cast<double>(count) - expected) <= 5 * std::sqrt(variance) + 1);
  }
  // Points kept are the clean ones, unmoved, in their order.
  for (std::size_t k = 0; k < c.samples.size(); ++k) {
    REQUIRE(c.samples.points[k] == clean.points[static_cast<std::size_t>(c.source[k])]);
    if (k > 0) REQUIRE(c.source[k] > c.source[k - 1]);
  }
  CHECK(corrupt_by(m, clean, "ramp:1").samples.size() == clean.size());
}

TEST_CASE("corrupt: holes remove every point within F diagonals of N samples, and only those",
          "[psb_runner][corrupt]") {
  const psb::Mesh m = grid_box(8, 1, 1, 3);
  const psb::Samples clean = psb::sample_uniform(m, 20000, 7);
  const psb::Corruption_frame frame = psb::corruption_frame(clean);
  for (const std::string& condition : {std::string("holes:8"), std::string("holes:3:0.2")}) {
    const psb::Corrupted_samples c = corrupt_by(m, clean, condition);
    const psb::Corruption_step step = psb::parse_corruption(condition).steps[0];
    const double r = step.radius * frame.diagonal;
    REQUIRE(c.hole_centres.size() == static_cast<std::size_t>(step.amount));
    std::vector<char> kept(clean.size(), 0);
    for (long s : c.source) kept[static_cast<std::size_t>(s)] = 1;
    std::size_t removed = 0;
    for (std::size_t i = 0; i < clean.size(); ++i) {
      double nearest = 1e300;
      for (const auto& q : c.hole_centres) nearest = std::min(nearest, psb::distance(clean.points[i], q));
      REQUIRE(static_cast<bool>(kept[i]) == (nearest > r));
      removed += !kept[i];
    }
    INFO(condition << ": " << removed << " points removed");
    CHECK(removed > 0);
  }
  // holes:4's centres are holes:8's first four (same generator).
  const auto four = corrupt_by(m, clean, "holes:4").hole_centres, eight = corrupt_by(m, clean, "holes:8").hole_centres;
  CHECK(std::equal(four.begin(), four.end(), eight.begin()));
}

TEST_CASE("corrupt: one-sided keeps the front-facing samples that nothing hides, scores the faces that keep one",
          "[psb_runner][corrupt]") {
  // The box is convex: a sample is seen exactly when its face faces the direction.
  const psb::Mesh box = grid_box(8, 1, 2, 1);
  const psb::Samples clean = psb::sample_uniform(box, 5000, 8);
  const psb::Corrupted_samples c = corrupt_by(box, clean, "onesided");
  REQUIRE(c.directions.size() == 1);
  const psb::Point3 d = c.directions[0];
  std::vector<char> kept(clean.size(), 0), has_sample(box.faces.size(), 0);
  for (long s : c.source) kept[static_cast<std::size_t>(s)] = 1;
  for (int f : c.samples.faces) has_sample[static_cast<std::size_t>(f)] = 1;
  for (std::size_t i = 0; i < clean.size(); ++i)
    REQUIRE(static_cast<bool>(kept[i]) == (dot(psb::face_normal(box, clean.faces[i]), d) > 0));
  CHECK(c.samples.size() > 0);
  CHECK(c.samples.size() < clean.size());
  CHECK(c.scored_faces == has_sample);

  // Two squares facing +z, the small one above the middle of the big one: seen from +z, the big
  // one's samples under the small one are hidden; from -z, nothing faces the view.
  psb::Mesh squares;
  squares.vertices = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {0.5, 0.5, 1}, {1.5, 0.5, 1}, {1.5, 1.5, 1}, {0.5, 1.5, 1}};
  squares.faces = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}};
  const psb::Samples s = psb::sample_uniform(squares, 4000, 9);
  const psb::Corrupted_samples all = psb::corrupt(squares, s, psb::Corruption{}, 1, 1);  // no step: the clean cloud
  const std::vector<char> from_above = psb::visible_from(squares, s, all, {0, 0, 1});
  std::size_t hidden = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto& p = s.points[i];
    const bool under = s.faces[i] < 2 && p[0] > 0.5 && p[0] < 1.5 && p[1] > 0.5 && p[1] < 1.5;
    REQUIRE(static_cast<bool>(from_above[i]) == !under);
    hidden += under;
  }
  CHECK(hidden > 0);
  const std::vector<char> from_below = psb::visible_from(squares, s, all, {0, 0, -1});
  CHECK(std::count(from_below.begin(), from_below.end(), 1) == 0);
}

TEST_CASE("corrupt: stray points have no face, lie in the bounding box, and take no part in the transfer",
          "[psb_runner][corrupt][transfer]") {
  const psb::Mesh m = grid_box(8, 1, 1, 1);
  const psb::Samples clean = psb::sample_uniform(m, 3000, 10);
  const psb::Corrupted_samples c = corrupt_by(m, clean, "stray:0.01");
  REQUIRE(c.samples.size() == 3030);
  const psb::Corruption_frame frame = psb::corruption_frame(clean);
  std::vector<int> labels(c.samples.size());
  for (std::size_t i = 0; i < c.samples.size(); ++i) {
    if (i < clean.size()) {
      REQUIRE(c.samples.points[i] == clean.points[i]);
      REQUIRE(c.samples.faces[i] == clean.faces[i]);
      labels[i] = clean.faces[i] / 128;  // the side
      continue;
    }
    REQUIRE(c.samples.faces[i] == -1);
    REQUIRE(c.source[i] == -1);
    for (int k = 0; k < 3; ++k) {
      REQUIRE(c.samples.points[i][k] >= frame.lo[k]);
      REQUIRE(c.samples.points[i][k] <= frame.hi[k]);
    }
    REQUIRE(dot(c.normals[i], c.normals[i]) == Approx(1.0));
    labels[i] = 999;  // whatever a method says of a stray point, no face hears it
  }
  const std::vector<int> faces = psb::transfer_surface_labels_to_faces(m, c.samples, labels);
  const std::vector<int> clean_faces =
      psb::transfer_labels_to_faces(m, clean, std::vector<int>(labels.begin(), labels.begin() + 3000));
  CHECK(faces == clean_faces);
  CHECK(std::find(faces.begin(), faces.end(), 999) == faces.end());
  CHECK_THROWS_AS(psb::transfer_labels_to_faces(m, c.samples, labels), std::invalid_argument);
}

TEST_CASE("corrupt: steps compose in the order given, each with its own deterministic generator",
          "[psb_runner][corrupt]") {
  const psb::Mesh m = grid_box(8, 1, 1, 2);
  const psb::Samples clean = psb::sample_uniform(m, 4000, 11);
  // ramp:10+holes:8 is the ramp, then the holes in what the ramp left.
  const psb::Corrupted_samples both = corrupt_by(m, clean, "ramp:10+holes:8");
  psb::Corrupted_samples by_hand = psb::corrupt(m, clean, psb::Corruption{}, 1, 1);
  psb::Random_generator ramp(psb::corruption_step_seed(1, 1, psb::Corruption_kind::ramp, 0));
  psb::apply_ramp(by_hand, 10, ramp);
  psb::Random_generator holes(psb::corruption_step_seed(1, 1, psb::Corruption_kind::holes, 0));
  psb::apply_holes(by_hand, 8, 0.05 * psb::corruption_frame(clean).diagonal, holes);
  CHECK(both.samples.points == by_hand.samples.points);
  CHECK(both.source == by_hand.source);

  // Stray points after the view are a share of what it kept; before it, of the whole cloud, and
  // the view keeps them (a scanner's outliers are in its view). The view is the same in both.
  const psb::Corrupted_samples view = corrupt_by(m, clean, "onesided");
  const psb::Corrupted_samples view_then_stray = corrupt_by(m, clean, "onesided+stray:0.1");
  const psb::Corrupted_samples stray_then_view = corrupt_by(m, clean, "stray:0.1+onesided");
  const auto strays = [](const psb::Corrupted_samples& c) { return std::count(c.source.begin(), c.source.end(), -1L); };
  CHECK(strays(view_then_stray) == std::llround(0.1 * static_cast<double>(view.samples.size())));
  CHECK(strays(stray_then_view) == 400);
  const auto surface = [](const psb::Corrupted_samples& c) {
    std::vector<long> s;
    for (long i : c.source)
      if (i >= 0) s.push_back(i);
    return s;
  };
  CHECK(surface(view_then_stray) == view.source);
  CHECK(surface(stray_then_view) == view.source);
  CHECK(view_then_stray.scored_faces == view.scored_faces);

  // Deterministic: the same (seed, model, condition), the same cloud; another seed or model, another.
  const auto noisy = [&](std::uint64_t seed, int model) {
    return corrupt_by(m, clean, "onesided+noise:1+holes:2", seed, model).samples.points;
  };
  CHECK(noisy(1, 1) == noisy(1, 1));
  CHECK(noisy(1, 1) != noisy(2, 1));
  CHECK(noisy(1, 1) != noisy(1, 2));
  // Two steps of one kind draw from different generators.
  const psb::Corrupted_samples twice = corrupt_by(m, clean, "onesided+onesided");
  REQUIRE(twice.directions.size() == 2);
  CHECK(twice.directions[0] == view.directions[0]);
  CHECK(twice.directions[1] != twice.directions[0]);
}

TEST_CASE("corrupt: a model scored on all its faces as a subset scores as the whole", "[psb_runner][corrupt]") {
  const fs::path data = box_dataset("subset");
  const psb::ModelData d = psb::load_model(data.string(), 2);
  const psb::Face_subset all = psb::face_subset(d, std::vector<char>(d.mesh.faces.size(), 1));
  std::vector<int> labels(d.mesh.faces.size());
  for (std::size_t f = 0; f < labels.size(); ++f) labels[f] = psb::face_centroid(d.mesh, f)[0] < 0.7 ? 0 : 1;
  const psb::ModelScores whole = psb::score_against_humans(d, labels), subset = psb::score_against_humans(d, all, labels);
  CHECK(subset.ri == Approx(whole.ri).epsilon(1e-12));
  CHECK(subset.gce == Approx(whole.gce).epsilon(1e-12));
  CHECK(subset.hd == Approx(whole.hd).epsilon(1e-12));
  REQUIRE(subset.cd.has_value());
  CHECK(*subset.cd == Approx(*whole.cd).epsilon(1e-12));
  CHECK(psb::score_humans(d, all).ri == Approx(psb::score_humans(d).ri).epsilon(1e-12));
  // Half the faces: the scores are those of the mesh made of them.
  std::vector<char> half(d.mesh.faces.size(), 0);
  for (std::size_t f = 0; f < half.size(); f += 2) half[f] = 1;
  const psb::Face_subset some = psb::face_subset(d, half);
  CHECK(some.faces.size() == half.size() / 2);
  CHECK(some.context.num_faces == half.size() / 2);
  CHECK_THROWS_AS(psb::face_subset(d, std::vector<char>(d.mesh.faces.size(), 0)), std::invalid_argument);
  CHECK_THROWS_AS(psb::face_subset(d, std::vector<char>(3, 1)), std::invalid_argument);
}

TEST_CASE("runner --corrupt: rows per condition, one-sided on its faces beside the clean run, the same on any thread count",
          "[psb_runner][corrupt]") {
  const fs::path data = box_dataset("corrupt_runner");
  const auto run = [&](const std::string& out, const std::string& threads) {
    std::ostringstream log;
    const psb::Runner_options o = psb::parse_arguments(
        {"--data", data.string(), "--out", (data / out).string(), "--points", "3000", "--methods",
         "one_segment,human_points", "--corrupt", "onesided,stray:0.05,noise:1,holes:1000:1", "--threads", threads,
         "--progress", "lines"});
    return std::make_pair(o, psb::run_benchmark(o, log));
  };
  const auto run1 = run("t1", "1"), run2 = run("t2", "2");
  const psb::Runner_options& o1 = run1.first;
  const psb::Run_result &r1 = run1.second, &r2 = run2.second;
  REQUIRE(r1.rows.size() == r2.rows.size());
  for (std::size_t i = 0; i < r1.rows.size(); ++i) {
    INFO(r1.rows[i].model << ' ' << r1.rows[i].method << " [" << r1.rows[i].corruption << "]");
    CHECK(r1.rows[i].method == r2.rows[i].method);
    CHECK(r1.rows[i].corruption == r2.rows[i].corruption);
    CHECK(r1.rows[i].scores.ri == r2.rows[i].scores.ri);
    CHECK(r1.rows[i].faces == r2.rows[i].faces);
    CHECK(r1.rows[i].points == r2.rows[i].points);
  }
  // Per model: Human and the two methods clean; each condition for the two methods; the
  // references of onesided for Human and both methods.
  CHECK(r1.rows.size() == 3 * (3 + 4 * 2 + 3));
  const auto row = [&](int model, const std::string& method, const std::string& corruption) {
    for (const auto& r : r1.rows)
      if (r.model == model && r.method == method && r.corruption == corruption) return r;
    FAIL("no row " << model << ' ' << method << " [" << corruption << "]");
    return psb::Result_row{};
  };
  for (int model = 1; model <= 3; ++model) {
    INFO("model " << model);
    const psb::ModelData d = psb::load_model(data.string(), model);
    const psb::Samples clean = psb::sample_uniform(d.mesh, 3000, psb::model_seed(1, model));
    const psb::Corrupted_samples view = corrupt_by(d.mesh, clean, "onesided", 1, model);
    const auto scored = static_cast<std::size_t>(std::count(view.scored_faces.begin(), view.scored_faces.end(), 1));
    CHECK(scored < d.mesh.faces.size());
    for (const char* method : {"one_segment", "human_points"}) {
      CHECK(row(model, method, "onesided").faces == scored);
      CHECK(row(model, method, "onesided").points == view.samples.size());
      CHECK(row(model, method, "clean@onesided").faces == scored);
      CHECK(row(model, method, "stray:0.05").points == 3150);
      CHECK(row(model, method, "holes:1000:1").error == "corruption: holes:1000:1 left no point on the surface");
      CHECK(fs::exists(data / "t1" / "corrupted" / "onesided" / method / (std::to_string(model) + ".seg")));
    }
    CHECK(row(model, "Human", "clean@onesided").faces == scored);
    // Copying a human through the visible samples loses nothing on the faces that have one.
    CHECK(row(model, "human_points", "onesided").scores.ri == row(model, "human_points", "clean@onesided").scores.ri);
    // Stray points are not scored: the samples on the surface are the clean ones.
    CHECK(row(model, "human_points", "stray:0.05").scores.ri == row(model, "human_points", "").scores.ri);
    CHECK(row(model, "human_points", "stray:0.05").scores.gce == row(model, "human_points", "").scores.gce);
  }
  CHECK(r1.failures == 3 * 2);  // holes:1000:1, every point method on every model
  const std::string summary = [&] {
    std::ifstream f(data / "t1" / "summary.md");
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  }();
  CHECK_THAT(summary, Catch::Contains("## Corruptions") && Catch::Contains("| clean | onesided | clean@onesided |") &&
                          Catch::Contains("| 1-RI | one_segment |") &&
                          Catch::Contains("one_segment [holes:1000:1] on model 1"));
  // The clean tables are the clean run's alone: a run without --corrupt has them alike.
  std::ostringstream log;
  psb::Runner_options plain = o1;
  plain.corruptions.clear();
  plain.out_dir = (data / "plain").string();
  const psb::Run_result r0 = psb::run_benchmark(plain, log);
  CHECK(psb::clean_rows(r1.rows).size() == r0.rows.size());
  for (std::size_t i = 0; i < r0.rows.size(); ++i) CHECK(psb::clean_rows(r1.rows)[i].scores.ri == r0.rows[i].scores.ri);
  // A merge keeps every (model, method, corruption).
  const psb::Merge_result merged = psb::run_merge(
      psb::parse_arguments({"--merge", (data / "t1").string(), "--out", (data / "merged").string()}), log);
  CHECK(merged.rows.size() == r1.rows.size());
  CHECK(merged.duplicates == 0);
}

TEST_CASE("runner --corrupt: every point method runs on stray points and on too few points without crashing",
          "[psb_runner][corrupt]") {
  const fs::path data = box_dataset("corrupt_methods");
  std::ostringstream log;
  const psb::Runner_options o = psb::parse_arguments(
      {"--data", data.string(), "--out", (data / "out").string(), "--models", "1", "--points", "2000", "--methods",
       "lcch,cgal_sdf,one_segment,human_points", "--corrupt", "stray:0.05,onesided+stray:0.05", "--progress", "none"});
  const psb::Run_result r = psb::run_benchmark(o, log);
  INFO(log.str());
  CHECK(r.failures == 0);
  std::set<std::string> seen;
  for (const auto& row : r.rows) {
    INFO(row.method << " [" << row.corruption << "]: " << row.error);
    CHECK(row.error.empty());
    CHECK(row.scores.comparisons > 0);
    seen.insert(row.method + " [" + row.corruption + "]");
  }
  // The mesh method sees no corrupted points: a clean row and its reference on the view's faces.
  CHECK(seen.count("lcch [stray:0.05]"));
  CHECK(seen.count("lcch [onesided+stray:0.05]"));
  CHECK(seen.count("cgal_sdf [clean@onesided+stray:0.05]"));
  CHECK_FALSE(seen.count("cgal_sdf [stray:0.05]"));

  // A handful of points, then most of them cut away: whatever a method makes of what is left, the
  // run ends and every row either has scores or says why not.
  const psb::Runner_options few = psb::parse_arguments(
      {"--data", data.string(), "--out", (data / "few").string(), "--models", "1", "--points", "12", "--methods",
       "lcch,one_segment", "--corrupt", "onesided,holes:3:0.3,ramp:1000", "--progress", "none"});
  const psb::Run_result f = psb::run_benchmark(few, log);
  for (const auto& row : f.rows) {
    INFO(row.method << " [" << row.corruption << "]: " << row.error);
    CHECK((row.error.empty() ? row.scores.comparisons > 0 : !row.error.empty()));
  }
}

TEST_CASE("corrupt: on Princeton meshes, the spacing SPEC.md quotes and views hidden in part", "[psb_runner][corrupt][data]") {
  const std::string data = psb_data_or_skip();
  if (data.empty()) return;
  std::size_t hidden_front = 0;
  for (int model : {125, 341, 185}) {
    const psb::ModelData d = psb::load_model(data, model);
    const psb::Samples clean = psb::sample_uniform(d.mesh, 20000, psb::model_seed(1, model));
    const psb::Corruption_frame frame = psb::corruption_frame(clean);
    INFO("model " << model << ": spacing / diagonal " << frame.spacing / frame.diagonal);
    CHECK(frame.spacing / frame.diagonal > 0.0015);
    CHECK(frame.spacing / frame.diagonal < 0.005);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const psb::Corrupted_samples c = corrupt_by(d.mesh, clean, "onesided", seed, model);
      const psb::Point3 v = c.directions[0];
      std::vector<char> kept(clean.size(), 0);
      for (long s : c.source) kept[static_cast<std::size_t>(s)] = 1;
      for (std::size_t i = 0; i < clean.size(); ++i) {
        const bool front = dot(psb::face_normal(d.mesh, clean.faces[i]), v) > 0;
        if (kept[i]) REQUIRE(front);
        else hidden_front += front;
      }
    }
  }
  // Not convex: some samples face the camera and are hidden behind other parts.
  CHECK(hidden_front > 0);
}
