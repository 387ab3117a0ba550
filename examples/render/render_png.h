// Copyright (c) 2026 The LCCH_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// render_png.h: a small offscreen software renderer that draws a labelled point cloud or a
// labelled triangle mesh to a PNG file, so that segmentations can be looked at. No display, no
// GPU, no CGAL: plain arrays in, libpng out. Header-only.
//
//   lcch_render::Render_options options;            // 3 views of 400 x 400 pixels by default
//   options.title = "table, ground truth";
//   lcch_render::render_points(points, &normals, labels, options, "table.png");
//   lcch_render::render_mesh(vertices, triangles, face_labels, options, "mesh.png");
//
// Camera: orthographic, fitted per view to the projection of the bounding box; the up axis is z
// by default (Render_options::up_axis). A view is an azimuth around the up axis and an elevation
// above the horizontal plane; azimuth 0, elevation 0 looks from -y towards +y with +x to the right.
//
// Points are drawn as z-buffered splats of radius 1.25 x the mean point spacing (estimated from
// the bounding-box area and the number of points; Render_options::splat_scale multiplies it):
// with normals, discs of the tangent plane, i.e. screen ellipses with the tangent plane's depth
// (so that splats of one surface do not z-fight and surfaces seen edge-on stay thin); without,
// screen discs. A second pass blends the splats lying on the front surface: the shading is their
// weighted mean, the label is the one of the splat whose centre is closest (crisp part borders,
// no speckle). Small holes left between splats, empty or showing the back of the surface, are
// filled from their neighbours. Shading is Lambert + ambient from a light near the camera
// (upper left), two-sided; without normals the points are shaded by depth (near bright, far
// dark). Meshes are rasterized with a z-buffer and flat shaded. Silhouettes and depth jumps get
// a thin dark outline (Render_options::outline). Everything is supersampled
// (Render_options::supersampling) and box-filtered.
//
// Colours: label i takes palette_color(i) = palette()[i mod palette().size()] (24 qualitative,
// Glasbey-like colours, the most distinct first); a negative label is grey (unlabelled_color()).
//
// Output is deterministic: the same input and options give the same bytes (no threads, no
// timestamp in the PNG).
//
// Link with libpng (CMake: find_package(PNG REQUIRED), target_link_libraries(... PNG::PNG)).
#ifndef LCCH_RENDER_PNG_H
#define LCCH_RENDER_PNG_H

#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace lcch_render {

// ------------------------------------------------------------------------------------------
// Colours
// ------------------------------------------------------------------------------------------

struct Rgb {
  std::uint8_t r, g, b;
};

inline bool operator==(const Rgb& a, const Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }
inline bool operator!=(const Rgb& a, const Rgb& b) { return !(a == b); }

/// The qualitative palette: 24 colours, Glasbey-like (after Trubetskoy's 20 distinct colours,
/// without black, white, grey and beige, plus a few), ordered so that the first ones are the
/// most distinct from each other. None is grey, so that unlabelled points stand out.
inline const std::vector<Rgb>& palette() {
  static const std::vector<Rgb> p = {
      {230, 25, 75},   // red
      {60, 180, 75},   // green
      {67, 99, 216},   // blue
      {255, 225, 25},  // yellow
      {245, 130, 49},  // orange
      {145, 30, 180},  // purple
      {66, 212, 244},  // cyan
      {240, 50, 230},  // magenta
      {191, 239, 69},  // lime
      {70, 153, 144},  // teal
      {154, 99, 36},   // brown
      {250, 190, 212}, // pink
      {30, 30, 150},   // navy
      {220, 190, 255}, // lavender
      {150, 20, 20},   // maroon
      {170, 255, 195}, // mint
      {128, 128, 0},   // olive
      {255, 216, 177}, // apricot
      {166, 206, 227}, // light blue
      {251, 128, 114}, // salmon
      {140, 107, 177}, // medium purple
      {217, 164, 65},  // mustard
      {0, 184, 148},   // green-teal
      {194, 24, 91},   // raspberry
  };
  return p;
}

/// Colour of points and faces whose label is negative (unlabelled).
inline Rgb unlabelled_color() { return {170, 170, 170}; }

/// Colour of `label`: palette()[label mod palette().size()], or unlabelled_color() when negative.
inline Rgb palette_color(int label) {
  if (label < 0) return unlabelled_color();
  const std::vector<Rgb>& p = palette();
  return p[static_cast<std::size_t>(label) % p.size()];
}

// ------------------------------------------------------------------------------------------
// Views and options
// ------------------------------------------------------------------------------------------

/// A viewing direction: `azimuth_degrees` around the up axis (0 = from the front, i.e. from -y
/// when z is up; 90 = from the right, +x), `elevation_degrees` above the horizontal plane
/// (90 = from above).
struct View {
  double azimuth_degrees;
  double elevation_degrees;
};

inline View front_view() { return {0.0, 0.0}; }
inline View side_view() { return {90.0, 0.0}; }
inline View three_quarter_view() { return {35.0, 30.0}; }  // front-right, from above
inline View top_view() { return {0.0, 90.0}; }
inline View back_view() { return {180.0, 0.0}; }
inline View three_quarter_back_view() { return {215.0, 30.0}; }  // back-left, from above

/// The fixed list of views: front, side, three-quarter from above, top, back, three-quarter back
/// from above.
inline std::vector<View> all_views() {
  return {front_view(), side_view(), three_quarter_view(), top_view(), back_view(), three_quarter_back_view()};
}

/// The first `n` views of all_views() (n is clamped to [1, 6]); 3 by default.
inline std::vector<View> standard_views(std::size_t n = 3) {
  std::vector<View> v = all_views();
  v.resize(std::max<std::size_t>(1, std::min(n, v.size())));
  return v;
}

struct Render_options {
  int width = 400;   ///< width of one view, pixels
  int height = 400;  ///< height of one view, pixels
  std::vector<View> views = standard_views(3);  ///< drawn side by side, left to right
  std::string title;    ///< drawn in a band above the views (5x7 font) when not empty
  int title_scale = 2;  ///< pixel size of one font dot
  bool legend = false;  ///< swatches of the labels present, in the band after the title
  int up_axis = 2;      ///< 0 = x, 1 = y, 2 = z is up
  double margin = 0.05; ///< fraction of a view's size left free on each side
  double splat_scale = 1.0;          ///< multiplies the automatic splat radius
  double point_radius_pixels = 0.0;  ///< > 0: fixed splat radius in (final) pixels instead
  double ambient = 0.3;              ///< ambient share of the shading, in [0, 1]
  int supersampling = 2;             ///< samples per pixel along each axis, 1 to 4 (lowered
                                     ///< for large views: at most 2^23 samples per view)
  bool outline = true;               ///< dark line along silhouettes and depth jumps
  Rgb background = {255, 255, 255};
};

/// Height in pixels of the band above the views (0 when there is neither title nor legend).
inline int band_height(const Render_options& o) {
  if (o.title.empty() && !o.legend) return 0;
  const int s = std::max(1, o.title_scale);
  return 9 * s + 6 * s;  // 7 rows of text, 2 of descender, 3 of padding on each side
}

/// Size of the whole image: all views side by side under the band.
inline int image_width(const Render_options& o) { return o.width * static_cast<int>(o.views.size()); }
inline int image_height(const Render_options& o) { return o.height + band_height(o); }

// ------------------------------------------------------------------------------------------
// Image and PNG
// ------------------------------------------------------------------------------------------

/// An 8-bit RGB image, row-major, top row first, 3 bytes per pixel.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;

  Image() = default;
  Image(int w, int h, Rgb fill) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3) {
    for (std::size_t i = 0; i < rgb.size(); i += 3) {
      rgb[i] = fill.r;
      rgb[i + 1] = fill.g;
      rgb[i + 2] = fill.b;
    }
  }
  Rgb get(int x, int y) const {
    const std::uint8_t* p = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
    return {p[0], p[1], p[2]};
  }
  void set(int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    std::uint8_t* p = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }
  /// Fills [x0, x1) x [y0, y1), clipped.
  void fill(int x0, int y0, int x1, int y1, Rgb c) {
    for (int y = std::max(0, y0); y < std::min(height, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(width, x1); ++x) set(x, y, c);
  }
};

/// Writes `rgb` (width * height * 3 bytes, row-major, top row first) as an 8-bit RGB PNG.
/// Returns false (and sets *error when given) if the sizes do not match or the file cannot be
/// written.
inline bool write_png(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb,
                      std::string* error = nullptr) {
  auto fail = [&](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<std::size_t>(width) * height * 3)
    return fail("write_png: the pixel buffer does not hold width * height * 3 bytes");
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return fail("cannot open '" + path + "' for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, nullptr);
    std::fclose(f);
    return fail("libpng initialisation failed");
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y)
    rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(&rgb[static_cast<std::size_t>(y) * width * 3]);
  // libpng reports errors by longjmp: nothing with a destructor is created after this point.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    return fail("libpng error while writing '" + path + "'");
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(f) != 0) return fail("error while closing '" + path + "'");
  return true;
}

inline bool write_png(const std::string& path, const Image& image, std::string* error = nullptr) {
  return write_png(path, image.width, image.height, image.rgb, error);
}

// ------------------------------------------------------------------------------------------
// 5x7 font
// ------------------------------------------------------------------------------------------

namespace internal {

/// Glyphs of the printable ASCII characters 32..126, 7 rows of 5 columns ('#' = ink). The
/// descender letters g, p, q, y are drawn two rows lower.
inline const std::array<std::array<const char*, 7>, 95>& glyphs() {
  static const std::array<std::array<const char*, 7>, 95> g = {{
      {"     ", "     ", "     ", "     ", "     ", "     ", "     "},  // ' '
      {"  #  ", "  #  ", "  #  ", "  #  ", "  #  ", "     ", "  #  "},  // !
      {" # # ", " # # ", "     ", "     ", "     ", "     ", "     "},  // "
      {" # # ", " # # ", "#####", " # # ", "#####", " # # ", " # # "},  // #
      {"  #  ", " ####", "# #  ", " ### ", "  # #", "#### ", "  #  "},  // $
      {"##   ", "##  #", "   # ", "  #  ", " #   ", "#  ##", "   ##"},  // %
      {" ##  ", "#  # ", "# #  ", " #   ", "# # #", "#  # ", " ## #"},  // &
      {"  #  ", "  #  ", "     ", "     ", "     ", "     ", "     "},  // '
      {"   # ", "  #  ", " #   ", " #   ", " #   ", "  #  ", "   # "},  // (
      {" #   ", "  #  ", "   # ", "   # ", "   # ", "  #  ", " #   "},  // )
      {"     ", "  #  ", "# # #", " ### ", "# # #", "  #  ", "     "},  // *
      {"     ", "  #  ", "  #  ", "#####", "  #  ", "  #  ", "     "},  // +
      {"     ", "     ", "     ", "     ", " ##  ", "  #  ", " #   "},  // ,
      {"     ", "     ", "     ", "#####", "     ", "     ", "     "},  // -
      {"     ", "     ", "     ", "     ", "     ", " ##  ", " ##  "},  // .
      {"     ", "    #", "   # ", "  #  ", " #   ", "#    ", "     "},  // /
      {" ### ", "#   #", "#  ##", "# # #", "##  #", "#   #", " ### "},  // 0
      {"  #  ", " ##  ", "  #  ", "  #  ", "  #  ", "  #  ", " ### "},  // 1
      {" ### ", "#   #", "    #", "   # ", "  #  ", " #   ", "#####"},  // 2
      {"#####", "   # ", "  #  ", "   # ", "    #", "#   #", " ### "},  // 3
      {"   # ", "  ## ", " # # ", "#  # ", "#####", "   # ", "   # "},  // 4
      {"#####", "#    ", "#### ", "    #", "    #", "#   #", " ### "},  // 5
      {"  ## ", " #   ", "#    ", "#### ", "#   #", "#   #", " ### "},  // 6
      {"#####", "    #", "   # ", "  #  ", " #   ", " #   ", " #   "},  // 7
      {" ### ", "#   #", "#   #", " ### ", "#   #", "#   #", " ### "},  // 8
      {" ### ", "#   #", "#   #", " ####", "    #", "   # ", " ##  "},  // 9
      {"     ", " ##  ", " ##  ", "     ", " ##  ", " ##  ", "     "},  // :
      {"     ", " ##  ", " ##  ", "     ", " ##  ", "  #  ", " #   "},  // ;
      {"   # ", "  #  ", " #   ", "#    ", " #   ", "  #  ", "   # "},  // <
      {"     ", "     ", "#####", "     ", "#####", "     ", "     "},  // =
      {" #   ", "  #  ", "   # ", "    #", "   # ", "  #  ", " #   "},  // >
      {" ### ", "#   #", "    #", "   # ", "  #  ", "     ", "  #  "},  // ?
      {" ### ", "#   #", "    #", " ## #", "# # #", "# # #", " ### "},  // @
      {" ### ", "#   #", "#   #", "#####", "#   #", "#   #", "#   #"},  // A
      {"#### ", "#   #", "#   #", "#### ", "#   #", "#   #", "#### "},  // B
      {" ### ", "#   #", "#    ", "#    ", "#    ", "#   #", " ### "},  // C
      {"###  ", "#  # ", "#   #", "#   #", "#   #", "#  # ", "###  "},  // D
      {"#####", "#    ", "#    ", "#### ", "#    ", "#    ", "#####"},  // E
      {"#####", "#    ", "#    ", "#### ", "#    ", "#    ", "#    "},  // F
      {" ### ", "#   #", "#    ", "# ###", "#   #", "#   #", " ####"},  // G
      {"#   #", "#   #", "#   #", "#####", "#   #", "#   #", "#   #"},  // H
      {" ### ", "  #  ", "  #  ", "  #  ", "  #  ", "  #  ", " ### "},  // I
      {"  ###", "   # ", "   # ", "   # ", "   # ", "#  # ", " ##  "},  // J
      {"#   #", "#  # ", "# #  ", "##   ", "# #  ", "#  # ", "#   #"},  // K
      {"#    ", "#    ", "#    ", "#    ", "#    ", "#    ", "#####"},  // L
      {"#   #", "## ##", "# # #", "# # #", "#   #", "#   #", "#   #"},  // M
      {"#   #", "#   #", "##  #", "# # #", "#  ##", "#   #", "#   #"},  // N
      {" ### ", "#   #", "#   #", "#   #", "#   #", "#   #", " ### "},  // O
      {"#### ", "#   #", "#   #", "#### ", "#    ", "#    ", "#    "},  // P
      {" ### ", "#   #", "#   #", "#   #", "# # #", "#  # ", " ## #"},  // Q
      {"#### ", "#   #", "#   #", "#### ", "# #  ", "#  # ", "#   #"},  // R
      {" ####", "#    ", "#    ", " ### ", "    #", "    #", "#### "},  // S
      {"#####", "  #  ", "  #  ", "  #  ", "  #  ", "  #  ", "  #  "},  // T
      {"#   #", "#   #", "#   #", "#   #", "#   #", "#   #", " ### "},  // U
      {"#   #", "#   #", "#   #", "#   #", "#   #", " # # ", "  #  "},  // V
      {"#   #", "#   #", "#   #", "# # #", "# # #", "# # #", " # # "},  // W
      {"#   #", "#   #", " # # ", "  #  ", " # # ", "#   #", "#   #"},  // X
      {"#   #", "#   #", "#   #", " # # ", "  #  ", "  #  ", "  #  "},  // Y
      {"#####", "    #", "   # ", "  #  ", " #   ", "#    ", "#####"},  // Z
      {" ### ", " #   ", " #   ", " #   ", " #   ", " #   ", " ### "},  // [
      {"     ", "#    ", " #   ", "  #  ", "   # ", "    #", "     "},  // backslash
      {" ### ", "   # ", "   # ", "   # ", "   # ", "   # ", " ### "},  // ]
      {"  #  ", " # # ", "#   #", "     ", "     ", "     ", "     "},  // ^
      {"     ", "     ", "     ", "     ", "     ", "     ", "#####"},  // _
      {" #   ", "  #  ", "     ", "     ", "     ", "     ", "     "},  // `
      {"     ", "     ", " ### ", "    #", " ####", "#   #", " ####"},  // a
      {"#    ", "#    ", "# ## ", "##  #", "#   #", "#   #", "#### "},  // b
      {"     ", "     ", " ### ", "#    ", "#    ", "#   #", " ### "},  // c
      {"    #", "    #", " ## #", "#  ##", "#   #", "#   #", " ####"},  // d
      {"     ", "     ", " ### ", "#   #", "#####", "#    ", " ### "},  // e
      {"  ## ", " #  #", " #   ", "###  ", " #   ", " #   ", " #   "},  // f
      {" ####", "#   #", "#   #", "#   #", " ####", "    #", " ### "},  // g (descender)
      {"#    ", "#    ", "# ## ", "##  #", "#   #", "#   #", "#   #"},  // h
      {"  #  ", "     ", " ##  ", "  #  ", "  #  ", "  #  ", " ### "},  // i
      {"   # ", "     ", "  ## ", "   # ", "   # ", "#  # ", " ##  "},  // j
      {"#    ", "#    ", "#  # ", "# #  ", "##   ", "# #  ", "#  # "},  // k
      {" ##  ", "  #  ", "  #  ", "  #  ", "  #  ", "  #  ", " ### "},  // l
      {"     ", "     ", "## # ", "# # #", "# # #", "#   #", "#   #"},  // m
      {"     ", "     ", "# ## ", "##  #", "#   #", "#   #", "#   #"},  // n
      {"     ", "     ", " ### ", "#   #", "#   #", "#   #", " ### "},  // o
      {"#### ", "#   #", "#   #", "#   #", "#### ", "#    ", "#    "},  // p (descender)
      {" ####", "#   #", "#   #", "#   #", " ####", "    #", "    #"},  // q (descender)
      {"     ", "     ", "# ## ", "##  #", "#    ", "#    ", "#    "},  // r
      {"     ", "     ", " ####", "#    ", " ### ", "    #", "#### "},  // s
      {" #   ", " #   ", "###  ", " #   ", " #   ", " #  #", "  ## "},  // t
      {"     ", "     ", "#   #", "#   #", "#   #", "#  ##", " ## #"},  // u
      {"     ", "     ", "#   #", "#   #", "#   #", " # # ", "  #  "},  // v
      {"     ", "     ", "#   #", "#   #", "# # #", "# # #", " # # "},  // w
      {"     ", "     ", "#   #", " # # ", "  #  ", " # # ", "#   #"},  // x
      {"#   #", "#   #", "#   #", "#   #", " ####", "    #", " ### "},  // y (descender)
      {"     ", "     ", "#####", "   # ", "  #  ", " #   ", "#####"},  // z
      {"   # ", "  #  ", "  #  ", " #   ", "  #  ", "  #  ", "   # "},  // {
      {"  #  ", "  #  ", "  #  ", "  #  ", "  #  ", "  #  ", "  #  "},  // |
      {" #   ", "  #  ", "  #  ", "   # ", "  #  ", "  #  ", " #   "},  // }
      {"     ", "     ", " #   ", "# # #", "   # ", "     ", "     "},  // ~
  }};
  return g;
}

inline bool is_descender(unsigned char ch) { return ch == 'g' || ch == 'p' || ch == 'q' || ch == 'y'; }

}  // namespace internal

constexpr int glyph_width = 5, glyph_height = 7, glyph_advance = 6;

/// Width in pixels of `text` drawn at `scale` (no trailing spacing).
inline int text_width(const std::string& text, int scale) {
  return text.empty() ? 0 : (static_cast<int>(text.size()) * glyph_advance - 1) * scale;
}

/// Draws `text` with its top-left corner at (x, y), clipped to the image; characters outside
/// printable ASCII are drawn as boxes.
inline void draw_text(Image& img, int x, int y, const std::string& text, Rgb c, int scale = 1) {
  static const std::array<const char*, 7> box = {"#####", "#   #", "#   #", "#   #", "#   #", "#   #", "#####"};
  for (unsigned char ch : text) {
    const std::array<const char*, 7>& g = (ch >= 32 && ch <= 126) ? internal::glyphs()[ch - 32] : box;
    const int y_top = y + (internal::is_descender(ch) ? 2 * scale : 0);
    for (int row = 0; row < glyph_height; ++row)
      for (int col = 0; col < glyph_width; ++col)
        if (g[static_cast<std::size_t>(row)][col] == '#')
          img.fill(x + col * scale, y_top + row * scale, x + (col + 1) * scale, y_top + (row + 1) * scale, c);
    x += glyph_advance * scale;
  }
}

// ------------------------------------------------------------------------------------------
// Internals: camera, frame buffer, outline, band
// ------------------------------------------------------------------------------------------

namespace internal {

typedef std::array<double, 3> Vec3;

inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline Vec3 combine(double a, const Vec3& u, double b, const Vec3& v, double c, const Vec3& w) {
  return {a * u[0] + b * v[0] + c * w[0], a * u[1] + b * v[1] + c * w[1], a * u[2] + b * v[2] + c * w[2]};
}
inline Vec3 normalized(const Vec3& v) {
  const double n = std::sqrt(dot(v, v));
  if (!(n > 0.0) || !std::isfinite(n)) return {0.0, 0.0, 0.0};
  return {v[0] / n, v[1] / n, v[2] / n};
}
inline bool finite3(const Vec3& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

struct Bbox {
  Vec3 lo = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
             std::numeric_limits<double>::infinity()};
  Vec3 hi = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
             -std::numeric_limits<double>::infinity()};
  void add(const Vec3& p) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  bool empty() const { return !(lo[0] <= hi[0]); }
  double diagonal() const {
    const Vec3 d = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
    return std::sqrt(dot(d, d));
  }
};

/// A right-handed frame (ex, ey, eup) with eup the up axis: the front view looks along +ey.
inline void up_frame(int up_axis, Vec3& ex, Vec3& ey, Vec3& eup) {
  if (up_axis == 0) {
    eup = {1, 0, 0}, ex = {0, 1, 0}, ey = {0, 0, 1};
  } else if (up_axis == 1) {
    eup = {0, 1, 0}, ex = {1, 0, 0}, ey = {0, 0, -1};
  } else {
    eup = {0, 0, 1}, ex = {1, 0, 0}, ey = {0, 1, 0};
  }
}

/// Orthographic camera of one view, in supersampled pixels.
struct Camera {
  Vec3 right, up, toward;  // toward: from the scene to the viewer; depth grows towards the viewer
  Vec3 light;              // unit direction to the light
  double scale = 1.0;      // pixels per world unit
  double cx = 0.0, cy = 0.0;
  double zmin = 0.0, zmax = 1.0;  // depth range of the bounding box
  int w = 1, h = 1;

  void project(const Vec3& p, double& sx, double& sy, double& z) const {
    sx = 0.5 * w + (dot(p, right) - cx) * scale;
    sy = 0.5 * h - (dot(p, up) - cy) * scale;
    z = dot(p, toward);
  }
};

inline Camera make_camera(const View& view, const Render_options& o, const Bbox& box, int w, int h) {
  const double pi = 3.14159265358979323846;
  const double a = view.azimuth_degrees * pi / 180.0;
  const double e = std::max(-90.0, std::min(90.0, view.elevation_degrees)) * pi / 180.0;
  Vec3 ex, ey, eup;
  up_frame(o.up_axis, ex, ey, eup);
  Camera c;
  c.w = w;
  c.h = h;
  c.toward = normalized(combine(std::cos(e) * std::sin(a), ex, -std::cos(e) * std::cos(a), ey, std::sin(e), eup));
  c.right = normalized(combine(std::cos(a), ex, std::sin(a), ey, 0.0, eup));
  c.up = normalized(cross(c.toward, c.right));
  c.light = normalized(combine(-0.35, c.right, 0.55, c.up, 1.0, c.toward));
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0, z0 = x0, z1 = -x0;
  for (int i = 0; i < 8; ++i) {
    const Vec3 p = {(i & 1) ? box.hi[0] : box.lo[0], (i & 2) ? box.hi[1] : box.lo[1], (i & 4) ? box.hi[2] : box.lo[2]};
    x0 = std::min(x0, dot(p, c.right)), x1 = std::max(x1, dot(p, c.right));
    y0 = std::min(y0, dot(p, c.up)), y1 = std::max(y1, dot(p, c.up));
    z0 = std::min(z0, dot(p, c.toward)), z1 = std::max(z1, dot(p, c.toward));
  }
  const double diag = box.diagonal();
  const double tiny = diag > 0.0 ? 1e-9 * diag : 0.0;
  const double fallback = diag > 0.0 ? diag : 1.0;  // a single point: any scale will do
  const double ext_x = (x1 - x0) > tiny ? x1 - x0 : fallback;
  const double ext_y = (y1 - y0) > tiny ? y1 - y0 : fallback;
  const double m = std::max(0.0, std::min(0.45, o.margin));
  c.scale = std::min(w * (1.0 - 2.0 * m) / ext_x, h * (1.0 - 2.0 * m) / ext_y);
  c.cx = 0.5 * (x0 + x1);
  c.cy = 0.5 * (y0 + y1);
  c.zmin = z0;
  c.zmax = z1 > z0 ? z1 : z0 + 1.0;
  return c;
}

/// Two-sided Lambert + ambient.
inline double lambert(const Vec3& unit_normal, const Camera& c, double ambient) {
  Vec3 n = unit_normal;
  if (dot(n, c.toward) < 0.0) n = {-n[0], -n[1], -n[2]};
  const double amb = std::max(0.0, std::min(1.0, ambient));
  return amb + (1.0 - amb) * std::max(0.0, dot(n, c.light));
}

/// Supersampled colour and depth of one view; depth -inf where nothing was drawn.
struct Frame {
  int w, h;
  std::vector<double> depth;
  std::vector<std::array<float, 3>> color;
  Frame(int w_, int h_)
      : w(w_), h(h_), depth(static_cast<std::size_t>(w_) * h_, -std::numeric_limits<double>::infinity()),
        color(static_cast<std::size_t>(w_) * h_, std::array<float, 3>{{0.f, 0.f, 0.f}}) {}
  bool covered(std::size_t i) const { return depth[i] > -std::numeric_limits<double>::infinity(); }
};

inline std::array<float, 3> shade(Rgb c, double intensity) {
  const float s = static_cast<float>(std::max(0.0, std::min(1.0, intensity)));
  return {{c.r * s, c.g * s, c.b * s}};
}

/// Darkens the covered samples next to the background or in front of a depth jump larger than
/// `jump` (world units) plus what a surface of slope `slope` explains over the distance.
inline void draw_outline(Frame& f, const Camera& c, int thickness, double jump, double slope) {
  const std::vector<double>& d = f.depth;
  std::vector<char> edge(d.size(), 0);
  for (int y = 0; y < f.h; ++y)
    for (int x = 0; x < f.w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * f.w + x;
      if (!f.covered(i)) continue;
      for (int k = 1; k <= thickness && !edge[i]; ++k) {
        const double threshold = jump + slope * k / c.scale;
        const int nx[4] = {x - k, x + k, x, x};
        const int ny[4] = {y, y, y - k, y + k};
        for (int q = 0; q < 4; ++q) {
          if (nx[q] < 0 || ny[q] < 0 || nx[q] >= f.w || ny[q] >= f.h) continue;
          const std::size_t j = static_cast<std::size_t>(ny[q]) * f.w + nx[q];
          if (!f.covered(j) || d[j] < d[i] - threshold) {
            edge[i] = 1;
            break;
          }
        }
      }
    }
  for (std::size_t i = 0; i < d.size(); ++i)
    if (edge[i])
      for (float& ch : f.color[i]) ch *= 0.3f;
}

/// Fills the small holes left between splats, whether empty or showing a surface behind: a sample
/// with, within `reach` samples in each of the four axis directions, samples nearer to the viewer
/// by more than `jump` (any covered sample if it is empty), at depths within `jump` of each
/// other, takes the colour and depth of the nearest of them (left, right, up, down on ties).
inline void fill_holes(Frame& f, int reach, double jump) {
  const Frame src = f;
  const int dx[4] = {-1, 1, 0, 0}, dy[4] = {0, 0, -1, 1};
  for (int y = 0; y < f.h; ++y)
    for (int x = 0; x < f.w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * f.w + x;
      const double in_front = src.depth[i] + jump;  // -inf when empty
      std::size_t found[4];
      int dist[4];
      bool all = true;
      for (int d = 0; d < 4 && all; ++d) {
        all = false;
        for (int k = 1; k <= reach; ++k) {
          const int nx = x + k * dx[d], ny = y + k * dy[d];
          if (nx < 0 || ny < 0 || nx >= f.w || ny >= f.h) break;
          const std::size_t j = static_cast<std::size_t>(ny) * f.w + nx;
          if (src.depth[j] > in_front) {
            found[d] = j, dist[d] = k, all = true;
            break;
          }
        }
      }
      if (!all) continue;
      double lo = src.depth[found[0]], hi = lo;
      int best = 0;
      for (int d = 1; d < 4; ++d) {
        lo = std::min(lo, src.depth[found[d]]), hi = std::max(hi, src.depth[found[d]]);
        if (dist[d] < dist[best]) best = d;
      }
      if (hi - lo > jump) continue;
      f.depth[i] = src.depth[found[best]];
      f.color[i] = src.color[found[best]];
    }
}

/// Box-filters the frame into `out` at (x0, y0), `ss` samples per pixel along each axis.
inline void resolve(const Frame& f, int ss, Rgb background, Image& out, int x0, int y0) {
  const int w = f.w / ss, h = f.h / ss;
  const float inv = 1.0f / static_cast<float>(ss * ss);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float acc[3] = {0.f, 0.f, 0.f};
      for (int sy = 0; sy < ss; ++sy)
        for (int sx = 0; sx < ss; ++sx) {
          const std::size_t i = static_cast<std::size_t>(y * ss + sy) * f.w + (x * ss + sx);
          if (f.covered(i)) {
            acc[0] += f.color[i][0], acc[1] += f.color[i][1], acc[2] += f.color[i][2];
          } else {
            acc[0] += background.r, acc[1] += background.g, acc[2] += background.b;
          }
        }
      auto to8 = [&](float v) {
        const float s = v * inv + 0.5f;
        return static_cast<std::uint8_t>(s <= 0.f ? 0 : (s >= 255.f ? 255 : static_cast<int>(s)));
      };
      out.set(x0 + x, y0 + y, {to8(acc[0]), to8(acc[1]), to8(acc[2])});
    }
}

/// Draws the title and, with options.legend, one swatch per label of `labels` in the band.
inline void draw_band(Image& img, const Render_options& o, std::vector<int> labels) {
  const int bh = band_height(o);
  if (bh == 0) return;
  const int s = std::max(1, o.title_scale);
  const Rgb ink = {30, 30, 30};
  int x = 3 * s;
  const int y = 3 * s;
  if (!o.title.empty()) {
    draw_text(img, x, y, o.title, ink, s);
    x += text_width(o.title, s) + 4 * glyph_advance * s;
  }
  if (!o.legend) return;
  std::sort(labels.begin(), labels.end());
  labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  if (!labels.empty() && labels.front() < 0) {  // all negative labels are one "unlabelled" entry
    const auto first_non_negative = std::lower_bound(labels.begin(), labels.end(), 0);
    labels.erase(labels.begin() + 1, first_non_negative);
  }
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const std::string name = labels[k] < 0 ? "none" : std::to_string(labels[k]);
    const int needed = 7 * s + 2 * s + text_width(name, s) + 3 * glyph_advance * s;
    if (x + needed > img.width - text_width("...", s) - 3 * s) {
      draw_text(img, x, y, "...", ink, s);
      break;
    }
    img.fill(x, y, x + 7 * s, y + 7 * s, ink);
    img.fill(x + 1, y + 1, x + 7 * s - 1, y + 7 * s - 1, palette_color(labels[k]));
    x += 7 * s + 2 * s;
    draw_text(img, x, y, name, ink, s);
    x += text_width(name, s) + 3 * glyph_advance * s;
  }
}

/// Samples per pixel along each axis: options.supersampling, lowered until a view holds at
/// most 2^23 samples (memory: about 50 bytes per sample).
inline int effective_supersampling(const Render_options& o) {
  int ss = std::max(1, std::min(4, o.supersampling));
  while (ss > 1 && static_cast<double>(o.width) * o.height * ss * ss > 8388608.0) --ss;
  return ss;
}

inline bool fail(std::string* error, const std::string& what) {
  if (error) *error = what;
  return false;
}

inline bool check_options(const Render_options& o, std::string* error) {
  if (o.width <= 0 || o.height <= 0 || o.width > 8192 || o.height > 8192)
    return fail(error, "the view size must be between 1 and 8192 pixels");
  if (o.views.empty() || o.views.size() > 64) return fail(error, "between 1 and 64 views are needed");
  if (o.supersampling < 1 || o.supersampling > 4) return fail(error, "supersampling must be between 1 and 4");
  if (o.up_axis < 0 || o.up_axis > 2) return fail(error, "up_axis must be 0 (x), 1 (y) or 2 (z)");
  if (!std::isfinite(o.splat_scale) || !(o.splat_scale > 0.0) || !std::isfinite(o.point_radius_pixels))
    return fail(error, "splat_scale must be positive and point_radius_pixels finite");
  for (const View& v : o.views)
    if (!std::isfinite(v.azimuth_degrees) || !std::isfinite(v.elevation_degrees))
      return fail(error, "a view angle is not finite");
  return true;
}

}  // namespace internal

// ------------------------------------------------------------------------------------------
// Point clouds
// ------------------------------------------------------------------------------------------

/// Renders `points` (with unit or non-unit `normals`, or nullptr) coloured by `labels` (one per
/// point, or empty for all grey; negative = grey) into `image` (image_width(options) x
/// image_height(options)). Points with a non-finite coordinate are skipped; a normal of zero
/// length is taken as facing the camera. Returns false, with a message in *error when given,
/// if the options are invalid, the sizes do not match, or no point is finite.
inline bool render_points_image(const std::vector<std::array<double, 3>>& points,
                                const std::vector<std::array<double, 3>>* normals, const std::vector<int>& labels,
                                const Render_options& options, Image& image, std::string* error = nullptr) {
  using namespace internal;
  if (!check_options(options, error)) return false;
  if (normals && normals->size() != points.size())
    return fail(error, "there are " + std::to_string(normals->size()) + " normals for " +
                           std::to_string(points.size()) + " points");
  if (!labels.empty() && labels.size() != points.size())
    return fail(error, "there are " + std::to_string(labels.size()) + " labels for " + std::to_string(points.size()) +
                           " points");
  Bbox box;
  std::size_t n = 0;
  for (const Vec3& p : points)
    if (finite3(p)) box.add(p), ++n;
  if (n == 0) return fail(error, "there is no point with finite coordinates to render");

  // Mean spacing from the area of the bounding box (an upper bound of the area of most surfaces
  // it holds, so the splats rather overlap than leave holes).
  const double ex = box.hi[0] - box.lo[0], ey = box.hi[1] - box.lo[1], ez = box.hi[2] - box.lo[2];
  const double area = 2.0 * (ex * ey + ey * ez + ez * ex);
  double spacing = std::sqrt(area / static_cast<double>(n));
  if (!(spacing > 0.0)) spacing = std::max(ex, std::max(ey, ez)) / static_cast<double>(n);  // points on a line
  if (!(spacing > 0.0)) spacing = 1.0;                                                      // a single point

  const int ss = effective_supersampling(options);
  const int W = options.width * ss, H = options.height * ss;
  const int band = band_height(options);
  image = Image(image_width(options), image_height(options), options.background);
  draw_band(image, options, labels);

  struct Splat {
    double sx, sy, z;  // screen position (supersampled pixels) and depth (world units)
    double mx, my;     // in-screen part of the normal (x right, y down), towards the viewer
    double nd;         // normal component towards the viewer, >= 0
    float shade;       // Lambert shading, or -1 when shaded by depth
    int label;
  };
  std::vector<Splat> splats;
  splats.reserve(n);

  for (std::size_t v = 0; v < options.views.size(); ++v) {
    const Camera cam = make_camera(options.views[v], options, box, W, H);
    double radius = options.point_radius_pixels > 0.0 ? options.point_radius_pixels * ss
                                                      : options.splat_scale * 1.25 * spacing * cam.scale;
    radius = std::max(0.75 * ss, std::min(radius, 0.125 * std::min(W, H)));
    const double r2max = radius * radius;
    // Splats closer than this to the front surface are blended with it.
    const double eps = std::max(0.5 * spacing, 1.5 / cam.scale);
    // An oriented splat is the projection of a disc of the tangent plane: an ellipse whose minor
    // axis shrinks with the normal's component towards the viewer; this floor keeps splats seen
    // edge-on from vanishing (holes along silhouettes).
    const double nd_floor = std::max(0.2, 0.75 * ss / radius);

    splats.clear();
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Vec3& p = points[i];
      if (!finite3(p)) continue;
      Splat s;
      cam.project(p, s.sx, s.sy, s.z);
      s.mx = s.my = 0.0;
      s.nd = 1.0;
      s.label = labels.empty() ? -1 : labels[i];
      s.shade = -1.f;
      if (normals) {
        Vec3 nrm = normalized((*normals)[i]);
        if (nrm == Vec3{0.0, 0.0, 0.0}) nrm = cam.toward;
        double nr = dot(nrm, cam.right), nu = dot(nrm, cam.up), nd = dot(nrm, cam.toward);
        if (nd < 0.0) nr = -nr, nu = -nu, nd = -nd;
        s.mx = nr;
        s.my = -nu;
        s.nd = nd;
        s.shade = static_cast<float>(lambert(nrm, cam, options.ambient));
      }
      splats.push_back(s);
    }

    Frame frame(W, H);
    // Calls f(pixel, d2, depth) for the pixels of the splat: d2 is the squared distance, in
    // pixels, from the centre on the tangent plane, depth is that of the tangent plane there.
    auto for_each_pixel = [&](const Splat& s, auto&& f) {
      const int x0 = std::max(0, static_cast<int>(std::ceil(s.sx - radius - 0.5)));
      const int x1 = std::min(W - 1, static_cast<int>(std::floor(s.sx + radius - 0.5)));
      const int y0 = std::max(0, static_cast<int>(std::ceil(s.sy - radius - 0.5)));
      const int y1 = std::min(H - 1, static_cast<int>(std::floor(s.sy + radius - 0.5)));
      const double nde = std::max(s.nd, nd_floor), nd = std::max(s.nd, 1e-3);
      for (int y = y0; y <= y1; ++y) {
        const double dy = y + 0.5 - s.sy;
        for (int x = x0; x <= x1; ++x) {
          const double dx = x + 0.5 - s.sx;
          const double q = s.mx * dx + s.my * dy;  // tangent plane: depth offset -q / nd pixels
          const double d2 = dx * dx + dy * dy + (q * q) / (nde * nde);
          if (d2 > r2max) continue;
          const double c = std::max(-radius, std::min(radius, -q / nd));
          f(static_cast<std::size_t>(y) * W + x, d2, s.z + c / cam.scale);
        }
      }
    };
    // Pass 1: visibility.
    for (const Splat& s : splats)
      for_each_pixel(s, [&](std::size_t i, double, double z) {
        if (z > frame.depth[i]) frame.depth[i] = z;
      });
    // Pass 2: blend the splats on the front surface; the label of the closest centre wins.
    const std::size_t np = static_cast<std::size_t>(W) * H;
    std::vector<float> sum_w(np, 0.f), sum_shade(np, 0.f), best_w(np, -1.f);
    std::vector<double> sum_z(np, 0.0);
    std::vector<int> best_label(np, -1);
    for (const Splat& s : splats)
      for_each_pixel(s, [&](std::size_t i, double d2, double z) {
        if (z < frame.depth[i] - eps) return;
        const float w = static_cast<float>(std::exp(-2.5 * d2 / r2max));
        sum_w[i] += w;
        sum_shade[i] += w * s.shade;
        sum_z[i] += w * z;
        if (w > best_w[i]) best_w[i] = w, best_label[i] = s.label;
      });
    // Without normals, shade by depth over the depth range of the visible surface.
    double zlo = std::numeric_limits<double>::infinity(), zhi = -zlo;
    if (!normals)
      for (std::size_t i = 0; i < np; ++i)
        if (frame.covered(i)) zlo = std::min(zlo, sum_z[i] / sum_w[i]), zhi = std::max(zhi, sum_z[i] / sum_w[i]);
    if (!(zhi > zlo)) zhi = zlo + 1.0;
    for (std::size_t i = 0; i < np; ++i) {
      if (!frame.covered(i)) continue;
      double intensity;
      if (normals) {
        intensity = sum_shade[i] / sum_w[i];
      } else {  // near bright, far dark
        const double t = (sum_z[i] / sum_w[i] - zlo) / (zhi - zlo);
        intensity = 0.3 + 0.7 * std::max(0.0, std::min(1.0, t));
      }
      frame.color[i] = shade(palette_color(best_label[i]), intensity);
    }
    const double jump = std::max(3.0 * spacing, 0.01 * box.diagonal());
    fill_holes(frame, std::max(1, static_cast<int>(0.75 * radius)), jump);
    if (options.outline) draw_outline(frame, cam, ss, jump, 6.0);
    resolve(frame, ss, options.background, image, static_cast<int>(v) * options.width, band);
  }
  return true;
}

/// render_points_image() written to `png_path`.
inline bool render_points(const std::vector<std::array<double, 3>>& points,
                          const std::vector<std::array<double, 3>>* normals, const std::vector<int>& labels,
                          const Render_options& options, const std::string& png_path, std::string* error = nullptr) {
  Image image;
  return render_points_image(points, normals, labels, options, image, error) && write_png(png_path, image, error);
}

// ------------------------------------------------------------------------------------------
// Triangle meshes
// ------------------------------------------------------------------------------------------

/// Renders the triangles (vertex indices, any integer type) flat shaded and coloured by
/// `face_labels` (one per triangle, or empty for all grey; negative = grey) into `image`.
/// Triangles with a non-finite vertex are skipped. Returns false, with a message in *error when
/// given, if the options are invalid, the sizes do not match, an index is out of range, or no
/// triangle can be drawn.
template <typename Index>
bool render_mesh_image(const std::vector<std::array<double, 3>>& vertices,
                       const std::vector<std::array<Index, 3>>& triangles, const std::vector<int>& face_labels,
                       const Render_options& options, Image& image, std::string* error = nullptr) {
  using namespace internal;
  if (!check_options(options, error)) return false;
  if (!face_labels.empty() && face_labels.size() != triangles.size())
    return fail(error, "there are " + std::to_string(face_labels.size()) + " face labels for " +
                           std::to_string(triangles.size()) + " triangles");
  Bbox box;
  std::vector<char> usable(triangles.size(), 0);
  double edge_sum = 0.0;
  std::size_t n = 0;
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    bool ok = true;
    for (int k = 0; k < 3; ++k) {
      const Index id = triangles[f][k];
      bool negative = false;
      if constexpr (std::is_signed<Index>::value) negative = id < Index(0);
      if (negative || static_cast<std::size_t>(id) >= vertices.size())
        return fail(error, "triangle " + std::to_string(f) + " has a vertex index out of range");
      ok = ok && finite3(vertices[static_cast<std::size_t>(id)]);
    }
    if (!ok) continue;
    usable[f] = 1;
    ++n;
    for (int k = 0; k < 3; ++k) {
      const Vec3& a = vertices[static_cast<std::size_t>(triangles[f][k])];
      const Vec3& b = vertices[static_cast<std::size_t>(triangles[f][(k + 1) % 3])];
      box.add(a);
      edge_sum += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    }
  }
  if (n == 0) return fail(error, "there is no triangle with finite coordinates to render");
  const double mean_edge = edge_sum / (3.0 * static_cast<double>(n));

  const int ss = effective_supersampling(options);
  const int W = options.width * ss, H = options.height * ss;
  const int band = band_height(options);
  image = Image(image_width(options), image_height(options), options.background);
  draw_band(image, options, face_labels);

  std::vector<std::array<double, 3>> screen(vertices.size());
  for (std::size_t v = 0; v < options.views.size(); ++v) {
    const Camera cam = make_camera(options.views[v], options, box, W, H);
    for (std::size_t i = 0; i < vertices.size(); ++i)
      if (finite3(vertices[i])) cam.project(vertices[i], screen[i][0], screen[i][1], screen[i][2]);
    Frame frame(W, H);
    std::vector<int> face(static_cast<std::size_t>(W) * H, -1);
    for (std::size_t f = 0; f < triangles.size(); ++f) {
      if (!usable[f]) continue;
      const Vec3& p0 = screen[static_cast<std::size_t>(triangles[f][0])];
      const Vec3& p1 = screen[static_cast<std::size_t>(triangles[f][1])];
      const Vec3& p2 = screen[static_cast<std::size_t>(triangles[f][2])];
      double area = (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p1[1] - p0[1]) * (p2[0] - p0[0]);
      if (!(std::abs(area) > 1e-12)) continue;
      const double sign = area > 0.0 ? 1.0 : -1.0;
      area *= sign;
      const double minx = std::min(p0[0], std::min(p1[0], p2[0])), maxx = std::max(p0[0], std::max(p1[0], p2[0]));
      const double miny = std::min(p0[1], std::min(p1[1], p2[1])), maxy = std::max(p0[1], std::max(p1[1], p2[1]));
      const int x0 = std::max(0, static_cast<int>(std::ceil(minx - 0.5)));
      const int x1 = std::min(W - 1, static_cast<int>(std::floor(maxx - 0.5)));
      const int y0 = std::max(0, static_cast<int>(std::ceil(miny - 0.5)));
      const int y1 = std::min(H - 1, static_cast<int>(std::floor(maxy - 0.5)));
      for (int y = y0; y <= y1; ++y) {
        const double py = y + 0.5;
        for (int x = x0; x <= x1; ++x) {
          const double px = x + 0.5;
          const double w0 = sign * ((p2[0] - p1[0]) * (py - p1[1]) - (p2[1] - p1[1]) * (px - p1[0]));
          const double w1 = sign * ((p0[0] - p2[0]) * (py - p2[1]) - (p0[1] - p2[1]) * (px - p2[0]));
          const double w2 = sign * ((p1[0] - p0[0]) * (py - p0[1]) - (p1[1] - p0[1]) * (px - p0[0]));
          if (w0 < 0.0 || w1 < 0.0 || w2 < 0.0) continue;
          const double z = (w0 * p0[2] + w1 * p1[2] + w2 * p2[2]) / area;
          const std::size_t i = static_cast<std::size_t>(y) * W + x;
          if (z > frame.depth[i]) frame.depth[i] = z, face[i] = static_cast<int>(f);
        }
      }
    }
    std::vector<float> face_shade(triangles.size(), 0.f);
    for (std::size_t f = 0; f < triangles.size(); ++f) {
      if (!usable[f]) continue;
      const Vec3& a = vertices[static_cast<std::size_t>(triangles[f][0])];
      const Vec3& b = vertices[static_cast<std::size_t>(triangles[f][1])];
      const Vec3& c = vertices[static_cast<std::size_t>(triangles[f][2])];
      Vec3 nrm = normalized(cross({b[0] - a[0], b[1] - a[1], b[2] - a[2]}, {c[0] - a[0], c[1] - a[1], c[2] - a[2]}));
      if (nrm == Vec3{0.0, 0.0, 0.0}) nrm = cam.toward;
      face_shade[f] = static_cast<float>(lambert(nrm, cam, options.ambient));
    }
    for (std::size_t i = 0; i < face.size(); ++i)
      if (face[i] >= 0) {
        const std::size_t f = static_cast<std::size_t>(face[i]);
        frame.color[i] = shade(palette_color(face_labels.empty() ? -1 : face_labels[f]), face_shade[f]);
      }
    if (options.outline) draw_outline(frame, cam, ss, std::max(2.0 * mean_edge, 0.01 * box.diagonal()), 8.0);
    resolve(frame, ss, options.background, image, static_cast<int>(v) * options.width, band);
  }
  return true;
}

/// render_mesh_image() written to `png_path`.
template <typename Index>
bool render_mesh(const std::vector<std::array<double, 3>>& vertices, const std::vector<std::array<Index, 3>>& triangles,
                 const std::vector<int>& face_labels, const Render_options& options, const std::string& png_path,
                 std::string* error = nullptr) {
  Image image;
  return render_mesh_image(vertices, triangles, face_labels, options, image, error) &&
         write_png(png_path, image, error);
}

}  // namespace lcch_render

#endif  // LCCH_RENDER_PNG_H
