// Princeton Segmentation Benchmark runner: per-model thumbnails, a method's face labels beside a
// human segmentation, drawn offscreen by the examples' software renderer (examples/render/
// render_png.h, libpng). psb_benchmark --thumbnails writes <out>/thumbnails/<N>.png and the
// summary shows them; psb_figures builds the manual's figures with the same functions.
//
// Colours: segment ids are arbitrary, so before drawing, every segmentation is recoloured to
// match the reference (the first human segmentation): a segment takes the colour of the
// reference segment it overlaps most by area, unless a larger segment took it already; the
// others take colours no reference segment uses. Corresponding parts then look alike.
#ifndef LCCH_PSB_THUMBNAILS_H
#define LCCH_PSB_THUMBNAILS_H

#include "psb/mesh.h"

#include "render/render_png.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace psb {

/// One panel of a thumbnail: a title and one label per face.
struct Thumbnail_panel {
  std::string title;
  std::vector<int> face_labels;
};

/// The labels `labels` renumbered so that each segment takes the id of the `reference` segment
/// it overlaps most (by `weight`, one per element), the larger segments choosing first;
/// segments that find their reference id taken get ids above every reference id. Negative
/// labels stay negative. Sizes that do not match leave the labels as they are.
inline std::vector<int> match_colors(const std::vector<int>& labels, const std::vector<int>& reference,
                                     const std::vector<double>& weight) {
  if (labels.size() != reference.size() || labels.size() != weight.size()) return labels;
  std::map<int, double> area;
  std::map<std::pair<int, int>, double> overlap;
  int max_reference = -1;
  for (std::size_t f = 0; f < labels.size(); ++f) {
    max_reference = std::max(max_reference, reference[f]);
    if (labels[f] < 0) continue;
    area[labels[f]] += weight[f];
    if (reference[f] >= 0) overlap[{labels[f], reference[f]}] += weight[f];
  }
  std::vector<std::pair<double, int>> by_size;
  for (const auto& [label, a] : area) by_size.emplace_back(-a, label);
  std::sort(by_size.begin(), by_size.end());
  std::map<int, int> color;
  std::vector<char> taken(static_cast<std::size_t>(max_reference + 1), 0);
  int next = max_reference + 1;
  for (const auto& entry : by_size) {
    const int label = entry.second;
    int best = -1;
    double best_overlap = 0;
    for (auto it = overlap.lower_bound({label, -1}); it != overlap.end() && it->first.first == label; ++it)
      if (it->second > best_overlap && !taken[static_cast<std::size_t>(it->first.second)]) {
        best_overlap = it->second;
        best = it->first.second;
      }
    if (best >= 0) {
      taken[static_cast<std::size_t>(best)] = 1;
      color[label] = best;
    } else
      color[label] = next++;
  }
  std::vector<int> out(labels.size());
  for (std::size_t f = 0; f < labels.size(); ++f) out[f] = labels[f] < 0 ? labels[f] : color[labels[f]];
  return out;
}

/// match_colors() over the faces of `mesh`, weighted by their areas.
inline std::vector<int> match_colors(const Mesh& mesh, const std::vector<int>& labels, const std::vector<int>& reference) {
  if (labels.size() != mesh.faces.size()) return labels;
  return match_colors(labels, reference, face_areas(mesh));
}

/// Vertices of `mesh` as the renderer takes them.
inline std::vector<std::array<double, 3>> render_vertices(const Mesh& mesh) {
  return std::vector<std::array<double, 3>>(mesh.vertices.begin(), mesh.vertices.end());
}

/// A camera for a thumbnail of `mesh`: the view looks along the axis of the smallest extent of
/// the bounding box (the largest silhouette), turned by `azimuth_offset` and raised by
/// `elevation` degrees to show relief. Most Princeton models stand along y, some along z (the
/// meshes are not consistently oriented): y is up unless it is the thinnest axis, then z.
/// Sets `up_axis` for lcch_render::Render_options.
inline lcch_render::View thumbnail_view(const Mesh& mesh, int& up_axis, double azimuth_offset = 205.0,
                                        double elevation = 20.0) {
  std::array<double, 3> lo = {1e300, 1e300, 1e300}, hi = {-1e300, -1e300, -1e300};
  for (const auto& v : mesh.vertices)
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], v[d]), hi[d] = std::max(hi[d], v[d]);
  std::array<double, 3> ext{};
  for (int d = 0; d < 3; ++d) ext[d] = hi[d] - lo[d];
  const int thin = static_cast<int>(std::min_element(ext.begin(), ext.end()) - ext.begin());
  // The renderer's frames (render_png.h, up_frame): up y looks along z at azimuth 0 and along x
  // at 90; up z looks along y at 0.
  up_axis = thin == 1 ? 2 : 1;
  const double azimuth = thin == 0 ? 90.0 : 0.0;
  return {azimuth + azimuth_offset, elevation};
}

/// Draws `panels` side by side (one view each, `size` pixels square, a title above each), every
/// panel recoloured to match `reference` (see match_colors(); empty: no matching).
inline lcch_render::Image render_thumbnail(const Mesh& mesh, const std::vector<Thumbnail_panel>& panels,
                                           const std::vector<int>& reference, int size = 220) {
  if (panels.empty()) throw std::invalid_argument("psb::render_thumbnail: no panel");
  const std::vector<std::array<double, 3>> vertices = render_vertices(mesh);
  int up_axis = 2;
  const lcch_render::View view = thumbnail_view(mesh, up_axis);
  std::vector<lcch_render::Image> images;
  for (const auto& panel : panels) {
    lcch_render::Render_options o;
    o.width = o.height = size;
    o.views = {view};
    o.title = panel.title;
    o.title_scale = size >= 300 ? 2 : 1;
    o.up_axis = up_axis;
    o.margin = 0.04;
    lcch_render::Image image;
    std::string error;
    const std::vector<int> labels = reference.empty() ? panel.face_labels : match_colors(mesh, panel.face_labels, reference);
    if (!lcch_render::render_mesh_image(vertices, mesh.faces, labels, o, image, &error))
      throw std::runtime_error("psb::render_thumbnail: " + error);
    images.push_back(std::move(image));
  }
  int width = 0, height = 0;
  for (const auto& im : images) {
    width += im.width;
    height = std::max(height, im.height);
  }
  lcch_render::Image out(width, height, {255, 255, 255});
  int x = 0;
  for (const auto& im : images) {
    for (int y = 0; y < im.height; ++y)
      for (int u = 0; u < im.width; ++u) out.set(x + u, y, im.get(u, y));
    x += im.width;
  }
  return out;
}

/// Pastes `images` into a grid of `columns` columns (cells as large as the largest image),
/// on white, with `gap` pixels between cells.
inline lcch_render::Image tile_images(const std::vector<lcch_render::Image>& images, int columns, int gap = 0) {
  if (images.empty() || columns < 1) throw std::invalid_argument("psb::tile_images: nothing to tile");
  int cw = 0, ch = 0;
  for (const auto& im : images) {
    cw = std::max(cw, im.width);
    ch = std::max(ch, im.height);
  }
  const int n = static_cast<int>(images.size());
  const int cols = std::min(columns, n), rows = (n + cols - 1) / cols;
  lcch_render::Image out(cols * cw + (cols - 1) * gap, rows * ch + (rows - 1) * gap, {255, 255, 255});
  for (int k = 0; k < n; ++k) {
    const int x0 = (k % cols) * (cw + gap), y0 = (k / cols) * (ch + gap);
    const auto& im = images[static_cast<std::size_t>(k)];
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x) out.set(x0 + x, y0 + y, im.get(x, y));
  }
  return out;
}

/// Writes `image` as a PNG; throws std::runtime_error on failure.
inline void write_thumbnail(const std::string& path, const lcch_render::Image& image) {
  std::string error;
  if (!lcch_render::write_png(path, image, &error)) throw std::runtime_error("psb::write_thumbnail: " + error);
}

}  // namespace psb

#endif  // LCCH_PSB_THUMBNAILS_H
