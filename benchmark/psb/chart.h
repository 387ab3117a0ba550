// Princeton Segmentation Benchmark runner: PNG bar charts, in the manner of Fig. 10 of the paper
// (one bar per method and metric, averaged over all models).
//
// A tiny RGB canvas, a built-in 5x7 pixel font (printable ASCII, drawn at an integer scale), a
// bar chart with a y axis, grid lines, value labels and a legend, and a PNG writer on libpng.
// No other dependency.
#ifndef LCCH_PSB_CHART_H
#define LCCH_PSB_CHART_H

#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace psb {
namespace chart {

struct Color {
  std::uint8_t r, g, b;
};

/// An RGB image, white on creation.
class Image {
public:
  Image(int width, int height) : w_(width), h_(height), rgb_(static_cast<std::size_t>(width) * height * 3, 255) {
    if (width <= 0 || height <= 0) throw std::invalid_argument("psb::chart::Image: empty image");
  }
  int width() const { return w_; }
  int height() const { return h_; }
  void set(int x, int y, Color c) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
    std::uint8_t* p = &rgb_[(static_cast<std::size_t>(y) * w_ + x) * 3];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }
  Color get(int x, int y) const {
    const std::uint8_t* p = &rgb_[(static_cast<std::size_t>(y) * w_ + x) * 3];
    return {p[0], p[1], p[2]};
  }
  /// Fills [x0, x1) x [y0, y1), clipped.
  void fill(int x0, int y0, int x1, int y1, Color c) {
    for (int y = std::max(0, y0); y < std::min(h_, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(w_, x1); ++x) set(x, y, c);
  }
  /// Copies `other` with its top-left corner at (x, y).
  void paste(const Image& other, int x, int y) {
    for (int j = 0; j < other.height(); ++j)
      for (int i = 0; i < other.width(); ++i) set(x + i, y + j, other.get(i, j));
  }
  const std::uint8_t* row(int y) const { return &rgb_[static_cast<std::size_t>(y) * w_ * 3]; }

private:
  int w_, h_;
  std::vector<std::uint8_t> rgb_;
};

// ------------------------------------------------------------------------------------------
// 5x7 font
// ------------------------------------------------------------------------------------------

namespace detail {

/// Glyphs of the printable ASCII characters 32..126, 7 rows of 5 columns ('#' = ink).
/// The descender letters g, p, q, y are drawn two rows lower (is_descender), so a line of text
/// takes 9 rows.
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

}  // namespace detail

constexpr int glyph_width = 5, glyph_height = 7, glyph_advance = 6;

/// Width in pixels of `text` drawn at `scale` (no trailing spacing).
inline int text_width(const std::string& text, int scale) {
  return text.empty() ? 0 : (static_cast<int>(text.size()) * glyph_advance - 1) * scale;
}
inline int text_height(int scale) { return glyph_height * scale; }

/// Draws `text` with its top-left corner at (x, y); characters outside printable ASCII are boxes.
inline void draw_text(Image& img, int x, int y, const std::string& text, Color c, int scale = 1) {
  for (unsigned char ch : text) {
    static const std::array<const char*, 7> box = {"#####", "#   #", "#   #", "#   #", "#   #", "#   #", "#####"};
    const auto& g = (ch >= 32 && ch <= 126) ? detail::glyphs()[ch - 32] : box;
    const int y_top = y + (detail::is_descender(ch) ? 2 * scale : 0);
    for (int row = 0; row < glyph_height; ++row)
      for (int col = 0; col < glyph_width; ++col)
        if (g[row][col] == '#')
          img.fill(x + col * scale, y_top + row * scale, x + (col + 1) * scale, y_top + (row + 1) * scale, c);
    x += glyph_advance * scale;
  }
}

/// Draws `text` centred horizontally on cx.
inline void draw_text_centered(Image& img, int cx, int y, const std::string& text, Color c, int scale = 1) {
  draw_text(img, cx - text_width(text, scale) / 2, y, text, c, scale);
}

// ------------------------------------------------------------------------------------------
// Bar chart
// ------------------------------------------------------------------------------------------

/// A qualitative palette (Tableau 10), and a neutral grey for the reference column.
inline Color palette(std::size_t i) {
  static const Color p[] = {{78, 121, 167},  {242, 142, 43}, {89, 161, 79},   {225, 87, 89},  {118, 183, 178},
                            {237, 201, 72},  {176, 122, 161}, {255, 157, 167}, {156, 117, 95}, {186, 176, 172}};
  return p[i % (sizeof p / sizeof p[0])];
}
constexpr Color black{0, 0, 0}, dark_grey{90, 90, 90}, light_grey{225, 225, 225}, reference_grey{150, 150, 150};

struct Series {
  std::string name;
  std::vector<std::optional<double>> values;  ///< one per group; none: "n/a" is drawn
};

struct Bar_chart {
  std::string title;
  std::vector<std::string> groups;  ///< bar groups along the x axis (methods)
  std::vector<Series> series;       ///< bars inside a group (e.g. GCE and LCE)
  int decimals = 3;                 ///< of the value labels
  /// Group whose bars are drawn grey (the "Human" reference), or -1.
  int reference_group = -1;
};

namespace detail {
inline std::string format_value(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}
/// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `ticks` intervals up to top.
inline double nice_step(double top, int ticks) {
  if (!(top > 0)) return 1;
  const double raw = top / ticks;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}
}  // namespace detail

/// Renders a bar chart into a new image sized to fit its groups.
/// Single-series charts colour the bars per group; multi-series charts per series, with a legend.
inline Image render_bar_chart(const Bar_chart& chart, int scale = 2) {
  const std::size_t ng = chart.groups.size(), ns = std::max<std::size_t>(1, chart.series.size());
  const int bar = 34 * scale, gap = 4 * scale, pad = 10 * scale;
  const int value_scale = scale;
  int group_width = static_cast<int>(ns) * bar + static_cast<int>(ns - 1) * gap;
  for (const auto& g : chart.groups) group_width = std::max(group_width, text_width(g, scale));
  group_width += 2 * pad;

  double top = 0;
  for (const auto& s : chart.series)
    for (const auto& v : s.values)
      if (v && std::isfinite(*v)) top = std::max(top, *v);
  const double step = detail::nice_step(top > 0 ? top : 1.0, 5);
  const double axis_top = step * std::ceil((top > 0 ? top : 1.0) / step + 1e-9);

  // Margins: y tick labels on the left, the title (and legend) on top, group names below.
  int label_chars = 0;
  for (double t = 0; t <= axis_top + step / 2; t += step)
    label_chars = std::max(label_chars, static_cast<int>(detail::format_value(t, step < 0.1 ? 2 : 1).size()));
  const int left = (label_chars * glyph_advance + 12) * scale;
  const int legend_h = chart.series.size() > 1 ? text_height(scale) + 6 * scale : 0;
  const int top_margin = text_height(scale) + 10 * scale + legend_h + text_height(value_scale) + 4 * scale;
  const int bottom = text_height(scale) + 10 * scale;
  const int plot_h = 150 * scale;
  const int width = left + static_cast<int>(ng) * group_width + 6 * scale;
  const int height = top_margin + plot_h + bottom;
  Image img(std::max(width, text_width(chart.title, scale) + 2 * pad), height);

  draw_text_centered(img, img.width() / 2, 4 * scale, chart.title, black, scale);
  if (chart.series.size() > 1) {  // legend, centred under the title
    int total = 0;
    for (const auto& s : chart.series) total += text_height(scale) + 3 * scale + text_width(s.name, scale) + 10 * scale;
    int x = (img.width() - total) / 2;
    const int y = text_height(scale) + 10 * scale;
    for (std::size_t k = 0; k < chart.series.size(); ++k) {
      img.fill(x, y, x + text_height(scale), y + text_height(scale), palette(k));
      x += text_height(scale) + 3 * scale;
      draw_text(img, x, y, chart.series[k].name, black, scale);
      x += text_width(chart.series[k].name, scale) + 10 * scale;
    }
  }

  const int x0 = left, y0 = top_margin + plot_h;  // origin of the axes
  const auto y_of = [&](double v) { return y0 - static_cast<int>(std::lround(v / axis_top * plot_h)); };
  for (double t = 0; t <= axis_top + step / 2; t += step) {
    const int y = y_of(t);
    if (t > 0) img.fill(x0 + 1, y, width - 6 * scale, y + 1, light_grey);
    const std::string label = detail::format_value(t, step < 0.1 ? 2 : 1);
    draw_text(img, x0 - 4 * scale - text_width(label, scale), y - text_height(scale) / 2, label, dark_grey, scale);
    img.fill(x0 - 2 * scale, y, x0, y + 1, black);
  }

  for (std::size_t g = 0; g < ng; ++g) {
    const int gx = x0 + static_cast<int>(g) * group_width;
    const int bars_w = static_cast<int>(ns) * bar + static_cast<int>(ns - 1) * gap;
    int bx = gx + (group_width - bars_w) / 2;
    for (std::size_t k = 0; k < chart.series.size(); ++k, bx += bar + gap) {
      const auto& values = chart.series[k].values;
      const std::optional<double> v = g < values.size() ? values[g] : std::nullopt;
      const int cx = bx + bar / 2;
      if (!v || !std::isfinite(*v)) {
        draw_text_centered(img, cx, y0 - text_height(value_scale) - 3 * scale, "n/a", dark_grey, value_scale);
        continue;
      }
      Color c = chart.series.size() > 1 ? palette(k) : palette(g);
      if (static_cast<int>(g) == chart.reference_group && chart.series.size() == 1) c = reference_grey;
      const int y = y_of(std::max(0.0, *v));
      img.fill(bx, y, bx + bar, y0, c);
      draw_text_centered(img, cx, y - text_height(value_scale) - 3 * scale, detail::format_value(*v, chart.decimals),
                         black, value_scale);
    }
    draw_text_centered(img, gx + group_width / 2, y0 + 6 * scale, chart.groups[g], black, scale);
  }
  img.fill(x0, top_margin - 2 * scale, x0 + 1, y0 + 1, black);     // y axis
  img.fill(x0, y0, width - 6 * scale, y0 + 1, black);              // x axis
  return img;
}

/// Images side by side in rows of `columns`, on white, with a margin.
inline Image tile(const std::vector<Image>& images, int columns, int margin = 16) {
  if (images.empty()) throw std::invalid_argument("psb::chart::tile: no image");
  const int rows = (static_cast<int>(images.size()) + columns - 1) / columns;
  int cw = 0, ch = 0;
  for (const auto& im : images) {
    cw = std::max(cw, im.width());
    ch = std::max(ch, im.height());
  }
  Image out(columns * cw + (columns + 1) * margin, rows * ch + (rows + 1) * margin);
  for (std::size_t i = 0; i < images.size(); ++i) {
    const int c = static_cast<int>(i) % columns, r = static_cast<int>(i) / columns;
    out.paste(images[i], margin + c * (cw + margin) + (cw - images[i].width()) / 2, margin + r * (ch + margin));
  }
  return out;
}

/// Writes an 8-bit RGB PNG. Throws std::runtime_error on failure.
inline void write_png(const std::string& path, const Image& img) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("psb::chart::write_png: cannot open '" + path + "' for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, nullptr);
    std::fclose(f);
    throw std::runtime_error("psb::chart::write_png: libpng initialisation failed");
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(img.height()));
  for (int y = 0; y < img.height(); ++y) rows[y] = const_cast<png_bytep>(img.row(y));
  // libpng reports errors by longjmp: nothing with a destructor is created after this point.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    throw std::runtime_error("psb::chart::write_png: libpng error while writing '" + path + "'");
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, static_cast<png_uint_32>(img.width()), static_cast<png_uint_32>(img.height()), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(f) != 0) throw std::runtime_error("psb::chart::write_png: error while closing '" + path + "'");
}

}  // namespace chart
}  // namespace psb

#endif  // LCCH_PSB_CHART_H
