// Tests of the offscreen renderer examples/render/render_png.h: the palette, the PNG writer, the
// size and background of a rendered image, the colour of a labelled sphere (points, with and
// without normals) and of a labelled cube (mesh), determinism, and the errors.
#include <catch2/catch.hpp>

#include "render/render_png.h"

#include <png.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

namespace {

namespace R = lcch_render;
typedef std::array<double, 3> P3;

struct Png {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  R::Rgb at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

// Reads an 8-bit PNG back with libpng (simplified API), as RGB.
bool read_png(const std::string& path, Png& out) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return false;
  image.format = PNG_FORMAT_RGB;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgb.assign(PNG_IMAGE_SIZE(image), 0);
  if (!png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr)) {
    png_image_free(&image);
    return false;
  }
  return true;
}

std::string temp_png(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("lcch_test_render_" + name + ".png")).string();
}

std::vector<char> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Fibonacci sphere: n nearly uniform points of the sphere (center, radius), outward normals.
void sphere(const P3& center, double radius, std::size_t n, std::vector<P3>& points, std::vector<P3>& normals) {
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (std::size_t i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (static_cast<double>(i) + 0.5) / static_cast<double>(n);
    const double r = std::sqrt(1.0 - z * z), a = golden * static_cast<double>(i);
    const P3 nrm = {r * std::cos(a), r * std::sin(a), z};
    normals.push_back(nrm);
    points.push_back({center[0] + radius * nrm[0], center[1] + radius * nrm[1], center[2] + radius * nrm[2]});
  }
}

bool is_white(const R::Rgb& c) { return c.r == 255 && c.g == 255 && c.b == 255; }

// True if `c` is `base` scaled by one factor k in [k_min, 1] (up to rounding), k returned.
bool is_shade_of(const R::Rgb& c, const R::Rgb& base, double k_min, double* k_out = nullptr) {
  const double b[3] = {double(base.r), double(base.g), double(base.b)}, p[3] = {double(c.r), double(c.g), double(c.b)};
  const double k = (b[0] * p[0] + b[1] * p[1] + b[2] * p[2]) / (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  if (k_out) *k_out = k;
  if (!(k >= k_min && k <= 1.01)) return false;
  for (int i = 0; i < 3; ++i)
    if (std::abs(p[i] - k * b[i]) > 3.0) return false;
  return true;
}

}  // namespace

TEST_CASE("render: the palette is qualitative, cyclic, and grey for negative labels", "[render]") {
  const std::vector<R::Rgb>& p = R::palette();
  REQUIRE(p.size() >= 20);
  std::set<std::array<int, 3>> distinct;
  for (const R::Rgb& c : p) {
    distinct.insert({c.r, c.g, c.b});
    CHECK(c != R::unlabelled_color());
    CHECK(!is_white(c));
    const bool greyish = std::abs(c.r - c.g) < 12 && std::abs(c.g - c.b) < 12;
    CHECK(!greyish);
  }
  CHECK(distinct.size() == p.size());
  for (int i = 0; i < 3 * static_cast<int>(p.size()); ++i) CHECK(R::palette_color(i) == p[static_cast<std::size_t>(i) % p.size()]);
  CHECK(R::palette_color(-1) == R::unlabelled_color());
  CHECK(R::palette_color(-7) == R::unlabelled_color());
}

TEST_CASE("render: write_png round trip", "[render]") {
  const std::string path = temp_png("roundtrip");
  const std::vector<std::uint8_t> rgb = {255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30, 40, 50, 60, 70, 80, 90};
  REQUIRE(R::write_png(path, 3, 2, rgb));
  Png png;
  REQUIRE(read_png(path, png));
  CHECK(png.width == 3);
  CHECK(png.height == 2);
  CHECK(png.rgb == rgb);
  std::string error;
  CHECK(!R::write_png(path, 4, 2, rgb, &error));  // wrong buffer size
  CHECK(!error.empty());
  CHECK(!R::write_png("/nonexistent-directory-lcch/x.png", 3, 2, rgb, &error));
  CHECK(error.find("cannot open") != std::string::npos);
  std::remove(path.c_str());
}

TEST_CASE("render: a labelled sphere of points", "[render]") {
  std::vector<P3> points, normals;
  sphere({0, 0, 0}, 1.0, 4000, points, normals);
  const int label = 2;
  const std::vector<int> labels(points.size(), label);
  R::Render_options o;
  o.width = 120;
  o.height = 100;
  o.views = {R::front_view(), R::side_view(), R::three_quarter_view()};
  o.title = "sphere";
  const int band = R::band_height(o);
  REQUIRE(band > 0);
  const std::string path = temp_png("sphere");
  std::string error;
  REQUIRE(R::render_points(points, &normals, labels, o, path, &error));
  CHECK(error.empty());
  Png png;
  REQUIRE(read_png(path, png));
  CHECK(png.width == 3 * 120);
  CHECK(png.height == 100 + band);
  CHECK(png.width == R::image_width(o));
  CHECK(png.height == R::image_height(o));

  SECTION("white where nothing is") {
    for (int v = 0; v < 3; ++v) {
      const int x0 = v * o.width, y0 = band;
      for (const std::array<int, 2>& c : std::vector<std::array<int, 2>>{
               {x0 + 1, y0 + 1}, {x0 + o.width - 2, y0 + 1}, {x0 + 1, y0 + o.height - 2}, {x0 + o.width - 2, y0 + o.height - 2},
               {x0 + 4, y0 + o.height / 2}}) {
        INFO("view " << v << " pixel " << c[0] << ", " << c[1]);
        CHECK(is_white(png.at(c[0], c[1])));
      }
    }
    CHECK(is_white(png.at(png.width - 2, band / 2)));  // the band after the title
  }

  SECTION("the sphere's pixels take its palette colour, shaded") {
    const R::Rgb base = R::palette_color(label);
    for (int v = 0; v < 3; ++v) {
      const int cx = v * o.width + o.width / 2, cy = band + o.height / 2;
      // The sphere's radius in pixels, from its extent along the centre row.
      int covered = 0;
      for (int x = v * o.width; x < (v + 1) * o.width; ++x) covered += is_white(png.at(x, cy)) ? 0 : 1;
      const int r = covered / 2;
      INFO("view " << v << ", sphere radius " << r << " pixels");
      CHECK(r > 25);
      double k_center = 0;
      REQUIRE(is_shade_of(png.at(cx, cy), base, 0.5, &k_center));
      CHECK(k_center > 0.8);  // lit by the light near the camera
      int checked = 0;
      const int inner = static_cast<int>(0.7 * r);
      for (int dy = -inner; dy <= inner; dy += 4)
        for (int dx = -inner; dx <= inner; dx += 4) {
          if (dx * dx + dy * dy > inner * inner) continue;
          INFO("offset " << dx << ", " << dy);
          CHECK(is_shade_of(png.at(cx + dx, cy + dy), base, 0.25));
          ++checked;
        }
      CHECK(checked > 50);
      // Shading shows the shape: the rim region is darker than the centre.
      double k_rim = 0;
      REQUIRE(is_shade_of(png.at(cx + static_cast<int>(0.85 * r), cy), base, 0.1, &k_rim));
      CHECK(k_rim < k_center - 0.1);
    }
  }

  SECTION("determinism: two renders give the same bytes") {
    const std::string again = temp_png("sphere_again");
    REQUIRE(R::render_points(points, &normals, labels, o, again));
    const std::vector<char> a = file_bytes(path), b = file_bytes(again);
    CHECK(!a.empty());
    CHECK(a == b);
    std::remove(again.c_str());
  }
  std::remove(path.c_str());
}

TEST_CASE("render: spheres of different labels, unlabelled grey, no normals", "[render]") {
  std::vector<P3> points, normals;
  std::vector<int> labels;
  const int ids[3] = {0, 5, -1};
  for (int s = 0; s < 3; ++s) {
    sphere({3.0 * s, 0, 0}, 1.0, 3000, points, normals);
    labels.resize(points.size(), ids[s]);
  }
  R::Render_options o;
  o.width = 300;
  o.height = 100;
  o.views = {R::front_view()};
  for (const bool with_normals : {true, false}) {
    INFO((with_normals ? "with normals" : "without normals"));
    R::Image image;
    REQUIRE(R::render_points_image(points, with_normals ? &normals : nullptr, labels, o, image));
    REQUIRE(image.width == 300);
    REQUIRE(image.height == 100);  // no title, no legend: no band
    // Projected: x in [-1, 7] over 300 * 0.9 pixels.
    const double scale = 300 * 0.9 / 8.0;
    for (int s = 0; s < 3; ++s) {
      const int cx = static_cast<int>(150 + (3.0 * s - 3.0) * scale), cy = 50;
      INFO("sphere " << s);
      double k = 0;
      CHECK(is_shade_of(image.get(cx, cy), R::palette_color(ids[s]), 0.5, &k));
      CHECK(is_shade_of(image.get(cx + 10, cy - 10), R::palette_color(ids[s]), 0.25));
      double k_rim = 0;
      CHECK(is_shade_of(image.get(cx + static_cast<int>(0.9 * scale), cy), R::palette_color(ids[s]), 0.1, &k_rim));
      CHECK(k_rim < k);
    }
    CHECK(is_white(image.get(static_cast<int>(150 - 1.5 * scale), 50)));  // between the spheres
    R::Image again;
    REQUIRE(R::render_points_image(points, with_normals ? &normals : nullptr, labels, o, again));
    CHECK(again.rgb == image.rgb);
  }
}

TEST_CASE("render: a labelled cube mesh", "[render]") {
  const std::vector<P3> v = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                             {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  // Two triangles per side; sides: -y (front), +x, +y, -x, -z, +z.
  const std::vector<std::array<int, 3>> t = {{0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6},
                                             {3, 0, 4}, {3, 4, 7}, {0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}};
  const std::vector<int> face_labels = {3, 3, 1, 1, 4, 4, 6, 6, 7, 7, 0, 0};
  R::Render_options o;
  o.width = 90;
  o.height = 80;
  o.views = {R::front_view(), R::side_view(), R::top_view()};
  o.legend = true;
  const std::string path = temp_png("cube");
  std::string error;
  REQUIRE(R::render_mesh(v, t, face_labels, o, path, &error));
  Png png;
  REQUIRE(read_png(path, png));
  const int band = R::band_height(o);
  CHECK(png.width == 270);
  CHECK(png.height == 80 + band);
  const int front_view_side[3] = {3, 1, 0};  // the label seen in each view: -y, +x, +z sides
  for (int k = 0; k < 3; ++k) {
    const int cx = k * o.width + o.width / 2, cy = band + o.height / 2;
    INFO("view " << k);
    for (int d = -20; d <= 20; d += 10) CHECK(is_shade_of(png.at(cx + d, cy + d / 2), R::palette_color(front_view_side[k]), 0.3));
    CHECK(is_white(png.at(k * o.width + 1, band + 1)));
    CHECK(is_white(png.at(k * o.width + o.width - 2, band + o.height - 2)));
  }
  // Unsigned indices and no labels: grey.
  std::vector<std::array<std::size_t, 3>> tu;
  for (const auto& f : t) tu.push_back({std::size_t(f[0]), std::size_t(f[1]), std::size_t(f[2])});
  R::Image grey;
  R::Render_options plain;
  plain.width = plain.height = 60;
  plain.views = {R::front_view()};
  REQUIRE(R::render_mesh_image(v, tu, {}, plain, grey));
  CHECK(is_shade_of(grey.get(30, 30), R::unlabelled_color(), 0.5));
  // Determinism.
  const std::string again = temp_png("cube_again");
  REQUIRE(R::render_mesh(v, t, face_labels, o, again));
  CHECK(file_bytes(path) == file_bytes(again));
  std::remove(path.c_str());
  std::remove(again.c_str());
}

TEST_CASE("render: bad input is refused with a message", "[render]") {
  std::vector<P3> points, normals;
  sphere({0, 0, 0}, 1.0, 100, points, normals);
  R::Render_options o;
  o.width = o.height = 50;
  R::Image image;
  std::string error;
  CHECK(!R::render_points_image(points, &normals, std::vector<int>(3, 0), o, image, &error));
  CHECK(error.find("labels") != std::string::npos);
  std::vector<P3> fewer(normals.begin(), normals.begin() + 10);
  CHECK(!R::render_points_image(points, &fewer, {}, o, image, &error));
  CHECK(error.find("normals") != std::string::npos);
  CHECK(!R::render_points_image({}, nullptr, {}, o, image, &error));
  const double nan = std::nan("");
  CHECK(!R::render_points_image({{nan, 0, 0}}, nullptr, {}, o, image, &error));
  R::Render_options bad = o;
  bad.width = 0;
  CHECK(!R::render_points_image(points, nullptr, {}, bad, image, &error));
  bad = o;
  bad.views.clear();
  CHECK(!R::render_points_image(points, nullptr, {}, bad, image, &error));
  CHECK(!R::render_points(points, &normals, {}, o, "/nonexistent-directory-lcch/x.png", &error));
  CHECK(error.find("cannot open") != std::string::npos);
  // Non-finite points are skipped, the others drawn.
  std::vector<P3> some = points;
  some[0] = {nan, 0, 0};
  CHECK(R::render_points_image(some, nullptr, {}, o, image, &error));
  // Meshes: an index out of range, labels of the wrong size.
  const std::vector<P3> v = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}};
  CHECK(!R::render_mesh_image(v, std::vector<std::array<int, 3>>{{0, 1, 3}}, {}, o, image, &error));
  CHECK(error.find("out of range") != std::string::npos);
  CHECK(!R::render_mesh_image(v, std::vector<std::array<int, 3>>{{0, 1, -1}}, {}, o, image, &error));
  CHECK(!R::render_mesh_image(v, std::vector<std::array<int, 3>>{{0, 1, 2}}, {1, 2}, o, image, &error));
  CHECK(R::render_mesh_image(v, std::vector<std::array<int, 3>>{{0, 1, 2}}, {1}, o, image, &error));
}
